// Example 5: an endpoint constraint that couples the final state's components.
//
// The double integrator ẍ = u, |u| ≤ 1, from rest at the origin to the unit circle of the phase
// plane, x(tf)² + ẋ(tf)² = 1, in minimum time, with x(tf) ≥ 0. Both |x(t)| ≤ t²/2 and |ẋ(t)| ≤ t
// hold for any admissible u, with equality for u ≡ 1 alone, so u ≡ 1 reaches the circle first:
// t⁴/4 + t² = 1, tf = √(2(√2 − 1)) = 0.9101797211 (u ≡ −1 does as well on the side x(tf) < 0,
// which the bound on x(tf) leaves out). ψ = x(tf)² + ẋ(tf)² is an endpoint function of the model,
// bounded to [1, 1]. With u constant, ẋ is linear and x quadratic, which trapezoidal collocation
// integrates exactly: tf comes out to the solver's tolerance.

#include <cstdio>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/ipopt_solver.hpp"

struct DoubleIntegratorToCircle {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  static constexpr int endpoint_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), u(0)};
  }
  /// ψ(x(0), x(tf), tf) = |x(tf)|².
  template <class S>
  Eigen::Matrix<S, 1, 1> endpoint(const Eigen::Matrix<S, 2, 1>&, const Eigen::Matrix<S, 2, 1>& xf, const S&) const {
    return Eigen::Matrix<S, 1, 1>(xf.squaredNorm());
  }
};

int main() {
  using namespace mintime;
  ProblemBounds bounds;
  bounds.states = {Bound{}, Bound{}};
  bounds.controls = {Bound{-1.0, 1.0}};
  bounds.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  bounds.final = {BoundaryCondition::free(0.0, 2.0), BoundaryCondition::free()};
  bounds.endpoint = {Bound{1.0, 1.0}};  // on the unit circle
  const Transcription transcription(make_problem("circle-target", DoubleIntegratorToCircle{}, bounds),
                                    MeshOptions{CollocationMethod::Trapezoidal, 20, {}});
  const SolveResult result = solve_with_ipopt(transcription);
  if (!result.converged()) {
    std::printf("not converged: %s\n", result.solver_status.c_str());
    return 3;
  }
  const auto last = result.states.rows() - 1;
  std::printf("status %s, %d iterations\n", result.solver_status.c_str(), result.iterations);
  std::printf("tf = %.9f (known: 0.9101797211)\n", result.final_time);
  std::printf("x(tf) = (%.9f, %.9f), psi = %.9f, u(0) = %.6f\n", result.states(last, 0), result.states(last, 1),
              result.endpoint_values(0), result.controls(0, 0));
  return 0;
}
