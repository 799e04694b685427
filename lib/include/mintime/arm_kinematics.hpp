#pragma once
// Forward kinematics of the two-link arm, the paper's direct geometric model (eq. 1).

#include "mintime/arm_dynamics.hpp"

namespace mintime {

/// Elbow position (l1 sin θ1, l1 cos θ1): angles from the upward vertical, y up.
template <class S>
Vector2<S> elbow_position(const ArmParameters& p, const Vector2<S>& theta) {
  using std::cos;
  using std::sin;
  Vector2<S> xy;
  xy << p.l1 * sin(theta(0)), p.l1 * cos(theta(0));
  return xy;
}

/// End-effector position (x, y) of eq. (1).
template <class S>
Vector2<S> end_effector_position(const ArmParameters& p, const Vector2<S>& theta) {
  using std::cos;
  using std::sin;
  const S outer = theta(0) + theta(1);
  Vector2<S> xy = elbow_position(p, theta);
  xy(0) += p.l2 * sin(outer);
  xy(1) += p.l2 * cos(outer);
  return xy;
}

}  // namespace mintime
