// Example 1: a user-defined minimum-time problem in one short file.
//
// A car at unit speed with turning rate |ω| ≤ 1 (Dubins 1957): states (x, y, ψ), control ω,
//   ẋ = cos ψ,  ẏ = sin ψ,  ψ̇ = ω.
// From the origin heading along +x to the point (2, 2), heading free. The shortest path is a
// left arc on the unit circle about (0, 1), then the tangent line to the point: the tangent
// touches at (sin φ, 1 − cos φ) with cos φ = 3/5, and is √(|(2, 2) − (0, 1)|² − 1) = 2 long, so
// tf = φ + 2 = 2 + atan(4/3) = 2.927295. On the straight segment ω = 0 is a singular arc, where
// collocation is free to let ω oscillate; tf is still accurate. The switching-time refinement,
// which sharpens bang-bang optima, sees the singular arc and declines.
//
// Build: part of the project (build/bin/example_01_dubins_car). Run it without arguments.

#include <cmath>
#include <cstdio>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/switching_time_refinement.hpp"

/// The model: written once, for any scalar type S (double, or AD inside the solver).
struct DubinsCar {
  static constexpr int state_count = 3;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    using std::cos;
    using std::sin;
    return {cos(x(2)), sin(x(2)), u(0)};
  }
};

int main() {
  using namespace mintime;
  ProblemBounds bounds;
  bounds.states = {Bound{}, Bound{}, Bound{}};
  bounds.controls = {Bound{-1.0, 1.0}};
  bounds.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  bounds.final = {BoundaryCondition::fixed(2.0), BoundaryCondition::fixed(2.0), BoundaryCondition::free()};
  const Problem problem = make_problem("dubins-car", DubinsCar{}, bounds, InitialGuess{.final_time = 4.0});

  const Transcription transcription(problem, MeshOptions{CollocationMethod::HermiteSimpson, 40, {}});
  const SolveResult result = solve_with_ipopt(transcription);
  if (!result.converged()) {
    std::printf("not converged: %s\n", result.solver_status.c_str());
    return 3;
  }
  std::printf("status %s, %d iterations\n", result.solver_status.c_str(), result.iterations);
  std::printf("tf = %.6f (known: 2 + atan(4/3) = %.6f)\n", result.final_time, 2.0 + std::atan(4.0 / 3.0));
  std::printf("final heading %.6f (known: atan(4/3) = %.6f)\n", result.states(result.states.rows() - 1, 2),
              std::atan(4.0 / 3.0));
  const RefinementResult refined = refine_switching_times(problem, result);
  std::printf("refinement %s: %s\n", to_string(refined.status).c_str(), refined.reason.c_str());
  return 0;
}
