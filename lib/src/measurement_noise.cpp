#include "mintime/measurement_noise.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "mintime/error.hpp"

namespace mintime {

void validate(const MeasurementNoise& n, std::string_view prefix) {
  const std::string p(prefix);
  if (n.distribution == NoiseDistribution::Uniform)
    require_positive(p + "half_width", n.half_width);
  if (n.distribution == NoiseDistribution::Gaussian)
    require_positive(p + "standard_deviation", n.standard_deviation);
}

double noise_variance(const MeasurementNoise& n) {
  switch (n.distribution) {
    case NoiseDistribution::None:
      return 0.0;
    case NoiseDistribution::Uniform:
      return n.half_width * n.half_width / 3.0;
    case NoiseDistribution::Gaussian:
      return n.standard_deviation * n.standard_deviation;
  }
  return 0.0;
}

NoiseSource::NoiseSource(const MeasurementNoise& noise) : noise_(noise), engine_(noise.seed) {
  validate(noise);
}

double NoiseSource::draw() {
  switch (noise_.distribution) {
    case NoiseDistribution::None:
      return 0.0;
    case NoiseDistribution::Uniform:
      return uniform(engine_, -noise_.half_width, noise_.half_width);
    case NoiseDistribution::Gaussian: {
      // Box–Muller on the portable uniform draws (std::normal_distribution differs between
      // standard libraries); one of the pair is used, which keeps one draw per call.
      const double u1 = 1.0 - uniform(engine_, 0.0, 1.0);  // (0, 1]: log(u1) is finite
      const double u2 = uniform(engine_, 0.0, 1.0);
      return noise_.standard_deviation * std::sqrt(-2.0 * std::log(u1)) *
             std::cos(2.0 * std::numbers::pi * u2);
    }
  }
  return 0.0;
}

Eigen::Vector2d NoiseSource::next() {
  const double n1 = draw();
  const double n2 = draw();
  return {n1, n2};
}

}  // namespace mintime
