// A user's program against the installed mintime: collocation solves with known answers, one of
// them a two-phase problem written against the installed templates (multiphase_problem.hpp).

#include <cmath>
#include <cstdio>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/multiphase_problem.hpp"
#include "mintime/verification.hpp"

struct Continuity {  // phase 2 starts where phase 1 ends
  static constexpr int linkage_count = 2;
  template <class S>
  Eigen::Matrix<S, 2, 1> linkage(const Eigen::Matrix<S, 4, 1>& x0, const Eigen::Matrix<S, 4, 1>& xf,
                                 const Eigen::Matrix<S, 2, 1>&) const {
    return x0.template tail<2>() - xf.template head<2>();
  }
};

int main() {
  mintime::DoubleIntegratorProblemOptions o;
  o.start = {3.14159265358979, 0.0};
  o.final_time_guess = 3;
  // The double integrator from (π, 0): tf = 2√π = 3.5449077 (Hermite–Simpson, switch on a node).
  const auto r = mintime::solve_with_ipopt(mintime::Transcription(
      mintime::double_integrator_problem(o), {mintime::CollocationMethod::HermiteSimpson, 50, {}}));
  std::printf("%s %.8f\n", r.solver_status.c_str(), r.final_time);
  // Rest at 0 to rest at 3/4 pushing with u ≤ 1, then braking with u ≥ −2: T1 = 1, T2 = 1/2
  // (docs/examples/07_two_phases.cpp), exact with trapezoidal collocation.
  using mintime::Bound, mintime::BoundaryCondition;
  mintime::ProblemBounds push;
  push.states = {Bound{}, Bound{}};
  push.controls = {Bound{-1.0, 1.0}};
  push.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  push.final = {BoundaryCondition::free(), BoundaryCondition::free()};
  push.final_time_max = 10.0;
  mintime::ProblemBounds brake = push;
  brake.controls = {Bound{-2.0, 0.0}};
  brake.initial = push.final;
  brake.final = {BoundaryCondition::fixed(0.75), BoundaryCondition::fixed(0.0)};
  // ẍ = u in each phase (the installed DoubleIntegratorModel); the bounds on u tell them apart.
  using Push = mintime::Phase<mintime::DoubleIntegratorModel>;
  const mintime::MultiPhaseProblem two = mintime::make_multiphase_problem(
      "push-then-brake", Continuity{}, {Bound{0, 0}, Bound{0, 0}}, Push{{}, push}, Push{{}, brake});
  const auto s =
      mintime::solve_with_ipopt(mintime::Transcription(two.problem, {mintime::CollocationMethod::Trapezoidal, 20, {}}));
  std::printf("%s %.8f\n", s.solver_status.c_str(), s.objective);
  return r.converged() && std::abs(r.final_time - 3.5449077018) < 1e-5 && s.converged() &&
                 std::abs(s.objective - 1.5) < 1e-6
             ? 0
             : 1;
}
