// Multi-phase problems (multiphase_problem.hpp): one phase is the single-phase problem itself,
// the time runs on across phases, each phase's validation names the phase, and a solution splits
// back into the phases in real time. Known solutions are stated where they are checked.

#include "mintime/multiphase_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "invalid_field.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"

namespace mintime {
namespace {

struct NoLinkage {};

// The shipped double integrator from (π, 0) to rest, |u| ≤ 1, tf guessed at 3.
Problem from_pi_to_rest() {
  DoubleIntegratorProblemOptions o;
  o.start = {std::acos(-1.0), 0.0};
  o.final_time_guess = 3.0;
  return double_integrator_problem(o);
}

// The same problem as a plain single-phase Problem of the model, its bounds and its guess.
Problem plain_from_pi_to_rest() {
  const Problem p = from_pi_to_rest();
  return make_problem("plain", DoubleIntegratorModel{}, p.bounds, p.initial_guess);
}

TEST(MultiPhaseProblem, OnePhaseIsTheSingleProblem) {
  // With one phase, dx/ds = d f on s ∈ [0, 1] with d a parameter is the transcription of
  // dx/dt = f with tf = d: the same defects, so the same optimum (2√π at the NLP's tolerance
  // from the discrete optimum, which both share), to a few times the tolerance 1e-8.
  const Problem di = from_pi_to_rest();
  const MultiPhaseProblem one =
      make_multiphase_problem("one", NoLinkage{}, {}, Phase<DoubleIntegratorModel>{{}, di.bounds, di.initial_guess});
  // The phase's duration starts at its guess, as tf does in the single problem.
  EXPECT_EQ(one.problem.initial_guess.parameters, std::vector<double>{3.0});
  EXPECT_EQ(one.problem.parameter_count(), 1);
  EXPECT_FALSE(one.problem.time_dependent());
  const MeshOptions mesh{CollocationMethod::Trapezoidal, 40, {}};
  const SolveResult phased = solve_with_ipopt(Transcription(one.problem, mesh));
  const SolveResult plain = solve_with_ipopt(Transcription(plain_from_pi_to_rest(), mesh));
  ASSERT_TRUE(phased.converged()) << phased.solver_status;
  ASSERT_TRUE(plain.converged()) << plain.solver_status;
  EXPECT_NEAR(phased.parameters(0), plain.final_time, 1e-8 * plain.final_time);
  EXPECT_NEAR(phased.objective, plain.objective, 1e-8 * plain.objective);
  const std::vector<PhaseTrajectory> phases = one.phase_trajectories(phased);
  ASSERT_EQ(phases.size(), 1u);
  EXPECT_EQ(phases[0].times(phases[0].times.size() - 1), phases[0].duration);
  EXPECT_NEAR(phases[0].states(0, 0), std::acos(-1.0), 1e-12);
}

struct Drive {  // ẋ = u
  static constexpr int state_count = 1;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 1, 1> dynamics(const Eigen::Matrix<S, 1, 1>&, const Eigen::Matrix<S, 1, 1>& u) const {
    return u;
  }
};

struct ClockDrive {  // ẋ = t u, t the problem's time, not the phase's
  static constexpr int state_count = 1;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 1, 1> dynamics(const S& t, const Eigen::Matrix<S, 1, 1>&, const Eigen::Matrix<S, 1, 1>& u) const {
    return Eigen::Matrix<S, 1, 1>(t * u(0));
  }
};

struct Continuity {  // x(0) of phase 2 = x(T1) of phase 1
  static constexpr int linkage_count = 1;
  template <class S>
  Eigen::Matrix<S, 1, 1> linkage(const Eigen::Matrix<S, 2, 1>& x0, const Eigen::Matrix<S, 2, 1>& xf,
                                 const Eigen::Matrix<S, 2, 1>&) const {
    return Eigen::Matrix<S, 1, 1>(x0(1) - xf(0));
  }
};

MultiPhaseProblem clock_problem() {
  ProblemBounds first;
  first.states = {Bound{}};
  first.controls = {Bound{-1.0, 1.0}};
  first.initial = {BoundaryCondition::fixed(0.0)};
  first.final = {BoundaryCondition::fixed(1.0)};
  ProblemBounds second = first;
  second.initial = {BoundaryCondition::free()};
  second.final = {BoundaryCondition::fixed(2.5)};
  return make_multiphase_problem("clock", Continuity{}, {Bound{0.0, 0.0}}, Phase<Drive>{{}, first},
                                 Phase<ClockDrive>{{}, second});
}

TEST(MultiPhaseProblem, TimeRunsOnAcrossThePhases) {
  // Phase 1: u = 1 from 0 to 1, T1 = 1. Phase 2: u = 1 and ẋ = t from t = T1 = 1, so
  // x gains ((1 + T2)² − 1)/2 = 1.5: T2 = 1 (with the phase's own clock from 0 it would be √3).
  // f is constant, then linear in t: both schemes integrate them exactly.
  const MultiPhaseProblem two = clock_problem();
  EXPECT_TRUE(two.problem.time_dependent());
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
    const SolveResult r = solve_with_ipopt(Transcription(two.problem, MeshOptions{method, 16, {}}));
    ASSERT_TRUE(r.converged()) << r.solver_status;
    const std::vector<PhaseTrajectory> phases = two.phase_trajectories(r);
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_NEAR(phases[0].duration, 1.0, 1e-7) << to_string(method);
    EXPECT_NEAR(phases[1].duration, 1.0, 1e-7) << to_string(method);
    EXPECT_NEAR(r.objective, 2.0, 1e-7) << to_string(method);
    EXPECT_DOUBLE_EQ(phases[1].start_time, phases[0].duration);
    EXPECT_DOUBLE_EQ(phases[1].times(0), phases[0].duration);
    EXPECT_NEAR(phases[1].states(0, 0), 1.0, 1e-8);  // the linkage
  }
}

TEST(MultiPhaseProblem, ValidationNamesThePhaseAndTheLinkage) {
  ProblemBounds first;
  first.states = {Bound{}};
  first.controls = {Bound{-1.0, 1.0}};
  first.initial = {BoundaryCondition::fixed(0.0)};
  first.final = {BoundaryCondition::fixed(1.0)};
  ProblemBounds bad = first;
  bad.controls = {Bound{1.0, -1.0}};
  const auto field_of = [](auto make) { return testing::invalid_field(make); };
  EXPECT_EQ(field_of([&] {
              make_multiphase_problem("x", Continuity{}, {Bound{0, 0}}, Phase<Drive>{{}, first}, Phase<Drive>{{}, bad});
            }),
            "phases[1].controls[0]");
  bad = first;
  bad.final_time_max = -1.0;  // the phase's duration bound
  EXPECT_EQ(field_of([&] {
              make_multiphase_problem("x", Continuity{}, {Bound{0, 0}}, Phase<Drive>{{}, bad}, Phase<Drive>{{}, first});
            }),
            "phases[0].final_time_max");
  EXPECT_EQ(field_of([&] {
              make_multiphase_problem("x", Continuity{}, {Bound{0, 0}}, Phase<Drive>{{}, first},
                                      Phase<Drive>{{}, first, InitialGuess{.final_time = 200.0}});
            }),
            "phases[1].initial_guess.final_time");  // above the duration's bound 100
  EXPECT_EQ(field_of([&] {
              make_multiphase_problem("x", Continuity{}, {}, Phase<Drive>{{}, first}, Phase<Drive>{{}, first});
            }),
            "linkage_bounds.size()");
  EXPECT_EQ(
      field_of([&] {
        make_multiphase_problem("x", Continuity{}, {Bound{1, 0}}, Phase<Drive>{{}, first}, Phase<Drive>{{}, first});
      }),
      "linkage_bounds[0]");
  // A phase that adds nothing to the objective is allowed: the other phase's time is there.
  bad = first;
  bad.final_time_weight = 0.0;
  EXPECT_EQ(field_of([&] {
              make_multiphase_problem("x", Continuity{}, {Bound{0, 0}}, Phase<Drive>{{}, bad}, Phase<Drive>{{}, first});
            }),
            "");
  // A solution of another problem does not split.
  const SolveResult other =
      solve_with_ipopt(Transcription(plain_from_pi_to_rest(), MeshOptions{CollocationMethod::Trapezoidal, 10, {}}));
  EXPECT_THROW((void)clock_problem().phase_trajectories(other), InvalidInput);
}

}  // namespace
}  // namespace mintime
