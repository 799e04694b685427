// refine_switching_times: bang-bang optima refined from collocation to near rounding, against
// closed forms; the torque-limited arm from every mesh alike; problems it must decline.

#include "mintime/switching_time_refinement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/arm_problems.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/dubins_car_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/random.hpp"
#include "problem_factory.hpp"

namespace mintime {
namespace {

const double pi = std::acos(-1.0);

SolveResult collocate(const Problem& p, CollocationMethod method, int intervals) {
  return solve_with_ipopt(Transcription(p, MeshOptions{method, intervals, {}}));
}


const char* name(CollocationMethod m) { return m == CollocationMethod::Trapezoidal ? "trapezoidal" : "hermite-simpson"; }

TEST(SwitchingTimeRefinement, DoubleIntegratorMatchesTheClosedFormToRounding) {
  // From (π, 0) with |u| ≤ 1: tf = 2√π, switch at √π; with bounds (−2, 0.5) from (−3, 0.5) the
  // closed form of double_integrator.hpp. Fehlberg 7(8) is exact on the quadratic arcs, so what
  // is left is the arc NLP's tolerance (1e-13): 1e-12 holds from every mesh, coarse or fine.
  struct Case {
    Eigen::Vector2d start;
    ControlBounds bounds;
  };
  for (const Case& c : {Case{{pi, 0.0}, {-1.0, 1.0}}, Case{{-3.0, 0.5}, {-2.0, 0.5}}}) {
    DoubleIntegratorProblemOptions o;
    o.start = c.start;
    o.bounds = c.bounds;
    const Problem p = double_integrator_problem(o);
    const BangBangPlan<double> plan = bang_bang_plan(Eigen::Vector2d(c.start), c.bounds);
    for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson})
      for (const int n : {20, 50, 200}) {
        const SolveResult s = collocate(p, method, n);
        ASSERT_TRUE(s.converged()) << name(method) << " " << n;
        const RefinementResult r = refine_switching_times(p, s);
        ASSERT_EQ(r.status, RefinementStatus::Refined) << r.reason;
        EXPECT_NEAR(r.final_time, plan.total(), 1e-12) << name(method) << " N = " << n;
        ASSERT_EQ(r.switch_times[0].size(), 1u);
        EXPECT_NEAR(r.switch_times[0][0], plan.first_duration, 1e-12) << name(method) << " N = " << n;
        EXPECT_EQ(r.trajectory.arcs[0].control(0), plan.first_control);
        EXPECT_LE(r.terminal_defect, 1e-13);
        EXPECT_LE(r.integrator_error, 1e-12);
        EXPECT_TRUE(r.certified()) << name(method) << " N = " << n;
        EXPECT_DOUBLE_EQ(r.collocation_final_time, s.final_time);
      }
  }
}

TEST(SwitchingTimeRefinement, RandomDoubleIntegratorStatesMatchTheClosedForm) {
  // Seeded states and bounds, from trapezoidal N = 50; some first arcs are shorter than an
  // interval, which the structure takes as a possible arc and the arc NLP keeps or removes.
  RandomEngine engine(1212);
  for (int k = 0; k < 60; ++k) {
    DoubleIntegratorProblemOptions o;
    o.start = {uniform(engine, -4.0, 4.0), uniform(engine, -2.0, 2.0)};
    o.bounds = {-uniform(engine, 0.5, 2.0), uniform(engine, 0.5, 2.0)};
    o.final_time_guess = 2.0;
    const Problem p = double_integrator_problem(o);
    const BangBangPlan<double> plan = bang_bang_plan(Eigen::Vector2d(o.start), o.bounds);
    const SolveResult s = collocate(p, CollocationMethod::Trapezoidal, 50);
    ASSERT_TRUE(s.converged()) << o.start.transpose();
    const RefinementResult r = refine_switching_times(p, s);
    ASSERT_EQ(r.status, RefinementStatus::Refined) << o.start.transpose() << ": " << r.reason;
    EXPECT_NEAR(r.final_time, plan.total(), 1e-12 * std::max(1.0, plan.total())) << o.start.transpose();
    EXPECT_TRUE(r.certified()) << o.start.transpose();
  }
}

TEST(SwitchingTimeRefinement, TripleIntegratorSwitchesAtOneAndThree) {
  // Rest to rest over distance 2 with |jerk| ≤ 1: arcs of 1, 2 and 1 s (Athans & Falb 1966,
  // §7.3); Fehlberg 7(8) is exact on the cubic arcs.
  const Problem p = testing::triple_integrator_problem(3.0);
  const SolveResult s = collocate(p, CollocationMethod::HermiteSimpson, 30);
  ASSERT_TRUE(s.converged());
  const RefinementResult r = refine_switching_times(p, s);
  ASSERT_EQ(r.status, RefinementStatus::Refined) << r.reason;
  EXPECT_NEAR(r.final_time, 4.0, 1e-12);
  ASSERT_EQ(r.switch_times[0].size(), 2u);
  EXPECT_NEAR(r.switch_times[0][0], 1.0, 1e-12);
  EXPECT_NEAR(r.switch_times[0][1], 3.0, 1e-12);
  EXPECT_TRUE(r.certified());
}

TEST(SwitchingTimeRefinement, TorqueLimitedArmAgreesFromEveryMesh) {
  // The paper's arm with |τᵢ| ≤ 30 N·m has no closed form. Collocation's tf moves by 1e-5 to 1e-4
  // between meshes (the switches fall inside intervals); refined, tf and the three switch times
  // must agree to 1e-10 from trapezoidal and Hermite–Simpson at N = 50, 100, 200 (their
  // first-order error from the integrator, final_time_error, is near 1e-12). Each collocation is
  // the best of three tf guesses, since Hermite–Simpson from some guesses ends in the local
  // minimum near 0.8714 (docs/solvers.md).
  const Problem p = arm_torque_problem(ArmCase{}, Eigen::Vector2d(30.0, 30.0));
  std::optional<RefinementResult> reference;
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson})
    for (const int n : {50, 100, 200}) {
      const MultiStartResult m = solve_multistart(Transcription(p, MeshOptions{method, n, {}}), {0.5, 1.0, 2.0});
      ASSERT_GE(m.best, 0) << name(method) << " " << n;
      const RefinementResult r = refine_switching_times(p, m.result());
      ASSERT_EQ(r.status, RefinementStatus::Refined) << name(method) << " N = " << n << ": " << r.reason;
      EXPECT_TRUE(r.certified()) << name(method) << " N = " << n;
      EXPECT_LE(r.final_time_error, 1e-11);
      ASSERT_EQ(r.switch_times[0].size(), 1u);
      ASSERT_EQ(r.switch_times[1].size(), 2u);
      if (!reference) {
        reference = r;
        continue;
      }
      EXPECT_NEAR(r.final_time, reference->final_time, 1e-10) << name(method) << " N = " << n;
      for (int j = 0; j < 2; ++j)
        for (std::size_t s = 0; s < r.switch_times[static_cast<std::size_t>(j)].size(); ++s)
          EXPECT_NEAR(r.switch_times[static_cast<std::size_t>(j)][s], reference->switch_times[static_cast<std::size_t>(j)][s], 1e-10)
              << name(method) << " N = " << n << " control " << j;
    }
  // Against the finest collocation on record (docs/solvers.md: 0.862269353 at trapezoidal
  // N = 400, whose error is of the order T/N² = 5e-6).
  EXPECT_NEAR(reference->final_time, 0.862269353, 5e-6);
}

TEST(SwitchingTimeRefinement, ALocalMinimumPassesTheCertificateToo) {
  // Pontryagin's conditions are necessary, not sufficient: Hermite–Simpson at N = 50 from a tf
  // guess of 0.5 ends near 0.8714 with the global optimum's switching pattern, and its refinement
  // is a certified extremal 1 % slower. Telling the two apart takes several starts.
  Problem p = arm_torque_problem(ArmCase{}, Eigen::Vector2d(30.0, 30.0));
  p.initial_guess.final_time = 0.5;
  const SolveResult s = collocate(p, CollocationMethod::HermiteSimpson, 50);
  ASSERT_TRUE(s.converged());
  ASSERT_NEAR(s.final_time, 0.8715, 1e-3);
  const RefinementResult r = refine_switching_times(p, s);
  ASSERT_EQ(r.status, RefinementStatus::Refined) << r.reason;
  EXPECT_TRUE(r.certified());
  EXPECT_GT(r.final_time, 0.8714);
}

TEST(SwitchingTimeRefinement, AnArcThatShrinksToZeroIsRemoved) {
  // From (π, 0) with a third arc the optimum does not have: the arc NLP drives it to zero, it is
  // removed, and the re-solve gives the closed form.
  DoubleIntegratorProblemOptions o;
  o.start = {pi, 0.0};
  const Problem p = double_integrator_problem(o);
  BangBangTrajectory start;
  start.initial_state = Eigen::Vector2d(pi, 0.0);
  for (const double u : {-1.0, 1.0, -1.0}) start.arcs.push_back({Eigen::VectorXd::Constant(1, u), 1.2, 1});
  const RefinementResult r = refine_arcs(p, start);
  ASSERT_EQ(r.status, RefinementStatus::Refined) << r.reason;
  EXPECT_EQ(r.removed_arcs, 1);
  ASSERT_EQ(r.trajectory.arcs.size(), 2u);
  EXPECT_NEAR(r.final_time, 2.0 * std::sqrt(pi), 1e-12);
  EXPECT_TRUE(r.certified());
}

TEST(SwitchingTimeRefinement, AnActiveFinalInequalityIsMetExactly) {
  // From (π, 0) to x1 ≤ 0 with x2 free: full braking, x1 = π − t²/2 reaches 0 at √(2π); the
  // bound is active, its multiplier positive (Ipopt's sign for an upper bound), and the arc NLP
  // does not relax it.
  DoubleIntegratorProblemOptions o;
  o.start = {pi, 0.0};
  Problem p = double_integrator_problem(o);
  p.bounds.final = {BoundaryCondition::free(-infinity, 0.0), BoundaryCondition::free()};
  p.initial_guess.final_time = 2.0;
  const SolveResult s = collocate(p, CollocationMethod::HermiteSimpson, 30);
  ASSERT_TRUE(s.converged());
  const RefinementResult r = refine_switching_times(p, s);
  ASSERT_EQ(r.status, RefinementStatus::Refined) << r.reason;
  EXPECT_NEAR(r.final_time, std::sqrt(2.0 * pi), 1e-12);
  EXPECT_TRUE(r.switch_times[0].empty());
  EXPECT_LE(r.final_state(0), 1e-13);
  EXPECT_GT(r.terminal_multipliers(0), 0.0);
  EXPECT_EQ(r.terminal_multipliers(1), 0.0);
  EXPECT_TRUE(r.certified());
}

TEST(SwitchingTimeRefinement, AStateOnTheSwitchingCurveIsOneArc) {
  // From (−2, 2), on the curve x1 = −x2|x2|/2: u = −1 for 2 s reaches the origin, no switch. One
  // arc meets two final conditions only by coincidence, so the arc NLP is posed with a second arc,
  // which it shrinks to zero and which stays as an empty arc.
  DoubleIntegratorProblemOptions o;
  o.start = {-2.0, 2.0};
  const Problem p = double_integrator_problem(o);
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
    const SolveResult s = collocate(p, method, 50);
    ASSERT_TRUE(s.converged());
    const RefinementResult r = refine_switching_times(p, s);
    ASSERT_EQ(r.status, RefinementStatus::Refined) << r.reason;
    EXPECT_NEAR(r.final_time, 2.0, 1e-12) << name(method);
    EXPECT_TRUE(r.switch_times[0].empty()) << name(method);
    EXPECT_TRUE(r.certified()) << name(method);
  }
}

TEST(SwitchingTimeRefinement, AStructureThatCannotReachTheTargetFails) {
  // +1 then −1 from (π, 0) only moves away from the origin: no durations meet x(tf) = 0.
  DoubleIntegratorProblemOptions o;
  o.start = {pi, 0.0};
  BangBangTrajectory start;
  start.initial_state = Eigen::Vector2d(pi, 0.0);
  for (const double u : {1.0, -1.0}) start.arcs.push_back({Eigen::VectorXd::Constant(1, u), 1.0, 1});
  const RefinementResult r = refine_arcs(double_integrator_problem(o), start);
  EXPECT_EQ(r.status, RefinementStatus::Failed);
  EXPECT_NE(r.reason.find("did not converge"), std::string::npos) << r.reason;
}

TEST(SwitchingTimeRefinement, DeclinesASingularArc) {
  // The Dubins car's straight segment is singular: declined with the arc named, nothing refined.
  const Problem p = dubins_car_problem();
  const SolveResult s = collocate(p, CollocationMethod::HermiteSimpson, 40);
  ASSERT_TRUE(s.converged());
  const RefinementResult r = refine_switching_times(p, s);
  EXPECT_EQ(r.status, RefinementStatus::NotApplicable);
  EXPECT_NE(r.reason.find("interior (singular or smooth) arc: control 0 on"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.structure.bang_bang());
  EXPECT_TRUE(r.trajectory.arcs.empty());
  EXPECT_DOUBLE_EQ(r.collocation_final_time, s.final_time);
}

TEST(SwitchingTimeRefinement, DeclinesWhatSwitchingTimesDoNotDescribe) {
  // Path constraints (the acceleration-bounded arm), a running cost (the factory's nonlinear
  // test problem), a fixed final time, and a collocation solve that did not converge.
  const Problem arm = arm_acceleration_problem(ArmCase{}, {}, ArmJoints::Joint2);
  const SolveResult a = collocate(arm, CollocationMethod::Trapezoidal, 50);
  ASSERT_TRUE(a.converged());
  RefinementResult r = refine_switching_times(arm, a);
  EXPECT_EQ(r.status, RefinementStatus::NotApplicable);
  EXPECT_NE(r.reason.find("path constraint"), std::string::npos) << r.reason;

  const Problem nonlinear = testing::nonlinear_test_problem();
  const SolveResult n = collocate(nonlinear, CollocationMethod::Trapezoidal, 20);
  r = refine_switching_times(nonlinear, n);
  EXPECT_EQ(r.status, RefinementStatus::NotApplicable);
  EXPECT_NE(r.reason.find("running cost"), std::string::npos) << r.reason;

  // A fixed final time (4 s, above the minimum 2√π from (π, 0)): not minimum time.
  Problem fixed = testing::factory_problem("double-integrator");
  fixed.bounds.final_time_min = fixed.bounds.final_time_max = fixed.initial_guess.final_time = 4.0;
  const SolveResult f = collocate(fixed, CollocationMethod::Trapezoidal, 30);
  ASSERT_TRUE(f.converged()) << f.solver_status;
  r = refine_switching_times(fixed, f);
  EXPECT_EQ(r.status, RefinementStatus::NotApplicable);
  EXPECT_NE(r.reason.find("the final time is fixed"), std::string::npos) << r.reason;

  SolveResult failed;
  failed.status = SolveStatus::IterationLimit;
  failed.solver_status = "Maximum_Iterations_Exceeded";
  r = refine_switching_times(double_integrator_problem({}), failed);
  EXPECT_EQ(r.status, RefinementStatus::NotApplicable);
  EXPECT_NE(r.reason.find("Maximum_Iterations_Exceeded"), std::string::npos) << r.reason;
}

TEST(SwitchingTimeRefinement, RefusesBadOptionsByName) {
  const Problem p = double_integrator_problem({});
  RefinementOptions o;
  o.integration_tolerance = 0.0;
  try {
    (void)refine_switching_times(p, SolveResult{}, o);
    FAIL() << "accepted integration_tolerance = 0";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "integration_tolerance");
  }
  o = {};
  o.max_steps = 1;
  EXPECT_THROW((void)refine_switching_times(p, SolveResult{}, o), InvalidInput);
}

}  // namespace
}  // namespace mintime
