#include "mintime/joint_laws.hpp"

#include <algorithm>
#include <cmath>

#include "mintime/error.hpp"
#include "mintime/sampled_switching_curve_law.hpp"

namespace mintime {

JointLaw make_sign_at_sample_law(const ControlBounds& bounds) {
  return [bounds](const Eigen::Vector2d& x) { return switching_curve_law(x, bounds); };
}

JointLaw make_sampled_switching_curve_law(const ControlBounds& bounds, double sample_period) {
  return [bounds, sample_period](const Eigen::Vector2d& x) {
    return sample_mean_control(x, sample_period, bounds);
  };
}

JointLaw make_switching_curve_law(const ControlBounds& bounds) { return make_sign_at_sample_law(bounds); }

JointLaw make_semicircle_law(double bound) {
  return [bound](const Eigen::Vector2d& x) {
    const double a = std::abs(x(0)) / bound;
    const double centre = 2.0 * std::floor(a / 2.0) + 1.0;  // the odd multiple of bound nearest |x1|
    const double height = bound * std::sqrt(std::max(0.0, 1.0 - (a - centre) * (a - centre)));
    const double above = x(1) - (x(0) > 0.0 ? -height : height);
    return above > 0.0 ? -bound : above < 0.0 ? bound : (x(0) > 0.0 ? bound : -bound);
  };
}

JointLaw make_scaled_curve_law(const ControlBounds& bounds, double scale) {
  return [bounds, scale](const Eigen::Vector2d& x) {
    const double x2 = x(1);
    const double a = x2 >= 0.0 ? -bounds.lower : bounds.upper;  // the arc's bound
    const double sigma = x(0) + scale * x2 * std::abs(x2) / (2.0 * a);
    if (sigma > 0.0) return bounds.lower;
    if (sigma < 0.0) return bounds.upper;
    return 0.0;
  };
}

JointLaw make_sign_error_law(const ControlBounds& bounds) {
  return [bounds](const Eigen::Vector2d& x) {
    const double sigma = switching_function(x, bounds);
    if (sigma > 0.0) return bounds.upper;
    if (sigma < 0.0) return bounds.lower;
    return 0.0;
  };
}

JointLaw make_saturated_pd_law(const ControlBounds& bounds, double kp, double kd) {
  return [bounds, kp, kd](const Eigen::Vector2d& x) {
    return std::clamp(-kp * x(0) - kd * x(1), bounds.lower, bounds.upper);
  };
}

void validate(const PtosParameters& p, std::string_view prefix) {
  const std::string f(prefix);
  require_positive(f + "bandwidth", p.bandwidth);
  if (!(p.acceleration_fraction > 0.0 && p.acceleration_fraction <= 1.0))
    throw InvalidInput(f + "acceleration_fraction", format_value(p.acceleration_fraction),
                       "must be in (0, 1]");
}

JointLaw make_ptos_law(const ControlBounds& bounds, const PtosParameters& p) {
  validate(p);
  const double k1 = p.bandwidth * p.bandwidth;
  const double k2 = std::sqrt(2.0 * k1 / p.acceleration_fraction);
  const double alpha = p.acceleration_fraction;
  return [bounds, k1, k2, alpha](const Eigen::Vector2d& x) {
    const double e = x(0);
    // Braking toward e = 0 from e > 0 uses the upper bound, from e < 0 the lower one.
    const double u = e >= 0.0 ? bounds.upper : -bounds.lower;
    const double linear_zone = u / k1;  // where the two pieces of f meet with equal slope
    const double f = std::abs(e) <= linear_zone
                         ? (k1 / k2) * e
                         : std::copysign(std::sqrt(2.0 * alpha * u * std::abs(e)) - u / k2, e);
    return std::clamp(k2 * (-f - x(1)), bounds.lower, bounds.upper);
  };
}

JointLaw make_law(JointLawKind kind, const ControlBounds& bounds, double sample_period, const PtosParameters& ptos) {
  switch (kind) {
    case JointLawKind::SwitchingCurve:
      return make_sampled_switching_curve_law(bounds, sample_period);
    case JointLawKind::SignAtSample:
      return make_sign_at_sample_law(bounds);
    case JointLawKind::Ptos:
      return make_ptos_law(bounds, ptos);
  }
  throw InvalidInput("law", std::to_string(static_cast<int>(kind)), "is not a JointLawKind");
}

}  // namespace mintime
