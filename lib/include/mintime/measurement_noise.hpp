#pragma once
// Noise on the measured joint angles, drawn once per controller sample from a seeded generator.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string_view>

#include "mintime/enum_names.hpp"
#include "mintime/random.hpp"

namespace mintime {

/// The distribution of each angle measurement's additive noise nᵢ.
enum class NoiseDistribution {
  None,      ///< exact angles
  Uniform,   ///< uniform on ±half_width, the paper's model (±0.03 rad)
  Gaussian,  ///< normal with zero mean and standard_deviation
};

/// The names of NoiseDistribution (enum_names.hpp), the command line's default first.
constexpr std::array<EnumName<NoiseDistribution>, 3> enum_names(NoiseDistribution) {
  return {{{NoiseDistribution::Uniform, "uniform"},
           {NoiseDistribution::Gaussian, "gaussian"},
           {NoiseDistribution::None, "none"}}};
}

/// "uniform", "gaussian" or "none".
inline std::string_view to_string(NoiseDistribution distribution) { return enum_name(distribution); }

/// The noise model and its seed. The defaults are the paper's: uniform on ±0.03 rad; the Gaussian
/// default has the same variance, 0.03²/3.
struct MeasurementNoise {
  NoiseDistribution distribution = NoiseDistribution::Uniform;
  double half_width = 0.03;                  ///< rad, for Uniform
  double standard_deviation = 0.0173205081;  ///< rad, for Gaussian: 0.03/√3
  std::uint64_t seed = 1;
};

/// Throws InvalidInput naming the field (with `prefix`) that is out of range.
void validate(const MeasurementNoise& noise, std::string_view prefix = "");

/// The variance of one draw, rad²: half_width²/3, standard_deviation², or 0.
double noise_variance(const MeasurementNoise& noise);

/// Draws the noise on both joints' angles, one pair per call, reproducibly from the seed.
class NoiseSource {
 public:
  /// Validates the model and seeds the generator.
  explicit NoiseSource(const MeasurementNoise& noise);
  /// The next pair (n1, n2).
  Eigen::Vector2d next();

 private:
  double draw();
  MeasurementNoise noise_;
  RandomEngine engine_;
};

}  // namespace mintime
