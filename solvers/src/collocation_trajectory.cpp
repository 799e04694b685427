#include "mintime/collocation_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mintime/error.hpp"

namespace mintime {

CollocationTrajectory::CollocationTrajectory(const Problem& problem, const SolveResult& r)
    : method_(r.method), final_time_(r.final_time), times_(r.times), states_(r.states), controls_(r.controls) {
  const int n = problem.state_count(), m = problem.control_count();
  const Eigen::Index points = r.times.size();
  if (points < 2 || static_cast<std::size_t>(points) != r.is_node.size())
    throw InvalidInput("result.times", std::to_string(points) + " points", "a solution has at least 2");
  if (r.states.rows() != points || r.states.cols() != n || r.controls.rows() != points || r.controls.cols() != m)
    throw InvalidInput("result.states", std::to_string(r.states.cols()) + " columns",
                       "must fit the problem's " + std::to_string(n) + " states and " + std::to_string(m) +
                           " controls at every point");
  for (Eigen::Index p = 0; p < points; ++p)
    if (r.is_node[static_cast<std::size_t>(p)]) nodes_.push_back(static_cast<int>(p));
  const int np = problem.parameter_count();
  if (r.parameters.size() != np)
    throw InvalidInput("result.parameters", std::to_string(r.parameters.size()) + " values",
                       "must fit the problem's " + std::to_string(np) + " parameters");
  rates_.resize(points, n);
  std::vector<double> z(static_cast<std::size_t>(problem.functions->input_count())), f(static_cast<std::size_t>(n)),
      c(static_cast<std::size_t>(std::max(1, problem.path_count())));
  for (Eigen::Index p = 0; p < points; ++p) {  // z = (x, u, p, t) as PointFunctions takes it
    for (int i = 0; i < n; ++i) z[static_cast<std::size_t>(i)] = r.states(p, i);
    for (int j = 0; j < m; ++j) z[static_cast<std::size_t>(n + j)] = r.controls(p, j);
    for (int k = 0; k < np; ++k) z[static_cast<std::size_t>(n + m + k)] = r.parameters(k);
    if (problem.time_dependent()) z.back() = r.times(p);
    double cost = 0.0;
    problem.functions->values(z.data(), f.data(), c.data(), &cost);
    for (int i = 0; i < n; ++i) rates_(p, i) = f[static_cast<std::size_t>(i)];
  }
}

void CollocationTrajectory::locate(double t, std::size_t& interval, double& s) const {
  if (!(t >= 0.0 && t <= final_time_))
    throw InvalidInput("t", format_value(t), "must lie in [0, tf] = [0, " + format_value(final_time_) + "]");
  // The last node at or before t (the final node belongs to the last interval).
  const auto after =
      std::upper_bound(nodes_.begin(), nodes_.end(), t, [&](double value, int node) { return value < times_(node); });
  interval = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (after - nodes_.begin()) - 1));
  interval = std::min(interval, nodes_.size() - 2);
  const double a = times_(nodes_[interval]), b = times_(nodes_[interval + 1]);
  s = (t - a) / (b - a);
}

Eigen::VectorXd CollocationTrajectory::state(double t) const {
  std::size_t k = 0;
  double s = 0.0;
  locate(t, k, s);
  const int a = nodes_[k], b = nodes_[k + 1];
  const double h = times_(b) - times_(a);
  const Eigen::VectorXd xa = states_.row(a).transpose(), xb = states_.row(b).transpose();
  const Eigen::VectorXd fa = rates_.row(a).transpose(), fb = rates_.row(b).transpose();
  if (method_ == CollocationMethod::Trapezoidal) return xa + h * (s * fa + 0.5 * s * s * (fb - fa));
  // Cubic Hermite basis on s ∈ [0, 1].
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * xa + (s3 - 2 * s2 + s) * h * fa + (-2 * s3 + 3 * s2) * xb + (s3 - s2) * h * fb;
}

Eigen::VectorXd CollocationTrajectory::control(double t) const {
  std::size_t k = 0;
  double s = 0.0;
  locate(t, k, s);
  const int a = nodes_[k], b = nodes_[k + 1];
  const Eigen::VectorXd ua = controls_.row(a).transpose(), ub = controls_.row(b).transpose();
  if (method_ == CollocationMethod::Trapezoidal) return (1 - s) * ua + s * ub;
  // The quadratic through (0, u_a), (½, u_m), (1, u_b): Lagrange's basis.
  const Eigen::VectorXd um = controls_.row(a + 1).transpose();
  return 2 * (s - 0.5) * (s - 1) * ua - 4 * s * (s - 1) * um + 2 * s * (s - 0.5) * ub;
}

}  // namespace mintime
