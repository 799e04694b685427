// detect_arc_structure: a hand-made solution of known arcs, then collocation solutions whose
// optimal structure is known (double integrator, torque-limited arm, Dubins car).

#include "mintime/arc_structure.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/arm_problems.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/dubins_car_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"

namespace mintime {
namespace {

// Trapezoidal-shaped solution of the double integrator on nodes t = 0 … 6: u = −1, −1, −1, 0.2,
// 1, 1, 1 and σ = λ2 = 2.5 − t at the interval midpoints, so the switch lies in [2, 4] with σ's
// root at 2.5 and the control's crossing of 0 at 2 + 1/1.2 (between −1 at t = 2 and 0.2 at t = 3).
SolveResult hand_made_solution() {
  SolveResult s;
  s.status = SolveStatus::Converged;
  s.times = Eigen::VectorXd::LinSpaced(7, 0.0, 6.0);
  s.states = Eigen::MatrixXd::Zero(7, 2);
  s.controls.resize(7, 1);
  s.controls << -1, -1, -1, 0.2, 1, 1, 1;
  s.is_node.assign(7, true);
  s.costate_times = Eigen::VectorXd::LinSpaced(6, 0.5, 5.5);
  s.costates.resize(6, 2);
  for (int k = 0; k < 6; ++k) s.costates.row(k) << 1.0, 2.5 - s.costate_times(k);
  s.final_time = 6.0;
  return s;
}

TEST(ArcStructure, HandMadeSolutionHasTwoArcsAndTheSwitchAtSigmasRoot) {
  const Problem p = double_integrator_problem({});
  const ArcStructure s = detect_arc_structure(p, hand_made_solution());
  ASSERT_EQ(s.controls.size(), 1u);
  const ControlStructure& c = s.controls[0];
  ASSERT_EQ(c.arcs.size(), 2u);
  EXPECT_EQ(c.arcs[0].kind, ArcKind::Lower);
  EXPECT_EQ(c.arcs[1].kind, ArcKind::Upper);
  ASSERT_EQ(c.switches.size(), 1u);
  EXPECT_DOUBLE_EQ(c.switches[0].earliest, 2.0);
  EXPECT_DOUBLE_EQ(c.switches[0].latest, 4.0);
  EXPECT_DOUBLE_EQ(c.switches[0].estimate, 2.5);
  EXPECT_DOUBLE_EQ(c.arcs[0].end, 2.5);
  EXPECT_DOUBLE_EQ(c.arcs[1].start, 2.5);
  EXPECT_DOUBLE_EQ(c.arcs[1].end, 6.0);
  EXPECT_DOUBLE_EQ(c.switching_function_scale, 3.0);  // |2.5 − 5.5|
  EXPECT_TRUE(s.bang_bang());
}

TEST(ArcStructure, WithoutSigmasRootInTheBracketTheControlsCrossingIsUsed) {
  SolveResult solution = hand_made_solution();
  for (int k = 0; k < 6; ++k) solution.costates(k, 1) = 1.0 - solution.costate_times(k);  // root at 1, outside [2, 4]
  const ArcStructure s = detect_arc_structure(double_integrator_problem({}), solution);
  ASSERT_EQ(s.controls[0].switches.size(), 1u);
  EXPECT_NEAR(s.controls[0].switches[0].estimate, 2.0 + 1.0 / 1.2, 1e-15);
}

TEST(ArcStructure, VanishingSigmaOverThreeIntervalsIsAnInteriorArc) {
  SolveResult solution = hand_made_solution();
  solution.controls << -1, -1, 0.1, -0.1, 0.1, 1, 1;
  for (int k = 1; k < 4; ++k) solution.costates(k, 1) = 1e-9;
  const ArcStructure s = detect_arc_structure(double_integrator_problem({}), solution);
  EXPECT_FALSE(s.bang_bang());
  EXPECT_EQ(s.first_interior_arc(), "control 0 on [1, 4] s");
}

TEST(ArcStructure, RefusesUnconvergedAndMisshapenSolutions) {
  const Problem p = double_integrator_problem({});
  SolveResult bad = hand_made_solution();
  bad.status = SolveStatus::IterationLimit;
  EXPECT_THROW(detect_arc_structure(p, bad), InvalidInput);
  bad = hand_made_solution();
  bad.costates.resize(5, 2);
  EXPECT_THROW(detect_arc_structure(p, bad), InvalidInput);
  ArcDetectionOptions o;
  o.bound_tolerance = 0.0;
  EXPECT_THROW(detect_arc_structure(p, hand_made_solution(), o), InvalidInput);
}

TEST(ArcStructure, DoubleIntegratorFromPiSwitchesOnceNearRootPi) {
  // From (π, 0): u = −1 until √π, then +1 (Athans & Falb 1966, §7.2). The bracket holds √π and
  // is at most two intervals wide.
  for (const CollocationMethod method : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson}) {
    DoubleIntegratorProblemOptions o;
    o.start = {std::acos(-1.0), 0.0};
    const Problem p = double_integrator_problem(o);
    const SolveResult r = solve_with_ipopt(Transcription(p, MeshOptions{method, 50, {}}));
    ASSERT_TRUE(r.converged());
    const ArcStructure structure = detect_arc_structure(p, r);
    const ControlStructure& c = structure.controls[0];
    ASSERT_EQ(c.arcs.size(), 2u);
    EXPECT_EQ(c.arcs[0].kind, ArcKind::Lower);
    ASSERT_EQ(c.switches.size(), 1u);
    const double ts = std::sqrt(std::acos(-1.0)), h = r.final_time / 50;
    EXPECT_LE(c.switches[0].earliest, ts);
    EXPECT_GE(c.switches[0].latest, ts);
    EXPECT_LE(c.switches[0].latest - c.switches[0].earliest, 2.0 * h + 1e-12);
    EXPECT_NEAR(c.switches[0].estimate, ts, h);
  }
}

TEST(ArcStructure, TorqueLimitedArmSwitchesTau1OnceAndTau2Twice) {
  // The structure docs/solvers.md records for |τ| ≤ 30 N·m: τ1 = +30 then −30; τ2 = −30, +30, −30.
  Problem p = arm_torque_problem(ArmCase{}, Eigen::Vector2d(30.0, 30.0));
  p.initial_guess.final_time = 0.5;
  const SolveResult r = solve_with_ipopt(Transcription(p, MeshOptions{CollocationMethod::Trapezoidal, 100, {}}));
  ASSERT_TRUE(r.converged());
  const ArcStructure s = detect_arc_structure(p, r);
  ASSERT_TRUE(s.bang_bang());
  ASSERT_EQ(s.controls[0].arcs.size(), 2u);
  EXPECT_EQ(s.controls[0].arcs[0].kind, ArcKind::Upper);
  ASSERT_EQ(s.controls[1].arcs.size(), 3u);
  EXPECT_EQ(s.controls[1].arcs[0].kind, ArcKind::Lower);
  EXPECT_EQ(s.controls[1].arcs[1].kind, ArcKind::Upper);
}

TEST(ArcStructure, DubinsCarHasASingularArcAfterTheTurn) {
  // Left turn for atan(4/3) = 0.9273 s, then straight (ω = 0, σ ≡ 0) to tf = 2 + atan(4/3).
  const Problem p = dubins_car_problem();
  const SolveResult r = solve_with_ipopt(Transcription(p, MeshOptions{CollocationMethod::HermiteSimpson, 40, {}}));
  ASSERT_TRUE(r.converged());
  const ArcStructure s = detect_arc_structure(p, r);
  EXPECT_FALSE(s.bang_bang());
  const std::vector<ControlArc>& arcs = s.controls[0].arcs;
  ASSERT_EQ(arcs.size(), 2u);
  EXPECT_EQ(arcs[0].kind, ArcKind::Upper);
  EXPECT_EQ(arcs[1].kind, ArcKind::Interior);
  EXPECT_NEAR(arcs[1].start, std::atan(4.0 / 3.0), 2.0 * r.final_time / 40);
  EXPECT_DOUBLE_EQ(arcs[1].end, r.final_time);
}

}  // namespace
}  // namespace mintime
