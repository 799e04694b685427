// The full nonlinear arm under the digital controller: the paper's case, model variants, the
// integrator's accuracy, and the documented behaviour of the paper-literal sampled sign law.

#include "mintime/arm_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/arm_dynamics.hpp"
#include "mintime/error.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;
// The closed form for the paper's joints: distances 5π/6 and π at |v| ≤ 1, T = 2√d, switch √d.
const double t1_closed = 2.0 * std::sqrt(5.0 * pi / 6.0);
const double t2_closed = 2.0 * std::sqrt(pi);

ArmSimulationResult run(const ArmSimulationOptions& o, JointLawKind law = JointLawKind::SwitchingCurve) {
  return simulate_arm(o, make_law(law, o.bounds, o.sample_period));
}

TEST(ArmSimulation, PaperCaseArrivesAtTheClosedFormTimesWithOneSwitch) {
  // Arrival is read at the samples (resolution Ts) and the band is entered up to
  // velocity_tolerance/U = 1 ms early; the switch is the first sample after the ideal switch or
  // the one before it (sample mean of opposite sign). Hence 3 Ts.
  const ArmSimulationOptions o;
  const ArmSimulationResult r = run(o);
  const double ts = o.sample_period;
  const double closed[] = {t1_closed, t2_closed};
  for (int i = 0; i < 2; ++i) {
    const JointOutcome& j = r.joints[static_cast<std::size_t>(i)];
    ASSERT_TRUE(j.arrival_time.has_value()) << "joint " << i + 1;
    EXPECT_NEAR(*j.arrival_time, closed[i], 3 * ts) << "joint " << i + 1;
    ASSERT_EQ(j.switch_times.size(), 1u) << "joint " << i + 1;
    EXPECT_NEAR(j.switch_times[0], closed[i] / 2.0, 3 * ts) << "joint " << i + 1;
    // The paper prints 3.23 s and 3.55 s, to two decimals.
    EXPECT_NEAR(*j.arrival_time, paper::printed_arrival_times[static_cast<std::size_t>(i)],
                paper::printed_resolution)
        << "joint " << i + 1;
  }
}

TEST(ArmSimulation, TimesDoNotDependOnCoriolisWhenPlantAndControllerAgree) {
  // docs/errata.md, "Consequences of the printed C": with the same model in plant and controller the linearization is exact, so the
  // printed C changes only the torques.
  ArmSimulationOptions printed;
  printed.plant_coriolis = printed.controller_coriolis = CoriolisModel::PaperPrinted;
  const ArmSimulationResult a = run(ArmSimulationOptions{});
  const ArmSimulationResult b = run(printed);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.joints[i].arrival_time, b.joints[i].arrival_time);
    EXPECT_EQ(a.joints[i].switch_times, b.joints[i].switch_times);
  }
}

TEST(ArmSimulation, PrintedCoriolisChangesTheTorquesByTheErrataAmounts) {
  // docs/errata.md, "Consequences of the printed C": along the nominal trajectory (g = 9.81) the printed C is off by up to about
  // 0.49 N·m on τ1 and 0.21 N·m on τ2, against peaks near 24.5 and 7.7 N·m ("about": ±0.01).
  const ArmSimulationOptions o;
  const ArmSimulationResult r = run(o);
  Eigen::Vector2d worst = Eigen::Vector2d::Zero(), peak = Eigen::Vector2d::Zero();
  for (const ArmSample& s : r.samples) {
    const Eigen::Vector2d delta =
        coriolis_vector<double>(o.plant, s.theta, s.theta_dot, CoriolisModel::PaperPrinted) -
        coriolis_vector<double>(o.plant, s.theta, s.theta_dot, CoriolisModel::EulerLagrange);
    worst = worst.cwiseMax(delta.cwiseAbs());
    peak = peak.cwiseMax(s.tau.cwiseAbs());
  }
  EXPECT_NEAR(worst(0), 0.49, 0.01);
  EXPECT_NEAR(worst(1), 0.21, 0.01);
  EXPECT_NEAR(peak(0), 24.5, 0.05);
  EXPECT_NEAR(peak(1), 7.7, 0.05);
}

TEST(ArmSimulation, IntegrationHasConverged) {
  // RK4's error falls as h⁴: 10 and 40 steps per sample agree to far below the arrival band.
  ArmSimulationOptions fine;
  fine.substeps = 40;
  const ArmSimulationResult a = run(ArmSimulationOptions{});
  const ArmSimulationResult b = run(fine);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  const ArmSample& x = a.samples.back();
  const ArmSample& y = b.samples.back();
  EXPECT_LT((x.theta - y.theta).norm(), 1e-9);
  EXPECT_LT((x.theta_dot - y.theta_dot).norm(), 1e-9);
}

TEST(ArmSimulation, TorqueAtSampleStartBiasesTheLinearizationAndArrivesLate) {
  // With τ evaluated at the sampled state and held, θ̈ − v ≈ (d/dt M⁻¹(τ − C − G))·t within each
  // sample; the bias pushes the state off the final arc, which costs ≈ 2√σ. Midpoint evaluation
  // removes it (the default); this documents why.
  ArmSimulationOptions o;
  o.torque_evaluation = TorqueEvaluation::SampleStart;
  const ArmSimulationResult r = run(o);
  ASSERT_TRUE(r.joints[1].arrival_time.has_value());
  EXPECT_GT(*r.joints[1].arrival_time, t2_closed + 0.05);
}

TEST(ArmSimulation, SignAtSampleLawOvershootsByTheSamplingDelay) {
  // Law (22) held from each sample switches δ after the ideal switch (the next sample), then runs
  // parallel to the curve at σ = 2|x2s|δ (x2s = √d the switch speed), comes to rest σ from the
  // target and needs 2√σ more: arrival ≈ T + δ + 2√σ. Checked to 10%, the size of the terms
  // this estimate drops (O(δ) in σ and the 1 ms band).
  const ArmSimulationOptions o;
  const ArmSimulationResult r = run(o, JointLawKind::SignAtSample);
  const double ts = o.sample_period;
  const double closed[] = {t1_closed, t2_closed};
  for (int i = 0; i < 2; ++i) {
    const double ideal_switch = closed[i] / 2.0;
    const double delta = std::ceil(ideal_switch / ts) * ts - ideal_switch;
    const double sigma = 2.0 * ideal_switch * delta;  // |x2s| = ideal switch time at U = 1
    const double extra = delta + 2.0 * std::sqrt(sigma);
    const JointOutcome& j = r.joints[static_cast<std::size_t>(i)];
    ASSERT_TRUE(j.arrival_time.has_value());
    EXPECT_NEAR(*j.arrival_time - closed[i], extra, 0.1 * extra) << "joint " << i + 1;
    EXPECT_EQ(j.switch_times.size(), 2u) << "the correction adds a second switch";
  }
}

TEST(ArmSimulation, SignAtSampleLawConvergesAsTheSamplePeriodShrinks) {
  // At Ts = 1e-5 the overshoot σ ≈ 2·1.77·1e-5 is inside the 1e-4 band: one switch, on time.
  ArmSimulationOptions o;
  o.sample_period = 1e-5;
  o.substeps = 1;
  const ArmSimulationResult r = run(o, JointLawKind::SignAtSample);
  ASSERT_TRUE(r.joints[1].arrival_time.has_value());
  EXPECT_NEAR(*r.joints[1].arrival_time, t2_closed, 1.5e-3);  // band 1 ms early, + samples
  EXPECT_EQ(r.joints[1].switch_times.size(), 1u);
}

TEST(ArmSimulation, ModelMismatchCannotBeatTheMinimumTime) {
  // A controller with the printed C does not linearize the true arm; whatever it does, no
  // admissible control arrives before T, less the 1 ms band.
  ArmSimulationOptions o;
  o.controller_coriolis = CoriolisModel::PaperPrinted;
  const ArmSimulationResult r = run(o);
  const double closed[] = {t1_closed, t2_closed};
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(r.joints[i].arrival_time.has_value());
    EXPECT_GT(*r.joints[i].arrival_time, closed[i] - 2e-3);
  }
}

TEST(ArmSimulation, HeldJointStaysInTheBand) {
  const ArmSimulationOptions o;
  const ArmSimulationResult r = run(o);
  for (int i = 0; i < 2; ++i) {
    const JointOutcome& j = r.joints[static_cast<std::size_t>(i)];
    ASSERT_TRUE(j.hold_time.has_value());
    for (const ArmSample& s : r.samples) {
      if (s.t < *j.hold_time) continue;
      ASSERT_LE(std::abs(s.theta(i) - o.target(i)), o.tolerance.position);
      ASSERT_LE(std::abs(s.theta_dot(i)), o.tolerance.velocity);
    }
  }
}

TEST(ArmSimulation, DefaultHorizonIsSlowerJointPlusOneSecond) {
  const ArmSimulationOptions o;
  EXPECT_NEAR(default_duration(o), t2_closed + 1.0, 1e-12);
  const ArmSimulationResult r = run(o);
  EXPECT_NEAR(r.samples.back().t, r.duration, 0.5 * o.sample_period);
}

TEST(ArmSimulation, BadOptionsNameTheField) {
  const auto field_of = [](const ArmSimulationOptions& o) -> std::string {
    try {
      validate(o);
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return "";
  };
  ArmSimulationOptions o;
  o.start(0) = NAN;
  EXPECT_EQ(field_of(o), "theta1_start");
  o = {};
  o.plant.m1 = -1;
  EXPECT_EQ(field_of(o), "plant.m1");
  o = {};
  o.sample_period = 0.0;
  EXPECT_EQ(field_of(o), "sample_period");
  o = {};
  o.substeps = 0;
  EXPECT_EQ(field_of(o), "substeps");
  o = {};
  o.duration = 1e6;  // 1e9 samples
  EXPECT_EQ(field_of(o), "duration");
  o = {};
  o.target(1) = INFINITY;
  EXPECT_EQ(field_of(o), "theta2_target");
  EXPECT_THROW(run(o), InvalidInput);
}

}  // namespace
}  // namespace mintime
