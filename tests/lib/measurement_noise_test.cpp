// Measurement noise: reproducible from the seed, with the distribution and variance it claims.

#include "mintime/measurement_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/error.hpp"

namespace mintime {
namespace {

struct Moments {
  double mean = 0.0, variance = 0.0, max_abs = 0.0;
};

Moments moments(const MeasurementNoise& noise, int pairs) {
  NoiseSource source(noise);
  double sum = 0.0, squares = 0.0, max_abs = 0.0;
  for (int k = 0; k < pairs; ++k) {
    const Eigen::Vector2d n = source.next();
    for (double x : {n(0), n(1)}) {
      sum += x;
      squares += x * x;
      max_abs = std::max(max_abs, std::abs(x));
    }
  }
  const double count = 2.0 * pairs;
  return {sum / count, squares / count, max_abs};
}

TEST(MeasurementNoise, UniformStaysInItsBoundWithVarianceBSquaredOverThree) {
  // Uniform on ±b: variance b²/3, E x⁴ = b⁴/5, so the mean of x² over n draws has standard
  // deviation b²·√(4/45)/√n, 0.3% of b²/3 at n = 2e5; 5 of those is the tolerance. The mean has
  // standard deviation b/√(3n).
  MeasurementNoise noise;  // the paper's ±0.03 rad
  const int pairs = 100000;
  const Moments m = moments(noise, pairs);
  const double b = noise.half_width, n = 2.0 * pairs;
  EXPECT_LE(m.max_abs, b);
  EXPECT_GT(m.max_abs, 0.999 * b);  // P(all 2e5 draws below 0.999 b) = 0.999^2e5 ≈ e^-200
  EXPECT_NEAR(m.variance, noise_variance(noise),
              5.0 * b * b * std::sqrt(4.0 / 45.0) / std::sqrt(n));
  EXPECT_NEAR(noise_variance(noise), b * b / 3.0, 1e-18);
  EXPECT_NEAR(m.mean, 0.0, 5.0 * b / std::sqrt(3.0 * n));
}

TEST(MeasurementNoise, GaussianHasItsStandardDeviation) {
  // Normal: Var(x²) = 2σ⁴, so the mean of x² has standard deviation σ²√2/√n; 5 of those.
  MeasurementNoise noise;
  noise.distribution = NoiseDistribution::Gaussian;
  noise.standard_deviation = 0.02;
  const int pairs = 100000;
  const Moments m = moments(noise, pairs);
  const double s2 = 0.02 * 0.02, n = 2.0 * pairs;
  EXPECT_NEAR(m.variance, s2, 5.0 * s2 * std::sqrt(2.0) / std::sqrt(n));
  EXPECT_NEAR(m.mean, 0.0, 5.0 * 0.02 / std::sqrt(n));
  EXPECT_GT(m.max_abs, 3.0 * 0.02);  // a uniform or clipped draw would not reach 3σ
  // The default Gaussian has the default uniform's variance, 0.03²/3.
  EXPECT_NEAR(MeasurementNoise{}.standard_deviation, 0.03 / std::sqrt(3.0), 1e-10);
}

TEST(MeasurementNoise, SameSeedSameDrawsOtherSeedOtherDraws) {
  MeasurementNoise a, b, c;
  b.seed = a.seed;
  c.seed = a.seed + 1;
  NoiseSource sa(a), sb(b), sc(c);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d x = sa.next(), y = sb.next(), z = sc.next();
    EXPECT_EQ(x, y);
    differs = differs || x != z;
  }
  EXPECT_TRUE(differs);
}

TEST(MeasurementNoise, NoneIsExactAndBadWidthsAreRejected) {
  MeasurementNoise none;
  none.distribution = NoiseDistribution::None;
  NoiseSource source(none);
  EXPECT_EQ(source.next(), Eigen::Vector2d::Zero());
  EXPECT_EQ(noise_variance(none), 0.0);
  MeasurementNoise bad;
  bad.half_width = -0.03;
  try {
    validate(bad, "noise.");
    FAIL() << "a negative half-width was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "noise.half_width");
  }
  bad = {};
  bad.distribution = NoiseDistribution::Gaussian;
  bad.standard_deviation = std::nan("");
  EXPECT_THROW(NoiseSource{bad}, InvalidInput);
}

}  // namespace
}  // namespace mintime
