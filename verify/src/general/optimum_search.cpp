#include "mintime/optimum_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/transcription.hpp"
#include "mintime/warm_start.hpp"

namespace mintime {

void validate(const OptimumSearchOptions& o, const std::string& prefix) {
  if (o.trapezoidal_meshes.size() == 1)
    throw InvalidInput(prefix + "trapezoidal_meshes", std::to_string(o.trapezoidal_meshes[0]),
                       "needs at least two meshes (the last change is the error estimate) or none");
  for (std::size_t k = 0; k < o.trapezoidal_meshes.size(); ++k) {
    const int n = o.trapezoidal_meshes[k];
    const std::string field = prefix + "trapezoidal_meshes[" + std::to_string(k) + "]";
    if (n < 2 || n > 100000) throw InvalidInput(field, std::to_string(n), "must be between 2 and 100000");
    if (k > 0 && n != 2 * o.trapezoidal_meshes[k - 1])
      throw InvalidInput(field, std::to_string(n), "must be twice the mesh before it");
  }
  if (o.hermite_simpson_intervals < 2 || o.hermite_simpson_intervals > 100000)
    throw InvalidInput(prefix + "hermite_simpson_intervals", std::to_string(o.hermite_simpson_intervals),
                       "must be between 2 and 100000");
  if (o.final_time_factors.empty()) throw InvalidInput(prefix + "final_time_factors", "[]", "needs at least one");
  for (std::size_t k = 0; k < o.final_time_factors.size(); ++k)
    require_positive(prefix + "final_time_factors[" + std::to_string(k) + "]", o.final_time_factors[k]);
}

double collocation_time_tolerance(double final_time, int switches, int intervals) {
  return (switches + 1) * final_time / (static_cast<double>(intervals) * intervals);
}

double hermite_simpson_agreement_tolerance(double final_time, int switches, int intervals) {
  return collocation_time_tolerance(final_time, switches, intervals) + 1e-8;
}

RichardsonEstimate richardson_extrapolation(const std::vector<double>& tf) {
  if (tf.empty()) throw InvalidInput("final_times", "[]", "needs at least one value");
  const std::size_t k = tf.size() - 1;
  RichardsonEstimate e{tf[k], std::numeric_limits<double>::quiet_NaN(), 0.0};
  if (k >= 1) e.finest_error = std::abs(tf[k] - tf[k - 1]);
  if (k >= 2) {
    const double d1 = tf[k - 2] - tf[k - 1], d2 = tf[k - 1] - tf[k];
    // Only a sequence that converges monotonically at an order above 0 extrapolates.
    if (std::abs(d2) > 1e-12 && d1 / d2 > 1.0) {
      e.order = std::log2(d1 / d2);
      e.final_time = tf[k] + (tf[k] - tf[k - 1]) / (std::pow(2.0, e.order) - 1.0);
      e.finest_error = std::abs(tf[k] - e.final_time);
    }
  }
  return e;
}

namespace {

std::vector<double> guesses(const Problem& p, const std::vector<double>& factors) {
  std::vector<double> g;
  for (const double f : factors)
    g.push_back(std::clamp(f * p.initial_guess.final_time, p.bounds.final_time_min, p.bounds.final_time_max));
  return g;
}

// Hermite–Simpson on meshes twice as fine, each from the coarser one's solution (warm_start.hpp),
// while its tf lies outside its agreement tolerance of the refined tf: at most two doublings.
void resolve_until_agreement(const Problem& problem, int intervals, OptimumSearch& s) {
  int switches = 0;
  for (const auto& times : s.refined.switch_times) switches += static_cast<int>(times.size());
  for (int doubling = 0; doubling < 2; ++doubling, intervals *= 2) {
    const double d = s.hermite_simpson.final_time - s.refined.final_time;
    const double tol = hermite_simpson_agreement_tolerance(s.refined.final_time, switches, intervals);
    if (std::abs(d) <= tol) return;
    const Transcription finer(problem, MeshOptions{CollocationMethod::HermiteSimpson, 2 * intervals, {}});
    SolveResult r = solve_with_ipopt(finer, {}, warm_start_point(finer, s.hermite_simpson));
    if (!r.converged()) r = solve_multistart(finer, std::vector<double>{s.hermite_simpson.final_time}).result();
    if (!r.converged()) return;
    s.hermite_simpson_coarser += printf_string("; N = %d: tf = %.10f s, %+.3e from the refined (tolerance %.3g)",
                                               intervals, s.hermite_simpson.final_time, d, tol);
    s.hermite_simpson = std::move(r);
  }
}

}  // namespace

OptimumSearch search_optimum(const Problem& problem, const OptimumSearchOptions& o) {
  validate(o);
  validate(problem);
  OptimumSearch s;
  s.trapezoidal_meshes = o.trapezoidal_meshes;
  // Hermite–Simpson from every start; the best is refined.
  const Transcription hs_mesh(problem, MeshOptions{CollocationMethod::HermiteSimpson, o.hermite_simpson_intervals, {}});
  const MultiStartResult hs = o.trajectory_starts.empty()
                                  ? solve_multistart(hs_mesh, guesses(problem, o.final_time_factors))
                                  : solve_multistart(hs_mesh, std::span<const TrajectoryGuess>(o.trajectory_starts));
  s.hermite_simpson = hs.result();
  s.hermite_simpson_starts = static_cast<int>(hs.attempts.size());
  for (const SolveResult& r : hs.attempts) s.hermite_simpson_converged += r.converged() ? 1 : 0;
  s.refined_from_intervals = o.hermite_simpson_intervals;
  if (hs.best >= 0) s.refined = refine_switching_times(problem, s.hermite_simpson, o.refinement);
  else s.refined.reason = "Hermite-Simpson converged from none of its starts: " + s.hermite_simpson.solver_status;
  if (s.refined.certified()) resolve_until_agreement(problem, o.hermite_simpson_intervals, s);
  // The trapezoidal sequence: the coarsest mesh from Hermite–Simpson's tf (every guess when it
  // did not converge), each finer one from the coarser one's solution, multipliers included
  // (warm_start.hpp), and from its tf alone where that does not converge. Only tf is shared with
  // Hermite–Simpson: the meshes, the transcription and the reference it is judged against (the
  // refined arcs) are its own.
  std::optional<SolveResult> coarser;
  for (const int n : o.trapezoidal_meshes) {
    const Transcription t(problem, MeshOptions{CollocationMethod::Trapezoidal, n, {}});
    SolveResult r;
    if (coarser) r = solve_with_ipopt(t, {}, warm_start_point(t, *coarser));
    if (!r.converged()) {
      const std::vector<double> g = coarser               ? std::vector<double>{coarser->final_time}
                                    : hs.best >= 0 ? std::vector<double>{s.hermite_simpson.final_time}
                                                   : guesses(problem, o.final_time_factors);
      MultiStartResult m = solve_multistart(t, g);
      if (m.best < 0 && g.size() == 1) m = solve_multistart(t, guesses(problem, o.final_time_factors));
      r = m.result();
    }
    if (!r.converged()) {
      s.trapezoidal_failure = "trapezoidal N = " + std::to_string(n) + ": " + r.solver_status;
      break;
    }
    s.trapezoidal_times.push_back(r.final_time);
    coarser = std::move(r);
  }
  if (!s.trapezoidal_times.empty()) s.trapezoidal = richardson_extrapolation(s.trapezoidal_times);
  return s;
}

}  // namespace mintime
