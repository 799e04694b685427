#include "mintime/batched_laws.hpp"

#include <algorithm>
#include <cmath>

// AVX2 without FMA: a fused multiply-add would round differently from the scalar law.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define MINTIME_BATCH_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define MINTIME_BATCH_CLONES
#endif

namespace mintime {

/// v[i] = law (22) at (x1[i], x2[i]) for i < count; the same values as switching_curve_law.
MINTIME_BATCH_CLONES void switching_curve_law_batch(const double* x1, const double* x2, double* v, std::size_t count,
                                      const ControlBounds& b) {
  // Locals, not b's members: a store to v[i] could alias b, which would reload them every step.
  const double lower = b.lower, upper = b.upper;
  const double inv_2d = 1.0 / (-2.0 * lower), inv_2a = 1.0 / (2.0 * upper);
  for (std::size_t i = 0; i < count; ++i) {
    const double speed = x2[i];
    const double sigma = x1[i] + speed * std::abs(speed) * (speed >= 0.0 ? inv_2d : inv_2a);
    // σ > 0: lower; σ < 0: upper; on the curve the arc's own bound; 0 at the origin.
    const double on_curve = speed > 0.0 ? lower : (speed < 0.0 ? upper : 0.0);
    v[i] = sigma > 0.0 ? lower : (sigma < 0.0 ? upper : on_curve);
  }
}

/// T[i] = time_to_go at (x1[i], x2[i]) for i < count.
MINTIME_BATCH_CLONES void time_to_go_batch(const double* x1, const double* x2, double* t, std::size_t count,
                             const ControlBounds& b) {
  const double a = b.upper, d = -b.lower;
  const double k = 2.0 * a * d / (a + d);
  // Reciprocals once: a division per state would cost more than the rest of the loop.
  const double inv_2d = 1.0 / (2.0 * d), inv_2a = 1.0 / (2.0 * a), inv_d = 1.0 / d, inv_a = 1.0 / a;
  for (std::size_t i = 0; i < count; ++i) {
    const double p = x1[i], s = x2[i];
    const double sigma = p + s * std::abs(s) * (s >= 0.0 ? inv_2d : inv_2a);
    const bool lower_first = sigma > 0.0 || (sigma == 0.0 && s < 0.0);
    // Lower first: E = x1 + x2²/(2d), x2s = −√(kE); upper first: E = x2²/(2a) − x1, x2s = +√(kE).
    const double energy = std::max(0.0, lower_first ? p + s * s * inv_2d : s * s * inv_2a - p);
    const double peak = std::sqrt(k * energy);
    const double first = lower_first ? std::max(0.0, (s + peak) * inv_d) : std::max(0.0, (peak - s) * inv_a);
    const double second = peak * (lower_first ? inv_a : inv_d);
    t[i] = first + second;
  }
}

}  // namespace mintime
