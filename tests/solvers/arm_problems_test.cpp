// The arm's minimum-time problems by collocation: the acceleration-bounded ones against the
// closed form, the torque-bounded one for convergence, bang-bang structure and mesh stability.

#include "mintime/arm_problems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/ipopt_solver.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;
// |θ̈ᵢ| ≤ 1 makes each joint a double integrator: joint 1 moves 5π/6, joint 2 moves π.
const double t1_closed = 2.0 * std::sqrt(5.0 * pi / 6.0);  // 3.23604
const double t2_closed = 2.0 * std::sqrt(pi);              // 3.54491

SolveResult solve(const Problem& p, CollocationMethod method, int intervals) {
  return solve_with_ipopt(Transcription(p, MeshOptions{method, intervals, {}}));
}

TEST(ArmAccelerationProblem, JointTwoMatchesTheClosedFormWithBothMethods) {
  // Same tolerances as the double integrator: trapezoidal overestimates by ≈ T/N² (2T/N² allowed),
  // Hermite–Simpson with the switch on a node is exact to the NLP tolerance.
  const Problem p = arm_acceleration_problem(ArmCase{}, {}, ArmJoints::Joint2);
  const SolveResult trap = solve(p, CollocationMethod::Trapezoidal, 100);
  ASSERT_TRUE(trap.converged()) << trap.solver_status;
  EXPECT_NEAR(trap.final_time, t2_closed, 2.0 * t2_closed / (100 * 100));
  const SolveResult hs = solve(p, CollocationMethod::HermiteSimpson, 50);
  ASSERT_TRUE(hs.converged()) << hs.solver_status;
  EXPECT_NEAR(hs.final_time, t2_closed, 1e-5);
  // θ̈2 switches once, at √π, within one interval.
  const auto switches = sign_change_times(hs.times, hs.path_values.col(1), 1e-6);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_NEAR(switches[0], t2_closed / 2.0, hs.final_time / 50);
}

TEST(ArmAccelerationProblem, JointOneAloneTakesItsOwnTime) {
  const Problem p = arm_acceleration_problem(ArmCase{}, {}, ArmJoints::Joint1);
  const SolveResult hs = solve(p, CollocationMethod::HermiteSimpson, 50);
  ASSERT_TRUE(hs.converged()) << hs.solver_status;
  EXPECT_NEAR(hs.final_time, t1_closed, 1e-5);
}

TEST(ArmAccelerationProblem, BothJointsTakeTheSlowerJointsTime) {
  // tf = max(T1, T2) = T2; joint 1 has slack, so its control is not unique and is not checked.
  const SolveResult hs = solve(arm_acceleration_problem(ArmCase{}), CollocationMethod::HermiteSimpson, 50);
  ASSERT_TRUE(hs.converged()) << hs.solver_status;
  EXPECT_NEAR(hs.final_time, t2_closed, 1e-5);
  EXPECT_LE(hs.path_values.cwiseAbs().maxCoeff(), 1.0 + 1e-7);
}

TEST(ArmTorqueProblem, ConvergesBangBangAndStableUnderRefinement) {
  // No closed form: the checks are convergence, both torques at a bound except near switches,
  // and tf changing by less than 1e-4 from N = 200 to 400 (the trapezoidal error ~T/N² ≈ 2e-5).
  const Eigen::Vector2d limit(30.0, 30.0);
  const Problem p = arm_torque_problem(ArmCase{}, limit);
  const SolveResult coarse = solve(p, CollocationMethod::Trapezoidal, 200);
  const SolveResult fine = solve(p, CollocationMethod::Trapezoidal, 400);
  ASSERT_TRUE(coarse.converged()) << coarse.solver_status;
  ASSERT_TRUE(fine.converged()) << fine.solver_status;
  EXPECT_NEAR(coarse.final_time, fine.final_time, 1e-4);
  for (int j = 0; j < 2; ++j) {
    int saturated = 0;
    for (Eigen::Index k = 0; k < fine.controls.rows(); ++k)
      if (std::abs(fine.controls(k, j)) >= limit(j) * (1.0 - 1e-3)) ++saturated;
    // A few nodes per switch sit between the bounds; everything else is on one.
    EXPECT_GE(saturated, fine.controls.rows() - 10) << "torque " << j + 1;
  }
}

TEST(ArmTorqueProblem, MultiStartKeepsTheBestConvergedAttempt) {
  const Transcription t(arm_torque_problem(ArmCase{}, Eigen::Vector2d(30.0, 30.0)),
                        MeshOptions{CollocationMethod::Trapezoidal, 100, {}});
  const MultiStartResult m = solve_multistart(t, {0.5, 1.0, 2.0});
  ASSERT_GE(m.best, 0);
  for (const SolveResult& a : m.attempts) {
    if (a.converged()) {
      EXPECT_LE(m.result().objective, a.objective + 1e-12);
    }
  }
}

}  // namespace
}  // namespace mintime
