#pragma once
// The arc problem as an Ipopt NLP (private to solvers/): durations d ≥ 0 of arcs with fixed
// controls, minimize Σd subject to the final conditions on x(tf; d), with the exact Jacobian of
// the discrete shooting map and a limited-memory Hessian.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mintime/arc_integrator.hpp"
#include "mintime/bang_bang_trajectory.hpp"
#include "mintime/problem.hpp"

namespace mintime::detail {

/// lower ≤ x_component(tf) ≤ upper.
struct FinalCondition {
  int component;
  double lower;
  double upper;
};

/// x(tf) after the arcs with these durations and, with sensitivities, ∂x(tf)/∂d (n × arcs).
struct Shot {
  Eigen::VectorXd final_state;
  Eigen::MatrixXd duration_jacobian;
};

/// Integrates the arcs of `shape` (controls and steps) with `durations` from its initial state.
Shot shoot(const ArcIntegrator& integrator, const BangBangTrajectory& shape, const Eigen::VectorXd& durations,
           bool sensitivities);

/// Ipopt's outcome on the arc NLP.
struct ArcNlpSolution {
  bool converged = false;
  std::string status;
  int iterations = 0;
  Eigen::VectorXd durations;
  Eigen::VectorXd multipliers;  ///< one per condition, Ipopt's sign (Lagrangian Σd + μᵀg)
};

/// Solves from the durations of `start`; tolerances and limits as given. A solve that stops with
/// Search_Direction_Becomes_Too_Small (the L-BFGS step below machine precision while the dual
/// infeasibility is still above `tolerance`) is restarted once from where it stopped, with fresh
/// curvature pairs. One that still stops short of the tolerances (that, a failed restoration, a
/// step it could not compute, the iteration limit) is solved again from `start` to tolerances
/// 1000 and 100 times looser, and polished from there to the tolerances asked for. The iterations
/// add up, and only Solve_Succeeded at the tolerances asked for counts as converged.
ArcNlpSolution solve_arc_nlp(const Problem& problem, const BangBangTrajectory& start,
                             const std::vector<FinalCondition>& conditions, double tolerance,
                             double constraint_tolerance, int max_iterations);

}  // namespace mintime::detail
