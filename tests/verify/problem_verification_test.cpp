// The general verifier on problems built by factories: the paper's law on each joint's double
// integrator passes (and agrees with the paper-case verifier's values), wrong laws fail by named
// checks, the torque-limited arm's feedback-linearized law fails its gap while the optimum's
// Pontryagin conditions pass, and bad input is refused by name.

#include "mintime/problem_verification.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <functional>
#include <map>
#include <vector>
#include <string>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/torque_feasible_law.hpp"
#include "mintime/verification.hpp"

namespace mintime {
namespace {

// The double integrator from x0 to the origin, |u| ≤ 1, its final-time guess the closed form.
Problem double_integrator_from(const Eigen::Vector2d& x0, const ControlBounds& bounds = {}) {
  DoubleIntegratorProblemOptions o;
  o.start = x0;
  o.bounds = bounds;
  o.final_time_guess = std::max(1e-3, time_to_go(x0, bounds));
  return double_integrator_problem(o);
}

ProblemVerificationOptions with_box() {
  ProblemVerificationOptions o;
  o.sample_lower = Eigen::Vector2d(-4.0, -3.0);
  o.sample_upper = Eigen::Vector2d(4.0, 3.0);
  return o;
}

std::map<std::string, Check> by_name(const ProblemVerification& r) {
  std::map<std::string, Check> m;
  for (const Check& c : r.checks) m.emplace(c.name, c);
  return m;
}

const Eigen::Vector2d paper_joint1(-5.0 * M_PI / 6.0, 0.0), paper_joint2(M_PI, 0.0);

TEST(ProblemVerification, PaperLawPassesOnEachJointsDoubleIntegrator) {
  for (const Eigen::Vector2d& x0 : {paper_joint1, paper_joint2}) {
    LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law({}));
    law.time_to_go = claimed_time_to_go<2>([](const auto& x) { return time_to_go(x, ControlBounds{}); });
    const ProblemVerification r = verify_problem(double_integrator_from(x0), law, with_box());
    EXPECT_EQ(r.verdict, CheckStatus::Pass) << format_table(r);
    const auto checks = by_name(r);
    for (const char* name : {"closed_loop.arrives", "closed_loop.control_bounds", "optimum.refined",
                             "optimum.hermite_simpson_agrees", "optimum.trapezoidal_agrees", "gap.arrival",
                             "pontryagin.hamiltonian_zero", "pontryagin.minimum_condition", "pontryagin.switch_zero",
                             "pontryagin.switch_regular", "hjb.claimed_value_at_target", "hjb.claimed_value",
                             "hjb.law_attains_claimed_minimum", "hjb.claimed_value_is_time_to_go",
                             "coverage.closed_loop"})
      EXPECT_TRUE(checks.count(name) && checks.at(name).status == CheckStatus::Pass) << name;
    // The closed form T = 2√|e0| (2√(5π/6) = 3.23604 s, 2√π = 3.54491 s), to the refinement's 1e-10.
    EXPECT_NEAR(r.optimum_time, 2.0 * std::sqrt(std::abs(x0(0))), 1e-10);
  }
}

// From (4/3, −1) the optimum's peak speed √(4/3 + 1/2) = √(11/6) is at its switch, between
// collocation points: the band, 2·Ts·that speed, comes from the refined arcs, and law (22) at
// Ts = 1 ms passes (with the collocation points' 1.3455 rad/s it was 0.1 s late).
TEST(ProblemVerification, ThePeakRateOfTheRefinedArcsSetsTheBand) {
  const LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law({}));
  const ProblemVerification r = verify_problem(double_integrator_from(Eigen::Vector2d(4.0 / 3.0, -1.0)), law);
  EXPECT_NEAR(r.arrival_band(0), 2e-3 * std::sqrt(11.0 / 6.0), 1e-12);
  EXPECT_NEAR(r.arrival_band(1), 2e-3, 1e-12);  // 2·Ts·|u|
  EXPECT_EQ(by_name(r).at("gap.arrival").status, CheckStatus::Pass) << format_table(r);
}

// The same law and states through the paper-case verifier (verify_state): its closed-form,
// refined and closed-loop figures and the general path's agree to their tolerances.
TEST(ProblemVerification, AgreesWithThePaperCaseVerifier) {
  VerificationOptions paper;
  paper.closed_loop_step = 1e-4;
  ProblemVerificationOptions o;
  o.closed_loop.sample_period = 1e-4;
  for (const Eigen::Vector2d& x0 : {paper_joint1, paper_joint2}) {
    std::map<std::string, Check> old;
    for (const Check& c : verify_state(x0, paper)) old.emplace(c.name, c);
    const ProblemVerification r = verify_problem(double_integrator_from(x0), paper.law, o);
    const auto now = by_name(r);
    const double T = time_to_go(x0, ControlBounds{});
    // refined.time is tf − T on the paper path; optimum.refined is tf itself here.
    EXPECT_EQ(old.at("refined.time").status, CheckStatus::Pass);
    EXPECT_NEAR(now.at("optimum.refined").value - T, old.at("refined.time").value, 2e-10);
    for (const char* name : {"hamiltonian_zero", "minimum_condition", "switch_zero", "switch_regular"}) {
      EXPECT_EQ(old.at(std::string("refined.") + name).status, now.at(std::string("pontryagin.") + name).status);
      EXPECT_NEAR(old.at(std::string("refined.") + name).value, now.at(std::string("pontryagin.") + name).value, 1e-8);
    }
    // Both sample the law every 1e-4 s: arrivals within a sample of each other and of T (the
    // general band is entered up to 2 samples early, the paper path's at T within (2 + 1)h).
    EXPECT_EQ(old.at("time.closed_loop_double_integrator").status, CheckStatus::Pass);
    ASSERT_TRUE(r.law_arrival.has_value());
    EXPECT_NEAR(*r.law_arrival, T + old.at("time.closed_loop_double_integrator").value, 5e-4);
    EXPECT_EQ(now.at("gap.arrival").status, CheckStatus::Pass);
  }
}

// Law (22) with its sign flipped inside `region`, which the paper's joint-1 trajectory never enters.
JointLaw flipped_in(std::function<bool(const Eigen::Vector2d&)> region) {
  const JointLaw paper = make_switching_curve_law({});
  return [paper, region = std::move(region)](const Eigen::Vector2d& x) { return region(x) ? -paper(x) : paper(x); };
}

// Wrong laws at default options (Ts = 1 ms, 64 coverage states), each by a named check: curves
// for bounds 3 % off either way (about 20 ms late from the paper's joint 1, tolerance 3 ms), a
// sign error (never arrives), a saturated PD (far too slow); and, caught by the coverage sample
// alone, law (22) flipped in regions x0's trajectory never enters and curves 0.5 % off.
struct Mutant {
  LawUnderTest law;
  const char* check;
};

const std::vector<Mutant>& mutants() {
  static const std::vector<Mutant> list = {
      {joint_law_under_test("curve-3%-early", make_scaled_curve_law({}, 1.03)), "gap.arrival"},
      {joint_law_under_test("curve-3%-late", make_scaled_curve_law({}, 0.97)), "gap.arrival"},
      {joint_law_under_test("sign-error", make_sign_error_law({})), "closed_loop.arrives"},
      {joint_law_under_test("saturated-pd", make_saturated_pd_law({}, 1.0, 2.0)), "gap.arrival"},
      {joint_law_under_test("curve-for-bound-0.5%-high", make_scaled_curve_law({}, 1.0 / 1.005)), "coverage.closed_loop"},
      {joint_law_under_test("curve-for-bound-0.5%-low", make_scaled_curve_law({}, 1.0 / 0.995)), "coverage.closed_loop"},
      {joint_law_under_test("flipped |x2| > 2", flipped_in([](const Eigen::Vector2d& x) { return std::abs(x(1)) > 2.0; })),
       "coverage.closed_loop"},
      {joint_law_under_test("flipped |x1| > 3.3, |x2| < 1",
                            flipped_in([](const Eigen::Vector2d& x) { return std::abs(x(0)) > 3.3 && std::abs(x(1)) < 1.0; })),
       "coverage.closed_loop"},
      {joint_law_under_test("flipped x1, x2 > 0.5", flipped_in([](const Eigen::Vector2d& x) { return x(0) > 0.5 && x(1) > 0.5; })),
       "coverage.closed_loop"},
      {joint_law_under_test("flipped x1, x2 < -0.5",
                            flipped_in([](const Eigen::Vector2d& x) { return x(0) < -0.5 && x(1) < -0.5; })),
       "coverage.closed_loop"},
  };
  return list;
}

class WrongLaw : public ::testing::TestWithParam<std::size_t> {};

TEST_P(WrongLaw, FailsByItsNamedCheck) {
  const Mutant& m = mutants()[GetParam()];
  const ProblemVerification r = verify_problem(double_integrator_from(paper_joint1), m.law, with_box());
  EXPECT_EQ(r.verdict, CheckStatus::Fail) << m.law.name;
  EXPECT_EQ(by_name(r).at(m.check).status, CheckStatus::Fail) << m.law.name << "\n" << format_table(r);
  EXPECT_EQ(by_name(r).at("coverage.closed_loop").status, CheckStatus::Fail) << m.law.name;
  // The optimum's own conditions hold whatever the law: they are about the problem.
  EXPECT_EQ(by_name(r).at("pontryagin.minimum_condition").status, CheckStatus::Pass) << m.law.name;
}

INSTANTIATE_TEST_SUITE_P(ProblemVerification, WrongLaw, ::testing::Range<std::size_t>(0, mutants().size()));

// A law whose output leaves the control box fails closed_loop.control_bounds, although the
// clamped control it is run with is the optimal one.
TEST(ProblemVerification, WithoutABoxTheCoverageBoxIsDerivedAndOffOnlyWhenAskedFor) {
  // A law flipped where x1 > 0.3, which the optimal path from (−5π/6, 0) never enters, passes from
  // x0 alone (coverage_samples 0), and the report and its verdict line say so.
  const JointLaw flipped = flipped_in([](const Eigen::Vector2d& x) { return x(0) > 0.3; });
  const LawUnderTest law = joint_law_under_test("flipped right of the target", flipped);
  ProblemVerificationOptions none;
  none.coverage_samples = 0;
  const ProblemVerification off = verify_problem(double_integrator_from(paper_joint1), law, none);
  EXPECT_EQ(off.verdict, CheckStatus::Pass);
  EXPECT_EQ(off.coverage.rfind("off (coverage_samples = 0)", 0), 0u) << off.coverage;
  EXPECT_NE(format_table(off).find("verdict: pass (from x0 only: coverage off)"), std::string::npos);
  EXPECT_EQ(to_json(off)["coverage"], off.coverage);
  // By default the box is the optimum's span widened by half on each side: x1 from −5π/6 to 0,
  // so [−5π/4, 5π/12]; x2 from 0 to the peak speed √(5π/6) = 1.6180 at the switch, so
  // [−√(5π/6)/2, 3√(5π/6)/2], the peak as Hermite–Simpson's points have it: the mesh places the
  // switch within an interval h = T*/50 = 0.065, which moves the speed there by up to h·|u| = h.
  // The flipped region lies inside the box, and the coverage sample catches the law.
  const ProblemVerification covered = verify_problem(double_integrator_from(paper_joint1), law);
  EXPECT_NE(covered.coverage.find("(derived: the span of the optimum from x0"), std::string::npos) << covered.coverage;
  const double peak = std::sqrt(5.0 * M_PI / 6.0);
  EXPECT_NEAR(covered.options.sample_lower(0), -5.0 * M_PI / 4.0, 1e-12);
  EXPECT_NEAR(covered.options.sample_upper(0), 5.0 * M_PI / 12.0, 1e-12);
  const double h = 2.0 * peak / 50.0;
  EXPECT_NEAR(covered.options.sample_lower(1), -peak / 2.0, h / 2.0);
  EXPECT_NEAR(covered.options.sample_upper(1), 1.5 * peak, 1.5 * h);
  EXPECT_EQ(by_name(covered).at("coverage.closed_loop").status, CheckStatus::Fail) << format_table(covered);
  EXPECT_EQ(format_table(covered).find("coverage off"), std::string::npos);
  // Every coverage state is reported, failures first, and the check's count of late states is theirs.
  const std::vector<CoverageState>& states = covered.coverage_states;
  ASSERT_EQ(states.size(), 64u);
  const auto late = std::count_if(states.begin(), states.end(), [](const CoverageState& c) {
    return c.status == CheckStatus::Fail;
  });
  ASSERT_GT(late, 0);
  for (std::size_t k = 0; k < states.size(); ++k) EXPECT_EQ(states[k].status == CheckStatus::Fail, k < std::size_t(late));
  EXPECT_NE(by_name(covered).at("coverage.closed_loop").detail.find("(" + std::to_string(late) + " late"),
            std::string::npos);
  EXPECT_EQ(to_json(covered)["coverage_states"].size(), 64u);
  EXPECT_EQ(to_json(covered)["coverage_states"][0]["status"], "fail");
}

TEST(ProblemVerification, ALawOutsideTheBoxFails) {
  const JointLaw optimal = make_switching_curve_law({});
  const LawUnderTest law =
      joint_law_under_test("twice-the-bound", [optimal](const Eigen::Vector2d& e) { return 2.0 * optimal(e); });
  const ProblemVerification r = verify_problem(double_integrator_from(paper_joint1), law);
  EXPECT_EQ(by_name(r).at("closed_loop.control_bounds").status, CheckStatus::Fail);
  EXPECT_NEAR(by_name(r).at("closed_loop.control_bounds").value, 1.0, 1e-12);
  EXPECT_EQ(by_name(r).at("gap.arrival").status, CheckStatus::Pass);
}

// The torque-limited arm (no closed form): the paper's law with |v| scaled until its torques fit
// is far from the true optimum, which the refinement certifies.
TEST(ProblemVerification, TorqueLimitedArmLawFailsItsGapAgainstACertifiedOptimum) {
  ArmCase arm;
  const Eigen::Vector2d limit(30.0, 30.0);
  const TorqueFeasibleLaw fitted = torque_feasible_law(
      arm, limit, [](const ControlBounds& b) { return joint_law_under_test("switching-curve", make_switching_curve_law(b)); },
      1e-3);
  EXPECT_LE(fitted.peak_torque.maxCoeff(), 0.99 * 30.0);
  arm.final_time_guess = 2.0;
  ProblemVerificationOptions from_x0;  // the gap at x0 is what is checked here; the coverage sample elsewhere
  from_x0.coverage_samples = 0;
  const ProblemVerification r = verify_problem(arm_torque_problem(arm, limit), fitted.law, from_x0);
  const auto checks = by_name(r);
  EXPECT_EQ(r.verdict, CheckStatus::Fail);
  EXPECT_EQ(checks.at("gap.arrival").status, CheckStatus::Fail);
  EXPECT_EQ(checks.at("closed_loop.control_bounds").status, CheckStatus::Pass);
  for (const char* name : {"optimum.refined", "optimum.hermite_simpson_agrees", "optimum.trapezoidal_agrees",
                           "pontryagin.hamiltonian_zero", "pontryagin.minimum_condition", "pontryagin.switch_zero",
                           "pontryagin.switch_regular"})
    EXPECT_EQ(checks.at(name).status, CheckStatus::Pass) << name << "\n" << format_table(r);
  // The law's own closed form at |v| ≤ U is 2√(max|Δθ|/U) (joint 2's π); it enters the band, sized
  // by the much faster optimum's rates, up to band(θ̇2)/U early, and a few samples late.
  ASSERT_TRUE(r.law_arrival && r.optimum_arrival);
  const double law_time = 2.0 * std::sqrt(M_PI / fitted.acceleration);
  EXPECT_LE(*r.law_arrival, law_time + 3e-3);
  EXPECT_GE(*r.law_arrival, law_time - r.arrival_band(3) / fitted.acceleration - 2e-3);
  EXPECT_GT(*r.law_arrival, 2.0 * r.optimum_time);
}

TEST(ProblemVerification, RefusesBadInputByName) {
  const LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law({}));
  const auto field_of = [&](const Problem& p, const LawUnderTest& l, const ProblemVerificationOptions& o) {
    try {
      (void)verify_problem(p, l, o);
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return std::string("none");
  };
  Problem free_start = double_integrator_from(paper_joint1);
  free_start.bounds.initial[0] = BoundaryCondition::free();
  EXPECT_EQ(field_of(free_start, law, {}), "problem.bounds.initial[0]");
  ArmCase arm;
  EXPECT_EQ(field_of(arm_torque_problem(arm, {30.0, 30.0}), law, {}), "law");  // n = 2 on a 4-state problem
  EXPECT_EQ(field_of(double_integrator_from(Eigen::Vector2d::Zero()), law, {}), "x0");
  ProblemVerificationOptions o;
  o.closed_loop.sample_period = std::nan("");
  EXPECT_EQ(field_of(double_integrator_from(paper_joint1), law, o), "closed_loop.sample_period");
  o = with_box();
  o.sample_upper(1) = -5.0;
  EXPECT_EQ(field_of(double_integrator_from(paper_joint1), law, o), "sample_lower[1]");
  o = {};
  o.optimum.trapezoidal_meshes = {50, 120};
  EXPECT_EQ(field_of(double_integrator_from(paper_joint1), law, o), "optimum.trapezoidal_meshes[1]");
  // The checks are minimum time's: a fixed final time or another objective is refused.
  Problem fixed = double_integrator_from(paper_joint1);
  fixed.bounds.final_time_min = fixed.bounds.final_time_max = fixed.initial_guess.final_time = 5.0;
  EXPECT_EQ(field_of(fixed, law, {}), "problem");
  Problem weighted = double_integrator_from(paper_joint1);
  weighted.bounds.final_time_weight = 2.0;
  EXPECT_EQ(field_of(weighted, law, {}), "problem");
}

}  // namespace
}  // namespace mintime
