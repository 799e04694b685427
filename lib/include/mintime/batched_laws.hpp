#pragma once
// The switching-curve law (22) and the time-to-go over arrays of states, written without
// branches so that the compiler vectorizes them: what a sweep or a verifier spends its time on.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "mintime/double_integrator.hpp"

namespace mintime {

/// v[i] = law (22) at (x1[i], x2[i]) for i < count; the same values as switching_curve_law.
inline void switching_curve_law_batch(const double* x1, const double* x2, double* v, std::size_t count,
                                      const ControlBounds& b) {
  const double inv_2d = 1.0 / (-2.0 * b.lower), inv_2a = 1.0 / (2.0 * b.upper);
  for (std::size_t i = 0; i < count; ++i) {
    const double speed = x2[i];
    const double sigma = x1[i] + speed * std::abs(speed) * (speed >= 0.0 ? inv_2d : inv_2a);
    // σ > 0: lower; σ < 0: upper; on the curve the arc's own bound; 0 at the origin.
    const double on_curve = speed > 0.0 ? b.lower : (speed < 0.0 ? b.upper : 0.0);
    v[i] = sigma > 0.0 ? b.lower : (sigma < 0.0 ? b.upper : on_curve);
  }
}

/// T[i] = time_to_go at (x1[i], x2[i]) for i < count.
inline void time_to_go_batch(const double* x1, const double* x2, double* t, std::size_t count,
                             const ControlBounds& b) {
  const double a = b.upper, d = -b.lower;
  const double k = 2.0 * a * d / (a + d);
  for (std::size_t i = 0; i < count; ++i) {
    const double p = x1[i], s = x2[i];
    const double sigma = p + s * std::abs(s) * (s >= 0.0 ? 1.0 / (2.0 * d) : 1.0 / (2.0 * a));
    const bool lower_first = sigma > 0.0 || (sigma == 0.0 && s < 0.0);
    // Lower first: E = x1 + x2²/(2d), x2s = −√(kE); upper first: E = x2²/(2a) − x1, x2s = +√(kE).
    const double energy = std::max(0.0, lower_first ? p + s * s / (2.0 * d) : s * s / (2.0 * a) - p);
    const double peak = std::sqrt(k * energy);
    const double first = lower_first ? std::max(0.0, (s + peak) / d) : std::max(0.0, (peak - s) / a);
    const double second = lower_first ? peak / a : peak / d;
    t[i] = first + second;
  }
}

}  // namespace mintime
