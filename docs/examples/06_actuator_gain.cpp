// Example 6: a free static parameter, an actuator's gain chosen with the trajectory.
//
// The double integrator ẍ = p·u with a gain p that is not given but chosen, rest at 0 to rest at
// 1 in exactly T = 1, minimizing the control energy plus the gain's price: J = ∫₀ᵀ u² dt + c·p.
// For a fixed p the acceleration p·u must be the minimum-energy one, 6 − 12t (example 4), so
// u = (6 − 12t)/p and ∫ u² dt = 12/p²; then J(p) = 12/p² + c·p is least where 24/p³ = c. With
// c = 3: p* = 2, J* = 3 + 6 = 9, u(t) = 3 − 6t. Hermite–Simpson integrates a linear u and cubic
// states exactly (example 4), so for every p its J is 12/p² + c·p itself: the optimum is the
// continuous one, p = 2 and J = 9 to the solver's tolerance, at any N.

#include <cstdio>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/ipopt_solver.hpp"

struct ActuatorGain {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  static constexpr int parameter_count = 1;  // p, bounded by ProblemBounds::parameters
  static constexpr double price = 3.0;       // c
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u,
                                  const Eigen::Matrix<S, 1, 1>& p) const {
    return {x(1), p(0) * u(0)};
  }
  template <class S>
  S running_cost(const Eigen::Matrix<S, 2, 1>&, const Eigen::Matrix<S, 1, 1>& u) const {
    return u(0) * u(0);
  }
  template <class S>
  S mayer_cost(const Eigen::Matrix<S, 2, 1>&, const Eigen::Matrix<S, 2, 1>&, const S&,
               const Eigen::Matrix<S, 1, 1>& p) const {
    return price * p(0);
  }
};

int main() {
  using namespace mintime;
  ProblemBounds bounds;
  bounds.states = {Bound{}, Bound{}};
  bounds.controls = {Bound{}};
  bounds.parameters = {Bound{0.1, 10.0}};  // the default guess starts p at their middle, 5.05
  bounds.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  bounds.final = {BoundaryCondition::fixed(1.0), BoundaryCondition::fixed(0.0)};
  bounds.final_time_min = bounds.final_time_max = 1.0;  // tf fixed at T = 1 (the initial guess's tf is 1 too)
  bounds.final_time_weight = 0.0;  // J = ∫ u² dt + c p
  const Transcription transcription(make_problem("actuator-gain", ActuatorGain{}, bounds),
                                    MeshOptions{CollocationMethod::HermiteSimpson, 20, {}});
  const SolveResult result = solve_with_ipopt(transcription);
  if (!result.converged()) {
    std::printf("not converged: %s\n", result.solver_status.c_str());
    return 3;
  }
  const auto last = result.controls.rows() - 1;
  std::printf("status %s, %d iterations\n", result.solver_status.c_str(), result.iterations);
  std::printf("p = %.9f (known: 2), J = %.9f (known: 9)\n", result.parameters(0), result.objective);
  std::printf("u(0) = %.9f, u(T) = %.9f (known: 3, -3)\n", result.controls(0, 0), result.controls(last, 0));
  return 0;
}
