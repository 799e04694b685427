#include "mintime/joint_laws.hpp"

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

std::vector<std::string> law_names() { return {"switching-curve", "sign-at-sample"}; }

std::optional<JointLaw> make_law(std::string_view name, const ControlBounds& bounds,
                                 double sample_period) {
  if (name == "switching-curve") return make_sampled_switching_curve_law(bounds, sample_period);
  if (name == "sign-at-sample") return make_sign_at_sample_law(bounds);
  return std::nullopt;
}

}  // namespace mintime
