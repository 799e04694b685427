#pragma once
// The paper's control structure as one law on the arm's state: each joint's law on its error
// state, v clamped to the bounds, and the torque of the feedback linearization (4),
// τ = M(θ)v + C(θ, θ̇) + G(θ). A law whose output is a torque, for the torque-limited arm.

#include <Eigen/Core>

#include "mintime/arm_parameters.hpp"
#include "mintime/control_law.hpp"
#include "mintime/coriolis_model.hpp"
#include "mintime/double_integrator.hpp"

namespace mintime {

/// Where the joints go and how v becomes τ.
struct FeedbackLinearizedLawOptions {
  ArmParameters model;                       ///< the controller's model of the arm
  CoriolisModel coriolis = CoriolisModel::EulerLagrange;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  ///< θd, rad
  ControlBounds bounds;                      ///< v of each joint is clamped into them
};

/// τ = M(θ)v + C + G with vᵢ = joint(θᵢ − θdᵢ, θ̇ᵢ) clamped: n = 4 (θ, θ̇), m = 2 (τ). Each joint
/// has an instance of `joint` (n = 2, m = 1) of its own, reset with the law; throws InvalidInput
/// naming the field for bad options or a joint law that does not fit.
LawUnderTest feedback_linearized_law(std::string name, const LawUnderTest& joint,
                                     const FeedbackLinearizedLawOptions& options);

}  // namespace mintime
