// The closed-form time-optimal double integrator, checked against independent derivations and an
// independent simulation of the law.

#include "mintime/double_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/error.hpp"
#include "mintime/random.hpp"
#include "mintime/sampled_switching_curve_law.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;

// Random bounds with lower/upper ratio in [1/2, 2], so that the asymmetric formulas are exercised.
ControlBounds random_bounds(RandomEngine& engine) {
  return {-uniform(engine, 0.5, 2.0), uniform(engine, 0.5, 2.0)};
}

Eigen::Vector2d random_state(RandomEngine& engine) {
  return {uniform(engine, -4.0, 4.0), uniform(engine, -3.0, 3.0)};
}

double sign(double v) { return (v > 0.0) - (v < 0.0); }

TEST(DoubleIntegrator, TimeToGoFromRestIsTwiceRootOfDistanceOverBound) {
  // From rest at x1, |u| ≤ U: accelerate half the way, decelerate the rest, T = 2√(|x1|/U).
  const ControlBounds unit;
  EXPECT_NEAR(time_to_go(Eigen::Vector2d(-5.0 * pi / 6.0, 0.0), unit), 2.0 * std::sqrt(5.0 * pi / 6.0), 1e-14);
  EXPECT_NEAR(time_to_go(Eigen::Vector2d(pi, 0.0), unit), 2.0 * std::sqrt(pi), 1e-14);
  EXPECT_NEAR(switch_time(Eigen::Vector2d(pi, 0.0), unit), std::sqrt(pi), 1e-14);
  const ControlBounds wide{-4.0, 4.0};
  EXPECT_NEAR(time_to_go(Eigen::Vector2d(2.0, 0.0), wide), 2.0 * std::sqrt(0.5), 1e-14);
}

TEST(DoubleIntegrator, AsymmetricBoundsFromRestMatchHandDerivation) {
  // From rest at x1 < 0 with a = upper, d = −lower: peak speed √(2|x1|ad/(a+d)) after accelerating
  // at a, then braking at d, so T = √(2|x1|(a+d)/(ad)) and the switch comes at (peak speed)/a.
  const ControlBounds b{-2.0, 0.5};
  const double x1 = -3.0, a = 0.5, d = 2.0;
  const double peak = std::sqrt(2.0 * std::abs(x1) * a * d / (a + d));
  const BangBangPlan<double> plan = bang_bang_plan(Eigen::Vector2d(x1, 0.0), b);
  EXPECT_EQ(plan.first_control, a);
  EXPECT_EQ(plan.second_control, -d);
  EXPECT_NEAR(plan.first_duration, peak / a, 1e-14);
  EXPECT_NEAR(plan.total(), std::sqrt(2.0 * std::abs(x1) * (a + d) / (a * d)), 1e-14);
}

TEST(DoubleIntegrator, TimeToGoIsNonNegativeAndZeroOnlyAtTheOrigin) {
  EXPECT_EQ(time_to_go(Eigen::Vector2d(0.0, 0.0), ControlBounds{}), 0.0);
  RandomEngine engine(11);
  for (int n = 0; n < 100000; ++n) {
    const ControlBounds b = random_bounds(engine);
    const Eigen::Vector2d x = random_state(engine);
    const BangBangPlan<double> plan = bang_bang_plan(x, b);
    ASSERT_GE(plan.first_duration, 0.0);
    ASSERT_GE(plan.second_duration, 0.0);
    ASSERT_GT(plan.total(), 0.0) << x.transpose();
  }
}

TEST(DoubleIntegrator, TimeToGoFallsAtUnitRateAlongTheOptimalTrajectory) {
  // Bellman's principle: along an optimal trajectory, T(x(t)) = T(x0) − t, and x(T) = 0.
  RandomEngine engine(12);
  for (int n = 0; n < 20000; ++n) {
    const ControlBounds b = random_bounds(engine);
    const Eigen::Vector2d x0 = random_state(engine);
    const double total = time_to_go(x0, b);
    const double t = uniform(engine, 0.0, total);
    // Rounding: σ of states up to ~10 carries ~1e-14 of error, and T grows like 2√(|σ|/U) across
    // the curve (U ≥ 0.5 here), so just past the switch T is good to 2√(1e-14/0.5) ≈ 3e-7.
    ASSERT_NEAR(time_to_go(optimal_state_at(x0, t, b), b), total - t, 3e-7) << x0.transpose();
    const Eigen::Vector2d end = optimal_state_at(x0, total * (1.0 - 1e-12), b);
    ASSERT_LT(end.norm(), 1e-9) << x0.transpose();
  }
}

TEST(DoubleIntegrator, LawIsMinusSignOfSwitchingFunctionOffTheCurve) {
  // Eq. (22): v = −sgn(x1 + ½x2|x2|) for |v| ≤ 1, written out here independently of the library.
  RandomEngine engine(13);
  const ControlBounds unit;
  for (int n = 0; n < 100000; ++n) {
    const Eigen::Vector2d x = random_state(engine);
    const double sigma = x(0) + 0.5 * x(1) * std::abs(x(1));
    ASSERT_EQ(switching_curve_law(x, unit), -sign(sigma)) << x.transpose();
  }
  // Asymmetric bounds: the lower bound above the curve, the upper one below it.
  for (int n = 0; n < 100000; ++n) {
    const ControlBounds b = random_bounds(engine);
    const Eigen::Vector2d x = random_state(engine);
    const double sigma = switching_function(x, b);
    ASSERT_EQ(switching_curve_law(x, b), sigma > 0.0 ? b.lower : b.upper);
  }
}

TEST(DoubleIntegrator, SwitchingCurveIsMadeOfTheArcsThatReachTheOrigin) {
  // Integrating backwards from the origin with either bound traces the curve σ = 0; on it the
  // law applies that same bound, and the time to go is the time integrated.
  RandomEngine engine(14);
  for (int n = 0; n < 10000; ++n) {
    const ControlBounds b = random_bounds(engine);
    const double t = uniform(engine, 0.01, 3.0);
    for (const double u : {b.lower, b.upper}) {
      const Eigen::Vector2d x = propagate_constant_control(Eigen::Vector2d::Zero(), u, -t);
      ASSERT_NEAR(switching_function(x, b), 0.0, 1e-14 * (1.0 + x.squaredNorm()));
      ASSERT_NEAR(time_to_go(x, b), t, 1e-6);
    }
  }
  EXPECT_EQ(switching_curve_law(Eigen::Vector2d(-0.5, 1.0), ControlBounds{}), -1.0);
  EXPECT_EQ(switching_curve_law(Eigen::Vector2d(0.5, -1.0), ControlBounds{}), 1.0);
  EXPECT_EQ(switching_curve_law(Eigen::Vector2d(0.0, 0.0), ControlBounds{}), 0.0);
}

TEST(DoubleIntegrator, SampledSignLawArrivesWithinAFewSamplesOfTimeToGo) {
  // An independent simulation: law (22) alone (no plan), sampled every h and integrated exactly.
  // It switches up to h late, then runs parallel to the curve at σ ≤ |x2|h(1 + max/min) and comes
  // to rest that far from the origin; the band |x1| ≤ that, |x2| ≤ h·max is first entered within
  // (1 + max/min)h + h of T(x0). A T off by 1% (10–60 ms here) would fail.
  RandomEngine engine(15);
  const double h = 1e-3;
  for (int n = 0; n < 2000; ++n) {
    const ControlBounds b = random_bounds(engine);
    const double big = std::max(-b.lower, b.upper), small = std::min(-b.lower, b.upper);
    const Eigen::Vector2d x0 = random_state(engine);
    const double expected = time_to_go(x0, b);
    Eigen::Vector2d x = x0;
    double speed = std::abs(x(1));
    double arrived = -1.0;
    for (int k = 0; k < 20000; ++k) {
      speed = std::max(speed, std::abs(x(1)));
      if (std::abs(x(0)) <= speed * h * (1.0 + big / small) + big * h * h &&
          std::abs(x(1)) <= big * h) {
        arrived = k * h;
        break;
      }
      x = propagate_constant_control(x, switching_curve_law(x, b), h);
    }
    ASSERT_GE(arrived, 0.0) << x0.transpose();
    ASSERT_NEAR(arrived, expected, (2.0 + big / small) * h) << x0.transpose();
  }
}

TEST(DoubleIntegrator, SampleMeanLawComesToRestInTheFirstSampleAfterTimeToGo) {
  // Holding the sample mean of the optimal control gives each next sample exactly the optimal
  // velocity change, and a position error (u1 − u2)δ(Ts − δ)/2 ≤ (a + d)Ts²/8 in a sample that
  // contains a switch or the arrival, on the side that needs a little more of the first arc; that
  // costs about the error over the switch speed, < 1e-6 s here. So the state comes to rest
  // (|x2| ≤ 1e-6, which a bound of at least 0.5 crosses in 2e-6 s) within (a + d)Ts²/8 of the
  // origin at the first sample after T(x0) + 1e-6, not before T(x0) − 2e-6, and v changes sign
  // at most once on the way. (Rounding can leave a last sample of |v| ~ 1e-5 that completes the
  // final arc from |x2| ~ 1e-8; the band takes it as arrived.)
  RandomEngine engine(16);
  const double ts = 1e-3;
  for (int n = 0; n < 2000; ++n) {
    const ControlBounds b = random_bounds(engine);
    const double reach = (b.upper - b.lower) * ts * ts / 8.0;
    const Eigen::Vector2d x0 = random_state(engine);
    const double expected = time_to_go(x0, b);
    Eigen::Vector2d x = x0;
    int switches = 0, last = 0;
    double arrived = -1.0;
    for (int k = 0; k < 20000; ++k) {
      if (std::abs(x(0)) <= reach * (1.0 + 1e-9) && std::abs(x(1)) <= 1e-6) {
        arrived = k * ts;
        break;
      }
      const double v = sample_mean_control(x, ts, b);
      ASSERT_GE(v, b.lower);
      ASSERT_LE(v, b.upper);
      const int s = static_cast<int>(sign(v));
      if (s != 0 && last != 0 && s != last) ++switches;
      if (s != 0) last = s;
      x = propagate_constant_control(x, v, ts);
    }
    ASSERT_GE(arrived, 0.0) << x0.transpose();
    ASSERT_GE(arrived, expected - 2e-6) << x0.transpose();
    ASSERT_LT(arrived, expected + ts + 1e-6) << x0.transpose();
    ASSERT_LE(switches, 1) << x0.transpose();
  }
}

TEST(DoubleIntegrator, SampleMeanLawIsTheBoundAwayFromTheSwitch) {
  const ControlBounds b{-2.0, 0.5};
  const Eigen::Vector2d x(-3.0, 0.0);  // switch after peak/a = 2.19 s
  EXPECT_EQ(sample_mean_control(x, 1e-3, b), b.upper);
}

TEST(DoubleIntegrator, BoundsAreValidated) {
  EXPECT_NO_THROW(validate(ControlBounds{}));
  try {
    validate(ControlBounds{0.0, 1.0});
    FAIL() << "lower = 0 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "lower");
  }
  try {
    validate(ControlBounds{-1.0, NAN}, "bounds.");
    FAIL() << "upper = nan accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "bounds.upper");
    EXPECT_NE(std::string(e.what()).find("nan"), std::string::npos);
  }
}

}  // namespace
}  // namespace mintime
