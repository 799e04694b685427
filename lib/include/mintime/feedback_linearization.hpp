#pragma once
// Feedback linearization of the arm into two double integrators θ̈ᵢ = vᵢ (paper eqs. 3–7).

#include <cmath>

#include "mintime/arm_dynamics.hpp"
#include "mintime/fast_sincos.hpp"

namespace mintime {

/// Torque (4) τ = M(θ)v + C(θ, θ̇) + G(θ); gives θ̈ = v exactly when the plant matches the model.
template <class S>
Vector2<S> feedback_linearization_torque(const ArmParameters& model, const Vector2<S>& theta,
                                         const Vector2<S>& theta_dot, const Vector2<S>& v,
                                         CoriolisModel coriolis) {
  return inverse_dynamics(model, theta, theta_dot, v, coriolis);
}

/// The same torque (4) in double with the trigonometry shared: one inline sin/cos pair per joint
/// angle (fast_sincos.hpp) and
/// sin(θ1 + θ2) = s1c2 + c1s2, instead of four library calls. Matches the generic version to
/// rounding (tests/lib/feedback_linearization_test.cpp); the controller's hot path.
inline Eigen::Vector2d feedback_linearization_torque_fast(const ArmParameters& p, const Eigen::Vector2d& theta,
                                                          const Eigen::Vector2d& theta_dot,
                                                          const Eigen::Vector2d& v, CoriolisModel coriolis) {
  const SinCos a = fast_sincos(theta(0)), b = fast_sincos(theta(1));
  const double s1 = a.sin, c1 = a.cos, s2 = b.sin, c2 = b.cos;
  const double s12 = s1 * c2 + c1 * s2;
  const double l1l2 = p.m2 * p.l1 * p.l2;
  const double d4 = p.m2 * p.l2 * p.l2;
  const double d2 = d4 + l1l2 * c2;
  const double d1 = (p.m1 + p.m2) * p.l1 * p.l1 + d4 + 2.0 * l1l2 * c2;
  const double h = l1l2 * s2;
  const double w1 = theta_dot(0), w2 = theta_dot(1);
  double coriolis1, coriolis2;
  if (coriolis == CoriolisModel::EulerLagrange) {
    coriolis1 = -h * (2.0 * w1 * w2 + w2 * w2);
    coriolis2 = h * w1 * w1;
  } else {
    coriolis1 = -h * (2.0 * w1 * w2 + w1 * w1);
    coriolis2 = -h * w1 * w2;
  }
  const double outer = p.m2 * p.g * p.l2 * s12;
  const double gravity1 = -(p.m1 + p.m2) * p.g * p.l1 * s1 - outer;
  const double gravity2 = -outer;
  return {d1 * v(0) + d2 * v(1) + coriolis1 + gravity1, d2 * v(0) + d4 * v(1) + coriolis2 + gravity2};
}

}  // namespace mintime
