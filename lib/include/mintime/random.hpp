#pragma once
// Seeded random draws that are identical on every platform and standard library.

#include <cstdint>
#include <random>

namespace mintime {

/// The generator used for every random draw in mintime (std::mt19937_64 is fully specified).
using RandomEngine = std::mt19937_64;

/// Uniform draw on [lo, hi) from the top 53 bits; unlike std::uniform_real_distribution, the
/// same on every standard library. Draw several in a braced list, {uniform(…), uniform(…)}: its
/// order is left to right, while a function call's argument order is unspecified.
inline double uniform(RandomEngine& engine, double lo, double hi) {
  const double unit = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

}  // namespace mintime
