#pragma once
// The value and first two derivatives of each elementary function at a point: one table of
// formulas for every AD scalar that differentiates to second order (second_order_dual.hpp,
// taped_dual.hpp), so that they cannot disagree.

#include <cmath>

#include "mintime/fast_sincos.hpp"

namespace mintime::elementary {

/// φ(x), φ'(x), φ''(x).
struct Derivatives {
  double f0, f1, f2;
};

inline Derivatives sqrt(double x) {
  const double s = std::sqrt(x);
  return {s, 0.5 / s, -0.25 / (s * x)};
}
inline Derivatives exp(double x) {
  const double e = std::exp(x);
  return {e, e, e};
}
inline Derivatives log(double x) {
  const double i = 1.0 / x;
  return {std::log(x), i, -i * i};
}
/// Three calls, not x^(p−2) times powers of x: at x = 0 that product is 0·∞.
inline Derivatives pow(double x, double p) {
  return {std::pow(x, p), p * std::pow(x, p - 1.0), p * (p - 1.0) * std::pow(x, p - 2.0)};
}
inline Derivatives sin(double x) {
  const SinCos t = fast_sincos(x);
  return {t.sin, t.cos, -t.sin};
}
inline Derivatives cos(double x) {
  const SinCos t = fast_sincos(x);
  return {t.cos, -t.sin, -t.cos};
}
inline Derivatives tan(double x) {
  const double t = std::tan(x), d = 1.0 + t * t;
  return {t, d, 2.0 * t * d};
}
inline Derivatives asin(double x) {
  const double r = 1.0 / std::sqrt(1.0 - x * x);
  return {std::asin(x), r, x * r * r * r};
}
inline Derivatives acos(double x) {
  const double r = 1.0 / std::sqrt(1.0 - x * x);
  return {std::acos(x), -r, -x * r * r * r};
}
inline Derivatives atan(double x) {
  const double d = 1.0 / (1.0 + x * x);
  return {std::atan(x), d, -2.0 * x * d * d};
}
inline Derivatives sinh(double x) {
  const double s = std::sinh(x), c = std::cosh(x);
  return {s, c, s};
}
inline Derivatives cosh(double x) {
  const double s = std::sinh(x), c = std::cosh(x);
  return {c, s, c};
}
inline Derivatives tanh(double x) {
  const double t = std::tanh(x), d = 1.0 - t * t;
  return {t, d, -2.0 * t * d};
}
inline Derivatives reciprocal(double x) {
  const double i = 1.0 / x;
  return {i, -i * i, 2.0 * i * i * i};
}

/// φ(a, b) and its first and second partial derivatives.
struct Derivatives2 {
  double f0, fa, fb, faa, fbb, fab;
};

/// q = a/b: q_a = 1/b, q_b = −q/b, q_aa = 0, q_bb = 2q/b², q_ab = −1/b² (q itself the division,
/// as double arithmetic gives it).
inline Derivatives2 quotient(double a, double b) {
  const double i = 1.0 / b, q = a / b;
  return {q, i, -q * i, 0.0, 2.0 * q * i * i, -i * i};
}

/// The angle of (x, y), a = y, b = x: θ_y = x/r², θ_x = −y/r², θ_yy = −θ_xx = −2xy/r⁴, θ_xy = (y² − x²)/r⁴.
inline Derivatives2 atan2(double y, double x) {
  const double r2 = x * x + y * y, r4 = r2 * r2;
  const double xy = x * y;
  return {std::atan2(y, x), x / r2, -y / r2, -2.0 * xy / r4, 2.0 * xy / r4, (y * y - x * x) / r4};
}

}  // namespace mintime::elementary
