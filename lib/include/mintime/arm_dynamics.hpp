#pragma once
// Equations of motion of the two-link planar arm, M(θ)θ̈ + C(θ, θ̇) + G(θ) = τ  (paper eq. 2).
//
// Point masses m1, m2 at the link ends; angles from the upward vertical, y up, gravity along −y
// (docs/errata.md). Every function is a template on the scalar type S, so the same code evaluates in
// double and under automatic differentiation (e.g. Eigen::AutoDiffScalar).

#include <Eigen/Core>

#include "mintime/arm_parameters.hpp"
#include "mintime/coriolis_model.hpp"

namespace mintime {

template <class S>
using Vector2 = Eigen::Matrix<S, 2, 1>;
template <class S>
using Matrix2 = Eigen::Matrix<S, 2, 2>;

/// Inertia matrix M(θ) of Section 2 (entries D1 … D4).
template <class S>
Matrix2<S> inertia_matrix(const ArmParameters& p, const Vector2<S>& theta) {
  using std::cos;
  const S coupling = p.m2 * p.l1 * p.l2 * cos(theta(1));
  const double d4 = p.m2 * p.l2 * p.l2;
  const S d1 = (p.m1 + p.m2) * p.l1 * p.l1 + d4 + 2.0 * coupling;
  const S d2 = d4 + coupling;
  Matrix2<S> m;
  m << d1, d2, d2, S(d4);
  return m;
}

/// Time derivative Ṁ(θ, θ̇) = (∂M/∂θ2) θ̇2 of the inertia matrix.
template <class S>
Matrix2<S> inertia_matrix_rate(const ArmParameters& p, const Vector2<S>& theta,
                               const Vector2<S>& theta_dot) {
  using std::sin;
  const S rate = -p.m2 * p.l1 * p.l2 * sin(theta(1)) * theta_dot(1);
  Matrix2<S> m;
  m << 2.0 * rate, rate, rate, S(0.0);
  return m;
}

/// Coriolis and centrifugal vector C(θ, θ̇), h = m2 l1 l2 sin θ2 (docs/errata.md, "The Coriolis vector").
/// EulerLagrange: (−h(2θ̇1θ̇2 + θ̇2²), hθ̇1²). PaperPrinted: (−h(2θ̇1θ̇2 + θ̇1²), −hθ̇1θ̇2).
template <class S>
Vector2<S> coriolis_vector(const ArmParameters& p, const Vector2<S>& theta,
                           const Vector2<S>& theta_dot, CoriolisModel model) {
  using std::sin;
  const S h = p.m2 * p.l1 * p.l2 * sin(theta(1));
  const S& w1 = theta_dot(0);
  const S& w2 = theta_dot(1);
  Vector2<S> c;
  if (model == CoriolisModel::EulerLagrange) {
    c << -h * (2.0 * w1 * w2 + w2 * w2), h * w1 * w1;
  } else {
    c << -h * (2.0 * w1 * w2 + w1 * w1), -h * w1 * w2;
  }
  return c;
}

/// Gravity vector G(θ) = ∂V/∂θ of Section 2.
template <class S>
Vector2<S> gravity_vector(const ArmParameters& p, const Vector2<S>& theta) {
  using std::sin;
  const S outer = p.m2 * p.g * p.l2 * sin(theta(0) + theta(1));
  Vector2<S> gvec;
  gvec << -(p.m1 + p.m2) * p.g * p.l1 * sin(theta(0)) - outer, -outer;
  return gvec;
}

/// Solves the symmetric 2×2 system m x = b by Cramer's rule (AD-friendly, no pivoting needed
/// since M is positive definite).
template <class S>
Vector2<S> solve_2x2(const Matrix2<S>& m, const Vector2<S>& b) {
  const S det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  Vector2<S> x;
  x << (m(1, 1) * b(0) - m(0, 1) * b(1)) / det, (m(0, 0) * b(1) - m(1, 0) * b(0)) / det;
  return x;
}

/// Forward dynamics θ̈ = M⁻¹(τ − C − G)  (eq. 3).
template <class S>
Vector2<S> forward_dynamics(const ArmParameters& p, const Vector2<S>& theta,
                            const Vector2<S>& theta_dot, const Vector2<S>& tau,
                            CoriolisModel model) {
  const Vector2<S> rhs =
      tau - coriolis_vector(p, theta, theta_dot, model) - gravity_vector(p, theta);
  return solve_2x2<S>(inertia_matrix(p, theta), rhs);
}

/// Inverse dynamics τ = M θ̈ + C + G  (eq. 2 solved for τ).
template <class S>
Vector2<S> inverse_dynamics(const ArmParameters& p, const Vector2<S>& theta,
                            const Vector2<S>& theta_dot, const Vector2<S>& theta_ddot,
                            CoriolisModel model) {
  return inertia_matrix(p, theta) * theta_ddot + coriolis_vector(p, theta, theta_dot, model) +
         gravity_vector(p, theta);
}

/// Kinetic energy ½ θ̇ᵀ M(θ) θ̇.
template <class S>
S kinetic_energy(const ArmParameters& p, const Vector2<S>& theta, const Vector2<S>& theta_dot) {
  return 0.5 * theta_dot.dot(inertia_matrix(p, theta) * theta_dot);
}

/// Potential energy V(θ) = g((m1 + m2) l1 cos θ1 + m2 l2 cos(θ1 + θ2)), zero at the shoulder height.
template <class S>
S potential_energy(const ArmParameters& p, const Vector2<S>& theta) {
  using std::cos;
  return p.g * ((p.m1 + p.m2) * p.l1 * cos(theta(0)) + p.m2 * p.l2 * cos(theta(0) + theta(1)));
}

}  // namespace mintime
