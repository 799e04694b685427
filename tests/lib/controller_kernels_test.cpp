// The fast paths the controller and the sweeps use, against the generic code they replace.

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mintime/batched_laws.hpp"
#include "mintime/fast_sincos.hpp"
#include "mintime/feedback_linearization.hpp"
#include "mintime/random.hpp"
#include "mintime/switching_curve_law.hpp"

namespace mintime {
namespace {

TEST(ControllerKernels, SharedTrigTorqueMatchesTheGenericTorqueTo1e14) {
  // The angle-sum identity and shared sin/cos reorder a few roundings: agreement to 1e-14
  // relative to the torque's scale (a few roundings of terms of that scale).
  RandomEngine engine(61);
  for (const CoriolisModel model : {CoriolisModel::EulerLagrange, CoriolisModel::PaperPrinted}) {
    for (int n = 0; n < 100000; ++n) {
      const ArmParameters p{uniform(engine, 0.2, 5.0), uniform(engine, 0.2, 5.0), uniform(engine, 0.3, 2.0),
                            uniform(engine, 0.3, 2.0), uniform(engine, 0.0, 15.0)};
      const Eigen::Vector2d q{uniform(engine, -std::numbers::pi, std::numbers::pi), uniform(engine, -std::numbers::pi, std::numbers::pi)};
      const Eigen::Vector2d qd{uniform(engine, -5.0, 5.0), uniform(engine, -5.0, 5.0)};
      const Eigen::Vector2d v{uniform(engine, -1.0, 1.0), uniform(engine, -1.0, 1.0)};
      const Eigen::Vector2d slow = feedback_linearization_torque<double>(p, q, qd, v, model);
      const Eigen::Vector2d fast = feedback_linearization_torque_fast(p, q, qd, v, model);
      // Scale: the largest term of (4), so that cancellation to a small torque is not held to
      // a relative bound its terms cannot meet.
      const double scale = 1.0 + inertia_matrix<double>(p, q).cwiseAbs().maxCoeff() +
                           coriolis_vector<double>(p, q, qd, model).cwiseAbs().maxCoeff() +
                           gravity_vector<double>(p, q).cwiseAbs().maxCoeff();
      ASSERT_LE((fast - slow).cwiseAbs().maxCoeff(), 1e-14 * scale) << q.transpose();
    }
  }
}

TEST(ControllerKernels, FastSinCosIsWithinTwoUlpOfTheLibrary) {
  // fdlibm's kernels are within about 1 ulp on [−π/4, π/4] and the three-part reduction keeps the
  // reduced angle's relative accuracy; 2 ulp of |value| is the bound asserted, over 3e6 angles of
  // several scales and the multiples of π/2, where the reduction is hardest.
  RandomEngine engine(67);
  auto check = [](double x) {
    const SinCos f = fast_sincos(x);
    ASSERT_LE(std::abs(f.sin - std::sin(x)), 2.0 * DBL_EPSILON * std::abs(std::sin(x)) + DBL_MIN) << x;
    ASSERT_LE(std::abs(f.cos - std::cos(x)), 2.0 * DBL_EPSILON * std::abs(std::cos(x)) + DBL_MIN) << x;
  };
  for (int n = 0; n < 1000000; ++n) {
    check(uniform(engine, -4.0, 4.0));
    check(uniform(engine, -1e5, 1e5));
    check(std::ldexp(uniform(engine, -1.0, 1.0), -(n % 60)));
  }
  for (int k = -100000; k <= 100000; ++k) check(k * (std::numbers::pi / 2));
  // Outside its range, and for non-finite input, it is the library's.
  for (const double x : {2e6, -3e7, 1e300}) {
    EXPECT_EQ(fast_sincos(x).sin, std::sin(x));
    EXPECT_EQ(fast_sincos(x).cos, std::cos(x));
  }
  EXPECT_TRUE(std::isnan(fast_sincos(std::nan("")).sin));
  EXPECT_TRUE(std::isnan(fast_sincos(std::numeric_limits<double>::infinity()).cos));
}

TEST(ControllerKernels, SwitchingCurveLawObjectMatchesTheLaw) {
  // Same values as switching_curve_law on 1e6 random states per bound pair, on the curve, on the
  // axes and at the origin. Off the curve by less than rounding the two may disagree (1/(2d)
  // precomputed versus a division); such states are skipped and counted.
  RandomEngine engine(73);
  for (const ControlBounds b : {ControlBounds{}, ControlBounds{-2.0, 0.5}, ControlBounds{-0.3, 3.0}}) {
    const SwitchingCurveLaw law(b);
    int skipped = 0;
    for (int n = 0; n < 1000000; ++n) {
      const Eigen::Vector2d x{uniform(engine, -5.0, 5.0), uniform(engine, -4.0, 4.0)};
      if (std::abs(switching_function(x, b)) < 1e-12) {
        ++skipped;
        continue;
      }
      ASSERT_EQ(law(x), switching_curve_law(x, b)) << x.transpose();
    }
    EXPECT_LT(skipped, 5);
    for (const double x2 : {-2.0, -0.5, 0.5, 2.0}) {
      // On the curve: x1 = −x2|x2|/(2·bound of the arc), exactly representable for these values.
      const double arc = x2 >= 0.0 ? -b.lower : b.upper;
      const Eigen::Vector2d on(-x2 * std::abs(x2) / (2.0 * arc), x2);
      EXPECT_EQ(law(on), switching_curve_law(on, b)) << on.transpose();
      EXPECT_EQ(law(on), x2 > 0 ? b.lower : b.upper);
    }
    EXPECT_EQ(law(Eigen::Vector2d::Zero()), 0.0);
    EXPECT_EQ(law(Eigen::Vector2d(1.0, 0.0)), b.lower);
    EXPECT_EQ(law(Eigen::Vector2d(-1.0, 0.0)), b.upper);
  }
}

TEST(ControllerKernels, BatchedLawAndTimeToGoMatchTheScalarOnes) {
  RandomEngine engine(62);
  const std::size_t count = 100000;
  std::vector<double> x1(count), x2(count), v(count), t(count);
  const ControlBounds b{-1.7, 0.6};
  for (std::size_t i = 0; i < count; ++i) {
    x1[i] = uniform(engine, -4.0, 4.0);
    x2[i] = uniform(engine, -3.0, 3.0);
  }
  // Points on the curve and the origin, where the law's special cases live.
  x1[0] = 0.0; x2[0] = 0.0;
  x1[1] = -0.5 * 1.0 / 1.7; x2[1] = 1.0;
  switching_curve_law_batch(x1.data(), x2.data(), v.data(), count, b);
  time_to_go_batch(x1.data(), x2.data(), t.data(), count, b);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d x(x1[i], x2[i]);
    ASSERT_EQ(v[i], switching_curve_law(x, b)) << x.transpose();
    ASSERT_NEAR(t[i], time_to_go(x, b), 1e-14 * (1.0 + t[i])) << x.transpose();
  }
}

}  // namespace
}  // namespace mintime
