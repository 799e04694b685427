// The verifier against every shipped law: the paper's law (22) passes every check, and each
// deliberately wrong law fails checks that name what is wrong with it.

#include "mintime/verification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>

#include "mintime/error.hpp"

namespace mintime {
namespace {

// Names of the checks with the given status, over both joints and the shared checks.
std::set<std::string> named(const VerificationReport& r, CheckStatus status) {
  std::set<std::string> names;
  for (const auto& j : r.joints)
    for (const std::vector<Check>* checks : {&j.checks, &j.general_checks})
      for (const Check& c : *checks)
        if (c.status == status) names.insert(c.name);
  for (const Check& c : r.shared_checks)
    if (c.status == status) names.insert(c.name);
  return names;
}

// The command line's built-in laws, built here as objects with the same parameters.
LawUnderTest law_named(const std::string& name, const ControlBounds& b = {}) {
  if (name == "scaled-curve") return joint_law_under_test(name, make_scaled_curve_law(b, 1.3));
  if (name == "sign-error") return joint_law_under_test(name, make_sign_error_law(b));
  if (name == "saturated-pd") return joint_law_under_test(name, make_saturated_pd_law(b, 1.0, 2.0));
  return joint_law_under_test(name, make_switching_curve_law(b));
}

VerificationReport run(const std::string& law) {
  VerificationOptions o;
  o.law = law_named(law);
  return verify(o);
}

TEST(Verification, PaperLawPassesEveryCheck) {
  const VerificationReport r = run("switching-curve");
  EXPECT_EQ(r.verdict, CheckStatus::Pass);
  EXPECT_TRUE(named(r, CheckStatus::Fail).empty());
  EXPECT_TRUE(named(r, CheckStatus::Unverified).empty());
  ASSERT_EQ(r.joints.size(), 2u);
  // The closed form the checks compare against: 2√(5π/6) and 2√π.
  EXPECT_NEAR(r.joints[0].closed_form_time, 3.23604, 1e-5);
  EXPECT_NEAR(r.joints[1].closed_form_time, 3.54491, 1e-5);
  // Every optimality condition the verifier promises is there: time, switches, costates, H, HJB, arm, torque.
  const std::set<std::string> passed = named(r, CheckStatus::Pass);
  for (const char* name :
       {"time.closed_loop_double_integrator", "time.closed_loop_arm", "time.collocation_trapezoidal",
        "time.collocation_hermite_simpson", "switch.closed_loop_double_integrator", "switch.closed_loop_arm",
        "switch.collocation", "switch.costate_root", "pontryagin.lambda1_constant", "pontryagin.lambda2_affine",
        "pontryagin.collocation_minimum_condition", "pontryagin.collocation_hamiltonian_zero", "hjb.closed_form",
        "hjb.law_attains_minimum",
        "arm.collocation", "independent.nlopt_time", "independent.nlopt_switch", "torque_budget", "refined.time",
        "refined.switch", "refined.hamiltonian_zero", "refined.minimum_condition", "refined.switch_zero",
        "refined.switch_regular"})
    EXPECT_TRUE(passed.count(name)) << name;
}

TEST(Verification, RefinedOptimumIsTheClosedFormToRounding) {
  // The second method refines Hermite–Simpson's optimum: exact arcs and an arc NLP to 1e-13 put
  // tf and the switch within 1e-12 of 2√(5π/6), 2√π and their halves, where collocation is 1e-9 off.
  const VerificationReport r = run("switching-curve");
  for (const auto& j : r.joints)
    for (const Check& c : j.checks) {
      if (c.name == "refined.time" || c.name == "refined.switch") {
        EXPECT_LE(std::abs(c.value), 1e-12) << c.name;
      }
      // On the double integrator switch_regular is λ1·tf/max|λ2| = 2 exactly (λ2 is affine, ±1 at the ends).
      if (c.name == "refined.switch_regular") {
        EXPECT_NEAR(c.value, 2.0, 1e-10);
      }
    }
}

TEST(Verification, AsymmetricBoundsAndAnOddMeshPassEveryCheck) {
  // With v in [−2, 0.5] the rest-to-rest switch is no longer at T/2 and joint 2 brakes at 0.5, so
  // it enters the arrival band 2 ms early; with N = 51 no uniform node lies on a switch. The meshes
  // follow the switch the independent method finds, and the arm's tolerance the braking bound.
  VerificationOptions o;
  o.bounds = {-2.0, 0.5};
  o.law = law_named("switching-curve", o.bounds);  // the law is an object: for these bounds
  o.hermite_simpson_intervals = 51;
  o.torque_budget = false;
  const VerificationReport r = verify(o);
  EXPECT_EQ(r.verdict, CheckStatus::Pass);
  for (const std::string& name : named(r, CheckStatus::Fail)) ADD_FAILURE() << name;
  for (const std::string& name : named(r, CheckStatus::Unverified)) ADD_FAILURE() << "unverified: " << name;
}

TEST(Verification, ScaledCurveFailsOnTimeSwitchesAndHjb) {
  // Switching on x1 + 1.3·½x2|x2| = 0 reaches the true curve late and slides along it.
  const VerificationReport r = run("scaled-curve");
  EXPECT_EQ(r.verdict, CheckStatus::Fail);
  const std::set<std::string> failed = named(r, CheckStatus::Fail);
  EXPECT_TRUE(failed.count("time.closed_loop_double_integrator"));
  EXPECT_TRUE(failed.count("time.closed_loop_arm"));
  EXPECT_TRUE(failed.count("hjb.law_attains_minimum"));
  // The checks that do not involve the law still pass: the closed form is still the optimum.
  EXPECT_FALSE(failed.count("time.collocation_trapezoidal"));
  EXPECT_FALSE(failed.count("hjb.closed_form"));
}

TEST(Verification, SignErrorNeverArrives) {
  const VerificationReport r = run("sign-error");
  EXPECT_EQ(r.verdict, CheckStatus::Fail);
  const std::set<std::string> failed = named(r, CheckStatus::Fail);
  EXPECT_TRUE(failed.count("time.closed_loop_double_integrator"));
  EXPECT_TRUE(failed.count("hjb.law_attains_minimum"));
  EXPECT_TRUE(named(r, CheckStatus::Unverified).count("torque_budget"));
}

TEST(Verification, SaturatedPdIsNotTimeOptimal) {
  const VerificationReport r = run("saturated-pd");
  EXPECT_EQ(r.verdict, CheckStatus::Fail);
  const std::set<std::string> failed = named(r, CheckStatus::Fail);
  EXPECT_TRUE(failed.count("time.closed_loop_double_integrator"));
  EXPECT_TRUE(failed.count("switch.closed_loop_double_integrator"));
  EXPECT_TRUE(failed.count("hjb.law_attains_minimum"));
}

// Mutants, each wrong in a way a user's law could be, and the check that must catch it at default
// options (docs/verification.md, "Wrong laws must fail", lists which catches which).
struct Mutant {
  std::string name;
  JointLaw law;
  std::vector<std::string> caught_by;
};

// Law (22) with its sign flipped inside `region`, which the paper's two trajectories never enter.
JointLaw flipped_in(std::function<bool(const Eigen::Vector2d&)> region) {
  const JointLaw paper = make_switching_curve_law({});
  return [paper, region = std::move(region)](const Eigen::Vector2d& x) { return region(x) ? -paper(x) : paper(x); };
}

std::vector<Mutant> mutants() {
  // A switching curve built for the bound U' instead of U = 1 is x1 + x2|x2|/(2U') = 0, the
  // scaled curve with scale U/U'.
  return {
      {"scaled-curve", make_scaled_curve_law({}, 1.3), {"time.closed_loop_double_integrator", "hjb.law_attains_minimum"}},
      {"sign-error", make_sign_error_law({}),
       {"time.closed_loop_double_integrator", "coverage.closed_loop_double_integrator"}},
      {"saturated-pd", make_saturated_pd_law({}, 1.0, 2.0),
       {"time.closed_loop_double_integrator", "coverage.closed_loop_double_integrator"}},
      {"curve for a bound 3% high", make_scaled_curve_law({}, 1.0 / 1.03), {"hjb.law_attains_minimum"}},
      {"curve for a bound 3% low", make_scaled_curve_law({}, 1.0 / 0.97), {"hjb.law_attains_minimum"}},
      {"curve for a bound 0.5% high", make_scaled_curve_law({}, 1.0 / 1.005), {"hjb.law_attains_minimum"}},
      {"curve for a bound 0.5% low", make_scaled_curve_law({}, 1.0 / 0.995), {"hjb.law_attains_minimum"}},
      {"flipped above |x2| = 2", flipped_in([](const Eigen::Vector2d& x) { return std::abs(x(1)) > 2.0; }),
       {"coverage.closed_loop_double_integrator", "hjb.law_attains_minimum"}},
      {"flipped beyond |x1| = 3.3", flipped_in([](const Eigen::Vector2d& x) { return std::abs(x(0)) > 3.3 && std::abs(x(1)) < 1.0; }),
       {"coverage.closed_loop_double_integrator", "hjb.law_attains_minimum"}},
      {"flipped where x1, x2 > 0.5", flipped_in([](const Eigen::Vector2d& x) { return x(0) > 0.5 && x(1) > 0.5; }),
       {"coverage.closed_loop_double_integrator", "hjb.law_attains_minimum"}},
      {"flipped where x1, x2 < -0.5", flipped_in([](const Eigen::Vector2d& x) { return x(0) < -0.5 && x(1) < -0.5; }),
       {"coverage.closed_loop_double_integrator", "hjb.law_attains_minimum"}},
  };
}

TEST(Verification, TheGridAloneMissesACurveHalfAPerCentOff) {
  // On none of the 21 × 21 grid's states off the curve does a curve built for a bound 0.5 % high
  // choose another control than law (22); beside the curve (|σ| = 2e-3, as the HJB checks add
  // 80 states) it does, and hjb.law_attains_minimum fails.
  const ControlBounds b;
  const JointLaw paper = make_switching_curve_law(b), off = make_scaled_curve_law(b, 1.0 / 1.005);
  int grid_disagreements = 0, beside_disagreements = 0;
  for (int i = 0; i < 21; ++i)
    for (int j = 0; j < 21; ++j) {
      const Eigen::Vector2d x(-4.0 + 0.4 * i, -3.0 + 0.3 * j);
      if (std::abs(switching_function(x, b)) > 1e-3 && paper(x) != off(x)) ++grid_disagreements;
    }
  for (int k = 0; k <= 40; ++k) {
    const double x2 = -3.0 + 0.15 * k;
    for (const double side : {-2e-3, 2e-3}) {
      const Eigen::Vector2d x(side - switching_function(Eigen::Vector2d(0.0, x2), b), x2);
      if (x2 != 0.0 && paper(x) != off(x)) ++beside_disagreements;
    }
  }
  EXPECT_EQ(grid_disagreements, 0);
  EXPECT_GT(beside_disagreements, 0);
  VerificationOptions o;
  o.law = joint_law_under_test("curve for a bound 0.5% high", off);
  o.torque_budget = false;
  EXPECT_TRUE(named(verify(o), CheckStatus::Fail).count("hjb.law_attains_minimum"));
}

TEST(Verification, EveryMutantFailsByItsNamedChecks) {
  for (const Mutant& m : mutants()) {
    VerificationOptions o;
    o.law = joint_law_under_test(m.name, m.law);
    o.torque_budget = false;
    const VerificationReport r = verify(o);
    EXPECT_EQ(r.verdict, CheckStatus::Fail) << m.name;
    const std::set<std::string> failed = named(r, CheckStatus::Fail);
    for (const std::string& check : m.caught_by) EXPECT_TRUE(failed.count(check)) << m.name << " not caught by " << check;
    // A law flipped where the paper's trajectories never go passes every check from the two
    // starts: only the coverage sample and the HJB states beyond the grid catch it.
    if (m.name.rfind("flipped", 0) == 0) {
      EXPECT_EQ(failed.size(), 2u) << m.name;
    }
  }
}

TEST(Verification, AClaimedTimeToGoIsCheckedByHjb) {
  // The closed form's T, written once as a template and differentiated by AD, passes the four
  // claimed-value checks; 1.1·T vanishes at the target but fails HJB and is not the time-to-go.
  const std::vector<std::string> claimed = {"hjb.claimed_value_at_target", "hjb.claimed_value",
                                            "hjb.law_attains_claimed_minimum", "hjb.claimed_value_is_closed_form"};
  for (const double factor : {1.0, 1.1}) {
    VerificationOptions o;
    o.torque_budget = false;
    o.law.time_to_go = claimed_time_to_go<2>([factor](const auto& x) {
      using S = typename std::decay_t<decltype(x)>::Scalar;
      return S(factor * time_to_go(x, ControlBounds{}));
    });
    const VerificationReport r = verify(o);
    const std::set<std::string> passed = named(r, CheckStatus::Pass), failed = named(r, CheckStatus::Fail);
    EXPECT_TRUE(passed.count("hjb.claimed_value_at_target")) << factor;
    for (std::size_t k = 1; k < claimed.size(); ++k)
      EXPECT_TRUE(factor == 1.0 ? passed.count(claimed[k]) : failed.count(claimed[k])) << factor << " " << claimed[k];
  }
}

TEST(Verification, ALawThatDoesNotFitIsBadInput) {
  VerificationOptions o;
  o.law = LawUnderTest{"no-factory", {}, {}};
  EXPECT_THROW(verify(o), InvalidInput);
  o.law = LawUnderTest{"null", [] { return std::unique_ptr<ControlLaw>(); }, {}};
  EXPECT_THROW(verify(o), InvalidInput);
}

// Law (22) with a memory: the time it was last asked. Time runs strictly forward within one run of
// one joint, so a state shared between runs or joints (evaluated twice at the same t, or at an
// earlier t without a reset) is caught as a LawFailure.
class RememberingLaw final : public ControlLaw {
 public:
  int state_count() const override { return 2; }
  int control_count() const override { return 1; }
  void reset() override { last_ = -1.0; }
  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    if (t <= last_) throw LawFailure("time did not run forward: a state shared between runs");
    last_ = t;
    u(0) = switching_curve_law(Eigen::Vector2d(x(0), x(1)), ControlBounds{});
  }

 private:
  double last_ = 1e300;  // evaluated before any reset: fails
};

TEST(Verification, ALawWithMemoryHasAFreshResetInstancePerRunAndJoint) {
  VerificationOptions o;
  o.law = LawUnderTest{"remembering", [] { return std::unique_ptr<ControlLaw>(std::make_unique<RememberingLaw>()); }, {}};
  const VerificationReport r = verify(o);
  EXPECT_EQ(r.verdict, CheckStatus::Pass);
  for (const std::string& name : named(r, CheckStatus::Fail)) ADD_FAILURE() << name;
}

// Law (22) applied to the previous sample's state: a one-sample delay line, reset to no history.
class DelayedLaw final : public ControlLaw {
 public:
  int state_count() const override { return 2; }
  int control_count() const override { return 1; }
  void reset() override { has_previous_ = false; }
  void evaluate(double, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    const Eigen::Vector2d now(x(0), x(1));
    u(0) = switching_curve_law(has_previous_ ? previous_ : now, ControlBounds{});
    previous_ = now;
    has_previous_ = true;
  }

 private:
  bool has_previous_ = false;
  Eigen::Vector2d previous_ = Eigen::Vector2d::Zero();
};

TEST(Verification, AOneSampleDelayIsARealLossAtTheDoubleIntegratorsBand) {
  // Delayed by h = 1e-5 s, law (22) reaches its curve late and chatters along it: it enters the
  // double integrator's arrival band (|x2| ≤ h) some 15 ms late, 1500 samples, with two switches,
  // far beyond the (2 + max/min)h allowed; at the arm's band (|ė| ≤ 1e-3) the loss is within
  // its tolerance. HJB evaluates each state as a fresh run (no history), where the law is (22).
  VerificationOptions o;
  o.torque_budget = false;
  o.law = LawUnderTest{"delayed", [] { return std::unique_ptr<ControlLaw>(std::make_unique<DelayedLaw>()); }, {}};
  const VerificationReport r = verify(o);
  const std::set<std::string> failed = named(r, CheckStatus::Fail), passed = named(r, CheckStatus::Pass);
  // The general verifier's gap.arrival, against the optimum sampled alike, finds the same loss.
  EXPECT_EQ(failed, (std::set<std::string>{"time.closed_loop_double_integrator", "switch.closed_loop_double_integrator",
                                           "coverage.closed_loop_double_integrator", "gap.arrival"}));
  EXPECT_TRUE(passed.count("time.closed_loop_arm"));
  EXPECT_TRUE(passed.count("hjb.law_attains_minimum"));
  for (const auto& j : r.joints)
    for (const Check& c : j.checks)
      if (c.name == "time.closed_loop_double_integrator") {
        EXPECT_GT(c.value, 100.0 * o.closed_loop_step);  // a loss of many samples, not one
      }
}

TEST(Verification, ALawFailingDuringARunFailsItsChecks) {
  // A law that gives up after 1 s: the closed-loop checks fail, naming what it said; no exception.
  class GivingUp final : public ControlLaw {
   public:
    int state_count() const override { return 2; }
    int control_count() const override { return 1; }
    void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
      if (t > 1.0) throw LawFailure("gave up");
      u(0) = switching_curve_law(Eigen::Vector2d(x(0), x(1)), ControlBounds{});
    }
  };
  VerificationOptions o;
  o.torque_budget = false;
  o.law = LawUnderTest{"giving-up", [] { return std::unique_ptr<ControlLaw>(std::make_unique<GivingUp>()); }, {}};
  const VerificationReport r = verify(o);
  EXPECT_EQ(r.verdict, CheckStatus::Fail);
  for (const auto& j : r.joints)
    for (const Check& c : j.checks)
      if (c.name == "time.closed_loop_double_integrator" || c.name == "time.closed_loop_arm") {
        EXPECT_EQ(c.status, CheckStatus::Fail) << c.name;
        EXPECT_NE(c.detail.find("gave up"), std::string::npos) << c.name << ": " << c.detail;
      }
  EXPECT_TRUE(named(r, CheckStatus::Pass).count("hjb.law_attains_minimum"));  // HJB asks at t = 0 only
}

}  // namespace
}  // namespace mintime
