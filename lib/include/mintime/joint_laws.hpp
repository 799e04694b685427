#pragma once
// Feedback laws for one joint, v = law(e, ė), by name, so that the law under test is a parameter.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mintime/double_integrator.hpp"

namespace mintime {

/// A feedback law for one joint: error state (e, ė) = (θ − θd, θ̇) to synthetic control v.
using JointLaw = std::function<double(const Eigen::Vector2d& error_state)>;

/// The law (22) evaluated at each sample and held: the paper's law taken literally.
JointLaw make_sign_at_sample_law(const ControlBounds& bounds);
/// The sample mean of law (22)'s control (sampled_switching_curve_law.hpp): the default.
JointLaw make_sampled_switching_curve_law(const ControlBounds& bounds, double sample_period);

/// The law names the command line accepts, default first.
std::vector<std::string> law_names();
/// The law of that name for these bounds and sample period; nullopt for an unknown name.
std::optional<JointLaw> make_law(std::string_view name, const ControlBounds& bounds,
                                 double sample_period);

}  // namespace mintime
