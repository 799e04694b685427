#pragma once
// Closed-form time-optimal control of the double integrator ẋ1 = x2, ẋ2 = u, lower ≤ u ≤ upper,
// to the origin.
//
// The classical result (Athans & Falb, "Optimal Control", 1966, §7.2; Bryson & Ho, "Applied
// Optimal Control", 1975, §3.9): the optimal control is bang-bang with at most one switch, on the
// switching curve made of the two arcs that reach the origin,
//   x1 = −x2²/(2d) for x2 > 0 (arc with u = lower = −d),  x1 = x2²/(2a) for x2 < 0 (u = upper = a).
// With a = d = 1 the switching function is σ = x1 + ½ x2|x2| and the law is v = −sgn σ, the paper's
// eq. (22). Templates on the scalar type S serve double and automatic differentiation.

#include <Eigen/Core>
#include <algorithm>

namespace mintime {

/// Control bounds lower ≤ u ≤ upper of the double integrator, lower < 0 < upper.
/// The defaults are the paper's |v| ≤ 1 (eq. 13 with the absolute value restored, docs/errata.md).
struct ControlBounds {
  double lower = -1.0;  ///< most negative control, < 0
  double upper = 1.0;   ///< most positive control, > 0
};

/// Throws InvalidInput unless lower is finite and negative and upper is finite and positive.
void validate(const ControlBounds& bounds, const char* prefix = "");

/// ρ = max(−lower, upper) / min(−lower, upper) ≥ 1 for bounds lower < 0 < upper: how many times
/// one bound's magnitude is the other's (1 when symmetric).
inline double bound_ratio(const ControlBounds& b) {
  return std::max(-b.lower, b.upper) / std::min(-b.lower, b.upper);
}

/// The optimal open-loop control from a state: first_control for first_duration, then
/// second_control for second_duration, then rest at the origin.
template <class S>
struct BangBangPlan {
  double first_control;
  S first_duration;
  double second_control;
  S second_duration;
  /// Total time of the plan, the minimum time to the origin.
  S total() const { return first_duration + second_duration; }
};

/// Switching function σ(x): x1 + x2²/(2d) for x2 ≥ 0, x1 − x2²/(2a) for x2 < 0.
/// Zero on the switching curve, positive above it (where the optimal control is lower).
template <class S>
S switching_function(const Eigen::Matrix<S, 2, 1>& x, const ControlBounds& b) {
  const S& x2 = x(1);
  return x2 >= 0.0 ? S(x(0) + x2 * x2 / (-2.0 * b.lower)) : S(x(0) - x2 * x2 / (2.0 * b.upper));
}

/// The time-optimal feedback law (22): lower where σ > 0, upper where σ < 0; on the curve the
/// control of the arc that reaches the origin (lower for x2 > 0, upper for x2 < 0); 0 at the origin.
template <class S>
double switching_curve_law(const Eigen::Matrix<S, 2, 1>& x, const ControlBounds& b) {
  const S sigma = switching_function(x, b);
  if (sigma > 0.0) return b.lower;
  if (sigma < 0.0) return b.upper;
  if (x(1) > 0.0) return b.lower;
  if (x(1) < 0.0) return b.upper;
  return 0.0;
}

/// The optimal plan from x: which bound first, for how long, then the other bound.
/// From σ > 0 (or on the x2 < 0 arc) it is lower then upper; otherwise upper then lower.
template <class S>
BangBangPlan<S> bang_bang_plan(const Eigen::Matrix<S, 2, 1>& x, const ControlBounds& b) {
  using std::sqrt;
  const double a = b.upper;
  const double d = -b.lower;
  const S& x1 = x(0);
  const S& x2 = x(1);
  const S sigma = switching_function(x, b);
  if (sigma > 0.0 || (sigma == 0.0 && x2 < 0.0)) {
    // First arc u = −d keeps E = x1 + x2²/(2d); it meets the arc x1 = x2²/(2a) at x2s < 0.
    S energy = x1 + x2 * x2 / (2.0 * d);
    if (energy < 0.0) energy = S(0.0);  // rounding on the curve
    const S x2s = -sqrt(2.0 * energy * a * d / (a + d));
    S first = (x2 - x2s) / d;
    if (first < 0.0) first = S(0.0);
    return {b.lower, first, b.upper, S(-x2s / a)};
  }
  // First arc u = +a keeps E = x1 − x2²/(2a) ≤ 0; it meets the arc x1 = −x2²/(2d) at x2s > 0.
  S energy = x2 * x2 / (2.0 * a) - x1;
  if (energy < 0.0) energy = S(0.0);
  const S x2s = sqrt(2.0 * energy * a * d / (a + d));
  S first = (x2s - x2) / a;
  if (first < 0.0) first = S(0.0);
  return {b.upper, first, b.lower, S(x2s / d)};
}

/// Minimum time T(x) to bring x to the origin; T ≥ 0 and T(0) = 0.
template <class S>
S time_to_go(const Eigen::Matrix<S, 2, 1>& x, const ControlBounds& b) {
  return bang_bang_plan(x, b).total();
}

/// Time from x until the optimal control switches (0 when x is on the switching curve).
template <class S>
S switch_time(const Eigen::Matrix<S, 2, 1>& x, const ControlBounds& b) {
  return bang_bang_plan(x, b).first_duration;
}

/// State after time t under constant control u, exactly: x1 + x2 t + ½ u t², x2 + u t.
inline Eigen::Vector2d propagate_constant_control(const Eigen::Vector2d& x, double u, double t) {
  return {x(0) + x(1) * t + 0.5 * u * t * t, x(1) + u * t};
}

/// Optimal open-loop control at time t ≥ 0 from x0 (right-continuous; 0 after arrival).
inline double optimal_control_at(const Eigen::Vector2d& x0, double t, const ControlBounds& b) {
  const BangBangPlan<double> plan = bang_bang_plan(x0, b);
  if (t < plan.first_duration) return plan.first_control;
  if (t < plan.total()) return plan.second_control;
  return 0.0;
}

/// Optimal state at time t ≥ 0 from x0; the origin from T(x0) on.
inline Eigen::Vector2d optimal_state_at(const Eigen::Vector2d& x0, double t,
                                        const ControlBounds& b) {
  const BangBangPlan<double> plan = bang_bang_plan(x0, b);
  if (t >= plan.total()) return Eigen::Vector2d::Zero();
  if (t <= plan.first_duration) return propagate_constant_control(x0, plan.first_control, t);
  const Eigen::Vector2d at_switch =
      propagate_constant_control(x0, plan.first_control, plan.first_duration);
  return propagate_constant_control(at_switch, plan.second_control, t - plan.first_duration);
}

}  // namespace mintime
