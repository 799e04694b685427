#pragma once
// A converged collocation solution as functions of time, through the transcription's own
// interpolants (Betts, "Practical Methods for Optimal Control Using Nonlinear Programming", 2nd
// ed., 2010, §4.6; as Drake's ReconstructStateTrajectory): on each interval [t_k, t_k+1],
//   trapezoidal     u linear between the nodes; x the quadratic with x(t_k) = x_k and
//                   ẋ linear from f_k to f_k+1 (it meets x_k+1 because the defect is zero),
//   Hermite–Simpson u the quadratic through u_k, u_m, u_k+1; x the cubic Hermite of x_k, x_k+1,
//                   f_k, f_k+1 (whose midpoint value and slope are x_m and f_m at a zero defect).
// So the interpolants honour the collocation equations, and they are exact wherever the scheme is.

#include <Eigen/Core>
#include <vector>

#include "mintime/problem.hpp"
#include "mintime/solve_result.hpp"

namespace mintime {

/// x(t) and u(t) of a SolveResult for any t in [0, tf].
class CollocationTrajectory {
 public:
  /// Throws InvalidInput when `result` has no trajectory or does not fit `problem`.
  CollocationTrajectory(const Problem& problem, const SolveResult& result);

  [[nodiscard]] double final_time() const { return final_time_; }
  /// x(t); InvalidInput (field `t`) outside [0, tf].
  [[nodiscard]] Eigen::VectorXd state(double t) const;
  /// u(t); InvalidInput (field `t`) outside [0, tf].
  [[nodiscard]] Eigen::VectorXd control(double t) const;

 private:
  // The interval holding t, and where in it (s in [0, 1]).
  void locate(double t, std::size_t& interval, double& s) const;

  CollocationMethod method_;
  double final_time_;
  std::vector<int> nodes_;  // the points that are mesh nodes, in order
  Eigen::VectorXd times_;
  Eigen::MatrixXd states_, controls_, rates_;  // one row per point; rates_ = f(x_p, u_p)
};

}  // namespace mintime
