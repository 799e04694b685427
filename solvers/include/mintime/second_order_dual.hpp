#pragma once
// A scalar carrying a value with its gradient and Hessian in N variables: forward-mode automatic
// differentiation to second order in one pass, gradients and Hessians propagated by the chain
// rule through every operation (Griewank and Walther, "Evaluating Derivatives", 2nd ed., 2008,
// on higher-order forward mode). It serves the endpoint functions' Hessians, evaluated once per
// solve; the points' weighted Hessians, evaluated at every point, use second-order adjoints
// (taped_dual.hpp), less work per point for more than a few variables (docs/solvers.md, "Performance").
//
// A model's templated dynamics that compile with Eigen's AutoDiffScalar compile with this: it
// provides the same operators and functions (abs, abs2, sqrt, exp, log, pow with a double
// exponent, sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, min, max), found by
// argument-dependent lookup after `using std::sin;` and the like.

#include <Eigen/Core>
#include <cmath>

#include "mintime/elementary_derivatives.hpp"

namespace mintime {

/// Value, gradient and Hessian (lower triangle, row by row) of a function of N variables.
template <int N>
class SecondOrderDual {
 public:
  static constexpr int packed_size = N * (N + 1) / 2;
  using Gradient = Eigen::Matrix<double, N, 1>;
  using PackedHessian = Eigen::Matrix<double, packed_size, 1>;

  /// A constant: zero gradient and Hessian.
  SecondOrderDual(double value = 0.0) : value_(value), gradient_(Gradient::Zero()), hessian_(PackedHessian::Zero()) {}

  /// The variable z_index with the given value.
  static SecondOrderDual variable(double value, int index) {
    SecondOrderDual x(value);
    x.gradient_(index) = 1.0;
    return x;
  }

  /// The value.
  [[nodiscard]] double value() const { return value_; }
  /// ∂/∂z.
  [[nodiscard]] const Gradient& gradient() const { return gradient_; }
  /// ∂²/∂z_r∂z_c for c ≤ r, at index r(r + 1)/2 + c.
  [[nodiscard]] const PackedHessian& packed_hessian() const { return hessian_; }
  /// One entry of the Hessian, either triangle.
  [[nodiscard]] double hessian(int r, int c) const { return r >= c ? hessian_(r * (r + 1) / 2 + c) : hessian_(c * (c + 1) / 2 + r); }

  SecondOrderDual& operator+=(const SecondOrderDual& b) {
    value_ += b.value_;
    gradient_ += b.gradient_;
    hessian_ += b.hessian_;
    return *this;
  }
  SecondOrderDual& operator-=(const SecondOrderDual& b) {
    value_ -= b.value_;
    gradient_ -= b.gradient_;
    hessian_ -= b.hessian_;
    return *this;
  }
  SecondOrderDual& operator*=(const SecondOrderDual& b) { return *this = *this * b; }
  SecondOrderDual& operator/=(const SecondOrderDual& b) { return *this = *this / b; }
  SecondOrderDual& operator+=(double b) {
    value_ += b;
    return *this;
  }
  SecondOrderDual& operator-=(double b) {
    value_ -= b;
    return *this;
  }
  SecondOrderDual& operator*=(double b) { return *this = *this * b; }
  SecondOrderDual& operator/=(double b) { return *this = *this * (1.0 / b); }

  friend SecondOrderDual operator+(SecondOrderDual a, const SecondOrderDual& b) { return a += b; }
  friend SecondOrderDual operator+(SecondOrderDual a, double b) { return a += b; }
  friend SecondOrderDual operator+(double a, SecondOrderDual b) { return b += a; }
  friend SecondOrderDual operator-(SecondOrderDual a, const SecondOrderDual& b) { return a -= b; }
  friend SecondOrderDual operator-(SecondOrderDual a, double b) { return a -= b; }
  friend SecondOrderDual operator-(double a, const SecondOrderDual& b) { return -b + a; }
  friend SecondOrderDual operator+(const SecondOrderDual& a) { return a; }
  friend SecondOrderDual operator-(const SecondOrderDual& a) {
    SecondOrderDual r{Uninitialized{}};
    r.value_ = -a.value_;
    r.gradient_ = -a.gradient_;
    r.hessian_ = -a.hessian_;
    return r;
  }
  /// (ab)'' = a''b + ab'' + a'b'ᵀ + b'a'ᵀ.
  friend SecondOrderDual operator*(const SecondOrderDual& a, const SecondOrderDual& b) {
    SecondOrderDual r{Uninitialized{}};
    r.value_ = a.value_ * b.value_;
    r.gradient_ = a.gradient_ * b.value_ + b.gradient_ * a.value_;
    r.hessian_ = a.hessian_ * b.value_ + b.hessian_ * a.value_;
    add_symmetric_product(r.hessian_, a.gradient_, b.gradient_);
    return r;
  }
  friend SecondOrderDual operator*(const SecondOrderDual& a, double b) {
    SecondOrderDual r{Uninitialized{}};
    r.value_ = a.value_ * b;
    r.gradient_ = a.gradient_ * b;
    r.hessian_ = a.hessian_ * b;
    return r;
  }
  friend SecondOrderDual operator*(double a, const SecondOrderDual& b) { return b * a; }
  friend SecondOrderDual operator/(const SecondOrderDual& a, const SecondOrderDual& b) { return a * reciprocal(b); }
  friend SecondOrderDual operator/(const SecondOrderDual& a, double b) { return a * (1.0 / b); }
  friend SecondOrderDual operator/(double a, const SecondOrderDual& b) { return a * reciprocal(b); }

  friend bool operator==(const SecondOrderDual& a, const SecondOrderDual& b) { return a.value_ == b.value_; }
  friend bool operator!=(const SecondOrderDual& a, const SecondOrderDual& b) { return a.value_ != b.value_; }
  friend bool operator<(const SecondOrderDual& a, const SecondOrderDual& b) { return a.value_ < b.value_; }
  friend bool operator<=(const SecondOrderDual& a, const SecondOrderDual& b) { return a.value_ <= b.value_; }
  friend bool operator>(const SecondOrderDual& a, const SecondOrderDual& b) { return a.value_ > b.value_; }
  friend bool operator>=(const SecondOrderDual& a, const SecondOrderDual& b) { return a.value_ >= b.value_; }

  friend SecondOrderDual abs(const SecondOrderDual& x) { return x.value_ < 0 ? -x : x; }
  friend SecondOrderDual abs2(const SecondOrderDual& x) { return x * x; }
  friend SecondOrderDual sqrt(const SecondOrderDual& x) { return chain(x, elementary::sqrt(x.value_)); }
  friend SecondOrderDual exp(const SecondOrderDual& x) { return chain(x, elementary::exp(x.value_)); }
  friend SecondOrderDual log(const SecondOrderDual& x) { return chain(x, elementary::log(x.value_)); }
  friend SecondOrderDual pow(const SecondOrderDual& x, double p) { return chain(x, elementary::pow(x.value_, p)); }
  friend SecondOrderDual sin(const SecondOrderDual& x) { return chain(x, elementary::sin(x.value_)); }
  friend SecondOrderDual cos(const SecondOrderDual& x) { return chain(x, elementary::cos(x.value_)); }
  friend SecondOrderDual tan(const SecondOrderDual& x) { return chain(x, elementary::tan(x.value_)); }
  friend SecondOrderDual asin(const SecondOrderDual& x) { return chain(x, elementary::asin(x.value_)); }
  friend SecondOrderDual acos(const SecondOrderDual& x) { return chain(x, elementary::acos(x.value_)); }
  friend SecondOrderDual atan(const SecondOrderDual& x) { return chain(x, elementary::atan(x.value_)); }
  friend SecondOrderDual sinh(const SecondOrderDual& x) { return chain(x, elementary::sinh(x.value_)); }
  friend SecondOrderDual cosh(const SecondOrderDual& x) { return chain(x, elementary::cosh(x.value_)); }
  friend SecondOrderDual tanh(const SecondOrderDual& x) { return chain(x, elementary::tanh(x.value_)); }
  friend SecondOrderDual atan2(const SecondOrderDual& y, const SecondOrderDual& x) {
    return chain2(y, x, elementary::atan2(y.value_, x.value_));
  }
  friend SecondOrderDual min(const SecondOrderDual& a, const SecondOrderDual& b) { return b < a ? b : a; }
  friend SecondOrderDual max(const SecondOrderDual& a, const SecondOrderDual& b) { return a < b ? b : a; }

 private:
  struct Uninitialized {};
  explicit SecondOrderDual(Uninitialized) {}

  // h += a bᵀ + b aᵀ on the lower triangle.
  static void add_symmetric_product(PackedHessian& h, const Gradient& a, const Gradient& b) {
    int k = 0;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c <= r; ++c) h(k++) += a(r) * b(c) + b(r) * a(c);
  }

  // φ(x) from φ(x₀), φ'(x₀), φ''(x₀): ∇ = φ'∇x, ∇² = φ'∇²x + φ''∇x∇xᵀ.
  static SecondOrderDual chain(const SecondOrderDual& x, double f0, double f1, double f2) {
    SecondOrderDual r{Uninitialized{}};
    r.value_ = f0;
    r.gradient_ = f1 * x.gradient_;
    r.hessian_ = f1 * x.hessian_;
    const Gradient half = (0.5 * f2) * x.gradient_;
    add_symmetric_product(r.hessian_, half, x.gradient_);
    return r;
  }

  static SecondOrderDual reciprocal(const SecondOrderDual& x) { return chain(x, elementary::reciprocal(x.value_)); }
  static SecondOrderDual chain(const SecondOrderDual& x, const elementary::Derivatives& d) {
    return chain(x, d.f0, d.f1, d.f2);
  }
  static SecondOrderDual chain2(const SecondOrderDual& a, const SecondOrderDual& b, const elementary::Derivatives2& d) {
    return chain2(a, b, d.f0, d.fa, d.fb, d.faa, d.fbb, d.fab);
  }

  // φ(a, b) from φ and its first and second partial derivatives at (a₀, b₀).
  static SecondOrderDual chain2(const SecondOrderDual& a, const SecondOrderDual& b, double f0, double fa, double fb,
                                double faa, double fbb, double fab) {
    SecondOrderDual r{Uninitialized{}};
    r.value_ = f0;
    r.gradient_ = fa * a.gradient_ + fb * b.gradient_;
    r.hessian_ = fa * a.hessian_ + fb * b.hessian_;
    const Gradient mixed = (0.5 * faa) * a.gradient_ + fab * b.gradient_;
    add_symmetric_product(r.hessian_, mixed, a.gradient_);  // faa a'a'ᵀ + fab (b'a'ᵀ + a'b'ᵀ)
    const Gradient half_b = (0.5 * fbb) * b.gradient_;
    add_symmetric_product(r.hessian_, half_b, b.gradient_);
    return r;
  }

  double value_;
  Gradient gradient_;
  PackedHessian hessian_;
};

}  // namespace mintime

namespace Eigen {

/// Lets SecondOrderDual be the scalar of Eigen matrices, as AutoDiffScalar is.
template <int N>
struct NumTraits<mintime::SecondOrderDual<N>> : NumTraits<double> {
  using Real = mintime::SecondOrderDual<N>;
  using NonInteger = mintime::SecondOrderDual<N>;
  using Nested = mintime::SecondOrderDual<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N + N * (N + 1) / 2,
    AddCost = 1 + N + N * (N + 1) / 2,
    MulCost = 3 * (1 + N + N * (N + 1) / 2)
  };
};

/// double ⊙ SecondOrderDual and SecondOrderDual ⊙ double in Eigen expressions.
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<mintime::SecondOrderDual<N>, double, BinaryOp> {
  using ReturnType = mintime::SecondOrderDual<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, mintime::SecondOrderDual<N>, BinaryOp> {
  using ReturnType = mintime::SecondOrderDual<N>;
};

}  // namespace Eigen
