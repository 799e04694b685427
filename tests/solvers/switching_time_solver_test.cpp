// NLopt on switching times: the independent method, against closed forms it does not use.

#include "mintime/switching_time_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/double_integrator.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/random.hpp"
#include "problem_factory.hpp"

namespace mintime {
namespace {


TEST(SwitchingTimeSolver, DoubleIntegratorFromRandomStatesMatchesTheClosedForm) {
  // One switch; RK4 is exact on the quadratic arcs, so tf and the switch agree with T(x0) and
  // the closed-form switch to the NLP's tolerances (1e-8 leaves room).
  RandomEngine engine(51);
  for (int n = 0; n < 20; ++n) {
    DoubleIntegratorProblemOptions o;
    o.start = {uniform(engine, -3.0, 3.0), uniform(engine, -2.0, 2.0)};
    o.bounds = {-uniform(engine, 0.5, 2.0), uniform(engine, 0.5, 2.0)};
    const BangBangPlan<double> plan = bang_bang_plan(Eigen::Vector2d(o.start), o.bounds);
    const SwitchingTimeResult r = solve_switching_times(double_integrator_problem(o));
    ASSERT_TRUE(r.converged) << r.status << " from " << o.start.transpose();
    EXPECT_NEAR(r.final_time, plan.total(), 1e-8) << o.start.transpose();
    EXPECT_NEAR(r.switch_times[0], plan.first_duration, 1e-8) << o.start.transpose();
    EXPECT_EQ(r.first_control, plan.first_control);
  }
}

TEST(SwitchingTimeSolver, TripleIntegratorWithTwoSwitches) {
  // Rest to rest over distance 2 with |jerk| ≤ 1: arcs τ, 2τ, τ with 2τ³ = 2, so tf = 4 and the
  // switches are at 1 and 3 (Athans & Falb 1966, §7.3). RK4 is exact on the cubic arcs.
  SwitchingTimeOptions o;
  o.switches = 2;
  const SwitchingTimeResult r = solve_switching_times(testing::triple_integrator_problem(), o);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_NEAR(r.final_time, 4.0, 1e-8);
  ASSERT_EQ(r.switch_times.size(), 2u);
  EXPECT_NEAR(r.switch_times[0], 1.0, 1e-8);
  EXPECT_NEAR(r.switch_times[1], 3.0, 1e-8);
}

TEST(SwitchingTimeSolver, RejectsWhatItCannotParameterize) {
  ProblemBounds b;
  b.states = {Bound{}, Bound{}};
  b.controls = {Bound{-1.0, 1.0}};
  b.initial = {BoundaryCondition::fixed(1.0), BoundaryCondition::fixed(0.0)};
  b.final = {BoundaryCondition::fixed(0.0), BoundaryCondition::free()};
  try {
    solve_switching_times(make_problem("di", DoubleIntegratorModel{}, b));
    FAIL() << "a free final state was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "final[1]");
  }
}

}  // namespace
}  // namespace mintime
