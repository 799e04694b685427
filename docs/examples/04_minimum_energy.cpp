// Example 4: minimum energy in a fixed time, an objective other than time.
//
// The double integrator ẍ = u, unbounded u, from rest at 0 to rest at 1 in exactly T = 1,
// minimizing ∫₀ᵀ u² dt. Pontryagin: λ̇₁ = 0, λ̇₂ = −λ₁ and u = −λ₂/2 is linear in t; the boundary
// conditions give u(t) = 6 − 12t and J = ∫ (6 − 12t)² dt = 12 (in general 12 d²/T³ for a distance
// d; Bryson & Ho 1975, §2.7, as the "rendezvous" problem). The final time is fixed by equal bounds
// and its weight is 0, so the objective is the running cost alone. Hermite–Simpson's states are
// cubic and its control linear on each interval, which the scheme and Simpson's rule integrate
// exactly: its optimum is the continuous one sampled, J = 12 and u(0) = −u(T) = 6 to the solver's
// tolerance at any N (trapezoidal collocation is off by O(1/N²): 12.0295 at N = 40).

#include <cstdio>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/ipopt_solver.hpp"

struct DoubleIntegratorEnergy {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), u(0)};
  }
  template <class S>
  S running_cost(const Eigen::Matrix<S, 2, 1>&, const Eigen::Matrix<S, 1, 1>& u) const {
    return u(0) * u(0);
  }
};

int main() {
  using namespace mintime;
  ProblemBounds bounds;
  bounds.states = {Bound{}, Bound{}};
  bounds.controls = {Bound{}};
  bounds.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  bounds.final = {BoundaryCondition::fixed(1.0), BoundaryCondition::fixed(0.0)};
  bounds.final_time_min = bounds.final_time_max = 1.0;  // tf fixed at T = 1 (the initial guess's tf is 1 too)
  bounds.final_time_weight = 0.0;  // J = ∫ u² dt alone
  const Transcription transcription(make_problem("minimum-energy", DoubleIntegratorEnergy{}, bounds),
                                    MeshOptions{CollocationMethod::HermiteSimpson, 20, {}});
  const SolveResult result = solve_with_ipopt(transcription);
  if (!result.converged()) {
    std::printf("not converged: %s\n", result.solver_status.c_str());
    return 3;
  }
  const auto last = result.controls.rows() - 1;
  std::printf("status %s, %d iterations\n", result.solver_status.c_str(), result.iterations);
  std::printf("J = %.9f (known: 12), tf = %.9f\n", result.objective, result.final_time);
  std::printf("u(0) = %.9f, u(T) = %.9f (known: 6, -6)\n", result.controls(0, 0), result.controls(last, 0));
  return 0;
}
