// Example 2: the triple integrator, jerk-limited rest-to-rest motion.
//
// States (position, velocity, acceleration), control the jerk |j| ≤ 1. From rest at distance d
// to rest at 0 the optimum is bang-bang with two switches, jerk −1, +1, −1 for τ, 2τ, τ, which
// moves the position by 2τ³: tf = 4 (d/2)^(1/3) (Athans & Falb 1966, §7.3). With d = 2, tf = 4
// and the switches fall at 1 and 3, on nodes of a 40-interval mesh, where Hermite–Simpson's cubic
// states are exact: tf comes out as 4 to the solver's tolerance.

#include <cmath>
#include <cstdio>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/ipopt_solver.hpp"

struct TripleIntegrator {
  static constexpr int state_count = 3;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), x(2), u(0)};
  }
};

int main() {
  using namespace mintime;
  ProblemBounds bounds;
  bounds.states = {Bound{}, Bound{}, Bound{}};
  bounds.controls = {Bound{-1.0, 1.0}};
  bounds.initial = {BoundaryCondition::fixed(2.0), BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  bounds.final = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  const Transcription transcription(make_problem("triple-integrator", TripleIntegrator{}, bounds, {.final_time = 2.0}),
                                    MeshOptions{CollocationMethod::HermiteSimpson, 40, {}});
  const SolveResult result = solve_with_ipopt(transcription);
  if (!result.converged()) {
    std::printf("not converged: %s\n", result.solver_status.c_str());
    return 3;
  }
  std::printf("status %s, %d iterations\n", result.solver_status.c_str(), result.iterations);
  std::printf("tf = %.6f (known: 4)\n", result.final_time);
  std::printf("jerk switches at:");
  for (const double t : control_switch_times(result, 0, 1e-6)) std::printf(" %.4f", t);
  std::printf(" (known: 1, 3)\n");
  return 0;
}
