#pragma once
// A digital implementation of the switching-curve law (22) for a zero-order-hold controller.
//
// Evaluating −sgn σ at the sample instants and holding it switches up to one sample late; the
// state then runs parallel to the switching curve at a distance σ ≈ 2|x2|·δ and reaches rest
// about that far from the target, costing ≈ 2√σ more (tens of milliseconds at Ts = 1 ms).
// Holding instead the mean of (22)'s continuous-time control over the next sample makes the
// velocity at the next sample exactly that of the continuous-time optimal trajectory, and its
// position within δ(Ts − δ) ≤ Ts²/4 of it; the law tends to (22) as Ts → 0.

#include <Eigen/Core>
#include <algorithm>

#include "mintime/double_integrator.hpp"

namespace mintime {

/// The mean over [0, Ts] of the optimal open-loop control from x: the value to hold for one sample.
inline double sample_mean_control(const Eigen::Vector2d& x, double sample_period,
                                  const ControlBounds& b) {
  const BangBangPlan<double> plan = bang_bang_plan(x, b);
  const double first = std::min(sample_period, plan.first_duration);
  const double second = std::clamp(sample_period - plan.first_duration, 0.0, plan.second_duration);
  const double mean = (plan.first_control * first + plan.second_control * second) / sample_period;
  return std::clamp(mean, b.lower, b.upper);  // the mean of two bounds, up to rounding
}

}  // namespace mintime
