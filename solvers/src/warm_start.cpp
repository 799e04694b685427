#include "mintime/warm_start.hpp"

#include "mintime/error.hpp"
#include "mintime/solve_result.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mintime {
namespace {

// Column `column` of `values` at time t: linear between the rows' times, constant beyond them.
double interpolate(const Eigen::VectorXd& times, const Eigen::MatrixXd& values, double t, int column) {
  const Eigen::Index rows = times.size();
  if (t <= times(0)) return values(0, column);
  if (t >= times(rows - 1)) return values(rows - 1, column);
  Eigen::Index r = 0;
  while (r + 2 < rows && times(r + 1) < t) ++r;
  const double a = (t - times(r)) / (times(r + 1) - times(r));
  return (1.0 - a) * values(r, column) + a * values(r + 1, column);
}

// λ of each defect row: the interpolated costate through the row's scaling (λ = −scale·μ),
// Simpson rows only; Hermite rows and path rows stay 0.
std::vector<double> defect_multipliers(const Transcription& t, const Eigen::VectorXd& costate_times,
                                       const Eigen::MatrixXd& costates, double tf) {
  std::vector<double> lambda(static_cast<std::size_t>(t.constraint_count()), 0.0);
  const int n = t.problem().state_count();
  double start = 0.0;
  for (int k = 0; k < t.intervals(); ++k) {
    const double tau = t.fractions()[static_cast<std::size_t>(k)];
    const double middle = (start + 0.5 * tau) * tf;
    start += tau;
    for (int i = 0; i < n; ++i)
      lambda[static_cast<std::size_t>(t.defect_row(k) + i)] =
          -interpolate(costate_times, costates, middle, i) / t.defect_scale(k);
  }
  return lambda;
}

// ∇f + Jᵀλ at z: what the bound multipliers must balance, z_L − z_U, at a stationary point.
std::vector<double> lagrangian_gradient(const Transcription& t, const std::vector<double>& z,
                                        const std::vector<double>& lambda) {
  std::vector<double> g(z.size());
  t.objective_gradient(z.data(), g.data());
  const auto nnz = static_cast<std::size_t>(t.jacobian_nonzeros());
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> values(nnz);
  t.jacobian_structure(rows.data(), cols.data());
  t.jacobian_values(z.data(), values.data());
  for (std::size_t k = 0; k < nnz; ++k)
    g[static_cast<std::size_t>(cols[k])] += values[k] * lambda[static_cast<std::size_t>(rows[k])];
  return g;
}

}  // namespace

PrimalDualPoint warm_start_point(const Transcription& target, const SolveResult& from,
                                 const WarmStartOptions& options) {
  if (from.times.size() < 2 || from.costate_times.size() < 1)
    throw InvalidInput("warm start", std::to_string(from.times.size()) + " points",
                       "needs a solution with a trajectory and costates");
  return warm_start_point(target,
                          TrajectoryGuess{from.final_time, from.times, from.states, from.controls, from.parameters},
                          from.costate_times, from.costates, options);
}

PrimalDualPoint warm_start_point(const Transcription& target, const TrajectoryGuess& trajectory,
                                 const Eigen::VectorXd& costate_times, const Eigen::MatrixXd& costates,
                                 const WarmStartOptions& options) {
  const int n = target.problem().state_count();
  if (costate_times.size() < 1 || costates.rows() != costate_times.size() || costates.cols() != n)
    throw InvalidInput("warm start costates", std::to_string(costates.rows()) + "x" + std::to_string(costates.cols()),
                       "must be costate_times.size() x " + std::to_string(n));
  if (!costates.allFinite()) throw InvalidInput("warm start costates", "non-finite", "must be finite");
  PrimalDualPoint p;
  p.variables = target.guess_from(trajectory);
  p.constraint_multipliers = defect_multipliers(target, costate_times, costates, trajectory.final_time);
  const std::vector<double> g = lagrangian_gradient(target, p.variables, p.constraint_multipliers);
  const std::size_t count = p.variables.size();
  std::vector<double> lower(count), upper(count);
  target.variable_bounds(lower.data(), upper.data());
  p.lower_bound_multipliers.assign(count, 0.0);
  p.upper_bound_multipliers.assign(count, 0.0);
  // A bound counts as active within this distance; the source's bang-bang controls sit on it to
  // within its own bound push.
  const auto active = [](double slack, double bound) { return slack <= 1e-7 * std::max(1.0, std::abs(bound)); };
  for (std::size_t i = 0; i < count; ++i) {
    const double x = p.variables[i];
    if (std::isfinite(lower[i])) {
      const double slack = x - lower[i];
      p.lower_bound_multipliers[i] = active(slack, lower[i]) ? std::max(g[i], options.multiplier_bound_push)
                                                              : options.barrier / slack;
    }
    if (std::isfinite(upper[i])) {
      const double slack = upper[i] - x;
      p.upper_bound_multipliers[i] = active(slack, upper[i]) ? std::max(-g[i], options.multiplier_bound_push)
                                                              : options.barrier / slack;
    }
  }
  return p;
}

}  // namespace mintime
