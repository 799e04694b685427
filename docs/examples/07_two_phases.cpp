// Example 7: two phases with their own dynamics and bounds, linkage conditions and free durations.
//
// A cart is driven from rest at 0 to rest at D = 3/4 in minimum time, first by a motor
// (phase 1: ẍ = u, |u| ≤ 1), then by a brake (phase 2: ẍ = −b, 0 ≤ b ≤ 2), each phase as long
// as the solver chooses; the linkage is the hand-over, position and velocity continuous. Known
// answer: the motor pushes at full force, u = 1, for T1 (reaching x = T1²/2 at speed T1) and the
// brake stops at full force, b = 2, in T2 = T1/2 over T1²/4, so D = 3T1²/4: T1 = 1, T2 = 1/2,
// tf = 3/2, hand-over at x = 1/2 with speed 1. (Braking at b < 2 or with the motor, or pushing at
// u < 1, only takes longer.) Each phase is one arc of constant control, whose quadratic x the
// trapezoidal rule integrates exactly, and its discrete optimum is this one to the solver's
// tolerance at any N (1e-9 at N = 20, 80 and 320). Hermite–Simpson's discrete problem, whose
// midpoint controls are free variables, admits slightly faster trajectories that no continuous
// one matches: tf = 1.4999532 at N = 20, 1.4999971 at 80, 1.49999983 at 320, an O(1/N²) undercut.

#include <cstdio>

#include "mintime/ipopt_solver.hpp"
#include "mintime/multiphase_problem.hpp"

struct Motor {  // phase 1: ẍ = u
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), u(0)};
  }
};

struct Brake {  // phase 2: ẍ = −b
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& b) const {
    return {x(1), -b(0)};
  }
};

struct HandOver {  // the stacked states are (x, ẋ) of phase 1, then of phase 2
  static constexpr int linkage_count = 2;
  template <class S>
  Eigen::Matrix<S, 2, 1> linkage(const Eigen::Matrix<S, 4, 1>& x0, const Eigen::Matrix<S, 4, 1>& xf,
                                 const Eigen::Matrix<S, 2, 1>&) const {
    return x0.template tail<2>() - xf.template head<2>();  // phase 2 starts where phase 1 ends
  }
};

int main() {
  using namespace mintime;
  ProblemBounds motor;
  motor.states = {Bound{}, Bound{}};
  motor.controls = {Bound{-1.0, 1.0}};
  motor.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  motor.final = {BoundaryCondition::free(), BoundaryCondition::free()};
  motor.final_time_max = 10.0;  // bounds on the phase's duration; Phase::initial_guess starts it at 1
  ProblemBounds brake = motor;
  brake.controls = {Bound{0.0, 2.0}};
  brake.initial = {BoundaryCondition::free(), BoundaryCondition::free()};
  brake.final = {BoundaryCondition::fixed(0.75), BoundaryCondition::fixed(0.0)};
  const MultiPhaseProblem cart = make_multiphase_problem("motor-then-brake", HandOver{}, {Bound{0, 0}, Bound{0, 0}},
                                                         Phase<Motor>{{}, motor}, Phase<Brake>{{}, brake});
  const SolveResult result =
      solve_with_ipopt(Transcription(cart.problem, MeshOptions{CollocationMethod::Trapezoidal, 20, {}}));
  if (!result.converged()) {
    std::printf("not converged: %s\n", result.solver_status.c_str());
    return 3;
  }
  const std::vector<PhaseTrajectory> phases = cart.phase_trajectories(result);
  std::printf("status %s, %d iterations\n", result.solver_status.c_str(), result.iterations);
  std::printf("T1 = %.9f, T2 = %.9f, tf = %.9f (known: 1, 1/2, 3/2)\n", phases[0].duration, phases[1].duration,
              result.objective);
  std::printf("hand-over at x = %.9f with speed %.9f (known: 1/2, 1)\n", phases[1].states(0, 0),
              phases[1].states(0, 1));
  return 0;
}
