#pragma once
// Feedback linearization of the arm into two double integrators θ̈ᵢ = vᵢ (paper eqs. 3–7).

#include "mintime/arm_dynamics.hpp"

namespace mintime {

/// Torque (4) τ = M(θ)v + C(θ, θ̇) + G(θ); gives θ̈ = v exactly when the plant matches the model.
template <class S>
Vector2<S> feedback_linearization_torque(const ArmParameters& model, const Vector2<S>& theta,
                                         const Vector2<S>& theta_dot, const Vector2<S>& v,
                                         CoriolisModel coriolis) {
  return inverse_dynamics(model, theta, theta_dot, v, coriolis);
}

}  // namespace mintime
