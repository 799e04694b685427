// The remedy law (PTOS) and the closed loop that runs on observer estimates of noisy angles.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/arm_simulation.hpp"
#include "mintime/error.hpp"
#include "mintime/joint_laws.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;
const double t_closed[] = {2.0 * std::sqrt(5.0 * pi / 6.0), 2.0 * std::sqrt(pi)};

TEST(PtosLaw, IsLinearNearTheTargetAndTheBoundFarFromIt) {
  // k1 = ω², k2 = √(2k1/α); inside |e| ≤ U/k1 the law is −k1 e − k2 ė (unsaturated there).
  const ControlBounds bounds;
  const PtosParameters p{10.0, 0.95};
  const JointLaw law = make_ptos_law(bounds, p);
  const double k1 = 100.0, k2 = std::sqrt(2.0 * k1 / 0.95);
  for (const Eigen::Vector2d& x :
       {Eigen::Vector2d(0.004, 0.01), Eigen::Vector2d(-0.006, 0.02), Eigen::Vector2d(0.0, -0.03)})
    EXPECT_NEAR(law(x), -k1 * x(0) - k2 * x(1), 1e-12) << x.transpose();
  // Far from the target at rest: full effort toward it.
  EXPECT_EQ(law(Eigen::Vector2d(2.0, 0.0)), bounds.lower);
  EXPECT_EQ(law(Eigen::Vector2d(-2.0, 0.0)), bounds.upper);
}

TEST(PtosLaw, BrakesAtAlphaTimesTheBoundAlongItsCurve) {
  // On ė = −f(e) − αU/k2 with f = √(2αU|e|) − U/k2 (e > U/k1), v = k2(−f − ė) = αU exactly: the
  // curve is the one braking at αU, offset so it meets the linear zone with equal slope.
  for (const double alpha : {0.8, 0.95, 1.0}) {
    const ControlBounds bounds{-2.0, 1.5};
    const PtosParameters p{8.0, alpha};
    const JointLaw law = make_ptos_law(bounds, p);
    const double k2 = std::sqrt(2.0 * 64.0 / alpha);
    for (const double e : {0.05, 0.5, 3.0}) {
      const double up = bounds.upper;  // braking from e > 0 uses the upper bound
      const double f = std::sqrt(2.0 * alpha * up * e) - up / k2;
      EXPECT_NEAR(law(Eigen::Vector2d(e, -f - alpha * up / k2)), alpha * up, 1e-12);
      const double down = -bounds.lower;
      const double g = std::sqrt(2.0 * alpha * down * e) - down / k2;
      EXPECT_NEAR(law(Eigen::Vector2d(-e, g + alpha * down / k2)), -alpha * down, 1e-12);
    }
  }
}

TEST(PtosLaw, IsContinuousAcrossTheLinearZoneEdge) {
  const ControlBounds bounds;
  const JointLaw law = make_ptos_law(bounds, {10.0, 0.95});
  const double edge = 1.0 / 100.0;  // U/k1
  for (const double velocity : {-0.2, -0.1, 0.0}) {
    const double inside = law(Eigen::Vector2d(edge * (1 - 1e-9), velocity));
    const double outside = law(Eigen::Vector2d(edge * (1 + 1e-9), velocity));
    EXPECT_NEAR(inside, outside, 1e-6) << velocity;
  }
  EXPECT_THROW(make_ptos_law(bounds, {10.0, 1.5}), InvalidInput);
  EXPECT_THROW(make_ptos_law(bounds, {0.0, 0.9}), InvalidInput);
}

ArmSimulationOptions noisy(std::uint64_t seed) {
  ArmSimulationOptions o;
  o.estimation.enabled = true;
  o.estimation.noise.seed = seed;
  o.tolerance = {0.01, 0.05};  // the command line's band under noise
  return o;
}

TEST(NoisyClosedLoop, ExactMeasurementsThroughAnObserverGiveTheExactStateRun) {
  // With n = 0 the observer, started at the true state and predicting with the applied v, tracks
  // the plant up to the linearization's O(Ts²) residual, so switches and arrivals are those of the
  // run on the true state to within a sample.
  ArmSimulationOptions exact;
  ArmSimulationOptions observed = exact;
  observed.estimation.enabled = true;
  observed.estimation.noise.distribution = NoiseDistribution::None;
  observed.estimation.observer.kind = ObserverKind::Luenberger;
  const JointLaw law = make_law(JointLawKind::SwitchingCurve, exact.bounds, exact.sample_period);
  const ArmSimulationResult a = simulate_arm(exact, law), b = simulate_arm(observed, law);
  double worst = 0.0;
  for (const ArmSample& s : b.samples)
    worst = std::max({worst, (s.estimated_theta - s.theta).cwiseAbs().maxCoeff(),
                      (s.estimated_theta_dot - s.theta_dot).cwiseAbs().maxCoeff()});
  EXPECT_LT(worst, 1e-5);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(b.joints[i].arrival_time.has_value());
    EXPECT_NEAR(*b.joints[i].arrival_time, *a.joints[i].arrival_time, 1.5 * exact.sample_period);
    ASSERT_EQ(b.joints[i].switch_times.size(), 1u);
    EXPECT_NEAR(b.joints[i].switch_times[0], a.joints[i].switch_times[0],
                1.5 * exact.sample_period);
  }
}

TEST(NoisyClosedLoop, MeasuresWithinTheBoundAndIsReproducibleFromTheSeed) {
  const ArmSimulationOptions o = noisy(7);
  const JointLaw law = make_law(JointLawKind::Ptos, o.bounds, o.sample_period);
  const ArmSimulationResult a = simulate_arm(o, law), b = simulate_arm(o, law);
  const ArmSimulationResult c = simulate_arm(noisy(8), law);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double widest = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].measured_theta, b.samples[k].measured_theta);
    EXPECT_EQ(a.samples[k].tau, b.samples[k].tau);
    widest =
        std::max(widest, (a.samples[k].measured_theta - a.samples[k].theta).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(widest, 0.03);
  EXPECT_GT(widest, 0.029);  // 9000 draws: one within 1 mrad of the bound has probability ≈ 1
  EXPECT_NE(a.samples[100].measured_theta, c.samples[100].measured_theta);
}

TEST(NoisyClosedLoop, KalmanAndPtosArriveNearTheClosedFormAndSwitchLessThanTheFaithfulLaw) {
  // One seed is a sample of the Monte Carlo (tests/verify): the band (0.01 rad, 0.05 rad/s) is
  // entered at most 50 ms before an exact arrival, PTOS brakes at 0.95 U (T·√(1.95/1.9) = +1.3%);
  // 3% covers both. The paper-faithful law switches more than once on the same noise.
  const ArmSimulationOptions o = noisy(1);
  const ArmSimulationResult ptos = simulate_arm(o, make_law(JointLawKind::Ptos, o.bounds, o.sample_period));
  const ArmSimulationResult faithful =
      simulate_arm(o, make_law(JointLawKind::SwitchingCurve, o.bounds, o.sample_period));
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(ptos.joints[i].arrival_time.has_value());
    EXPECT_NEAR(*ptos.joints[i].arrival_time / t_closed[i], 1.0, 0.03) << "joint " << i + 1;
    ASSERT_TRUE(ptos.joints[i].rms_error_after_arrival.has_value());
    EXPECT_LT(*ptos.joints[i].rms_error_after_arrival, 0.01);
    EXPECT_GT(faithful.joints[i].switch_times.size(), 1u) << "joint " << i + 1;
    EXPECT_LT(ptos.joints[i].sign_changes - ptos.joints[i].sign_changes_after_arrival,
              static_cast<int>(faithful.joints[i].switch_times.size()));
  }
}

TEST(NoisyClosedLoop, KalmanNeedsNoiseAndBadObserverInputsNameTheField) {
  ArmSimulationOptions o = noisy(1);
  o.estimation.noise.distribution = NoiseDistribution::None;
  const JointLaw law = make_law(JointLawKind::Ptos, o.bounds, o.sample_period);
  try {
    simulate_arm(o, law);
    FAIL() << "a Kalman observer without measurement noise was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "estimation.noise.distribution");
  }
  o = noisy(1);
  o.estimation.observer.acceleration_intensity = -1.0;
  EXPECT_THROW(simulate_arm(o, law), InvalidInput);
  o = noisy(1);
  o.estimation.noise.half_width = std::nan("");
  EXPECT_THROW(simulate_arm(o, law), InvalidInput);
}

}  // namespace
}  // namespace mintime
