#pragma once
// A scalar that records what is computed with it into an ExpressionGraph, as the Python package
// records a user's functions (python/mintime/symbolic.py): the tests run C++ models and the
// scalar test functions through it, to compare the graph's derivatives with the compiled AD's.

#include <Eigen/Core>
#include <cmath>

#include "mintime/expression_graph.hpp"

namespace mintime::testing {

/// This thread's graph being recorded.
inline ExpressionGraph& recording() {
  thread_local ExpressionGraph graph;
  return graph;
}

/// A node of the recording, or a constant not yet recorded (node −1).
struct Traced {
  int node = -1;
  double constant = 0.0;

  Traced(double value = 0.0) : constant(value) {}  // NOLINT: a constant converts implicitly, as for the AD scalars
  /// Input i of the recording.
  static Traced input(int i) { return record({ExpressionOperation::input, i, -1, 0.0}); }
  /// The node of this value, recording a constant the first time it is used.
  [[nodiscard]] int at() const {
    return node >= 0 ? node : record({ExpressionOperation::constant, -1, -1, constant}).node;
  }
  static Traced record(const ExpressionNode& n) {
    recording().nodes.push_back(n);
    Traced t;
    t.node = static_cast<int>(recording().nodes.size()) - 1;
    return t;
  }
  static Traced unary(ExpressionOperation op, const Traced& a, double value = 0.0) {
    return record({op, a.at(), -1, value});
  }
  static Traced binary(ExpressionOperation op, const Traced& a, const Traced& b) {
    return record({op, a.at(), b.at(), 0.0});
  }

  Traced& operator+=(const Traced& b) { return *this = *this + b; }
  Traced& operator-=(const Traced& b) { return *this = *this - b; }
  Traced& operator*=(const Traced& b) { return *this = *this * b; }
  Traced& operator/=(const Traced& b) { return *this = *this / b; }
  friend Traced operator+(const Traced& a, const Traced& b) { return binary(ExpressionOperation::add, a, b); }
  friend Traced operator-(const Traced& a, const Traced& b) { return binary(ExpressionOperation::subtract, a, b); }
  friend Traced operator*(const Traced& a, const Traced& b) { return binary(ExpressionOperation::multiply, a, b); }
  friend Traced operator/(const Traced& a, const Traced& b) { return binary(ExpressionOperation::divide, a, b); }
  friend Traced operator-(const Traced& a) { return unary(ExpressionOperation::negate, a); }
  friend Traced operator+(const Traced& a) { return a; }
  friend Traced sqrt(const Traced& a) { return unary(ExpressionOperation::sqrt, a); }
  friend Traced exp(const Traced& a) { return unary(ExpressionOperation::exp, a); }
  friend Traced log(const Traced& a) { return unary(ExpressionOperation::log, a); }
  friend Traced pow(const Traced& a, double p) { return unary(ExpressionOperation::power, a, p); }
  friend Traced sin(const Traced& a) { return unary(ExpressionOperation::sin, a); }
  friend Traced cos(const Traced& a) { return unary(ExpressionOperation::cos, a); }
  friend Traced tan(const Traced& a) { return unary(ExpressionOperation::tan, a); }
  friend Traced asin(const Traced& a) { return unary(ExpressionOperation::asin, a); }
  friend Traced acos(const Traced& a) { return unary(ExpressionOperation::acos, a); }
  friend Traced atan(const Traced& a) { return unary(ExpressionOperation::atan, a); }
  friend Traced sinh(const Traced& a) { return unary(ExpressionOperation::sinh, a); }
  friend Traced cosh(const Traced& a) { return unary(ExpressionOperation::cosh, a); }
  friend Traced tanh(const Traced& a) { return unary(ExpressionOperation::tanh, a); }
  friend Traced abs(const Traced& a) { return unary(ExpressionOperation::abs, a); }
  friend Traced abs2(const Traced& a) { return a * a; }
  friend Traced atan2(const Traced& y, const Traced& x) { return binary(ExpressionOperation::atan2, y, x); }
  friend Traced min(const Traced& a, const Traced& b) { return binary(ExpressionOperation::minimum, a, b); }
  friend Traced max(const Traced& a, const Traced& b) { return binary(ExpressionOperation::maximum, a, b); }
};

/// Starts a recording of n inputs, each recorded: the inputs to run the function on.
inline std::vector<Traced> begin_recording(int n) {
  recording() = ExpressionGraph{n, {}, {}};
  std::vector<Traced> z;
  for (int i = 0; i < n; ++i) z.push_back(Traced::input(i));
  return z;
}

/// Ends the recording with these outputs: the graph.
inline ExpressionGraph end_recording(const std::vector<Traced>& outputs) {
  for (const Traced& y : outputs) recording().outputs.push_back(y.at());
  return recording();
}

}  // namespace mintime::testing

namespace Eigen {

/// Lets Traced be the scalar of Eigen matrices.
template <>
struct NumTraits<mintime::testing::Traced> : NumTraits<double> {
  using Real = mintime::testing::Traced;
  using NonInteger = mintime::testing::Traced;
  using Nested = mintime::testing::Traced;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 1, MulCost = 1 };
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<mintime::testing::Traced, double, BinaryOp> {
  using ReturnType = mintime::testing::Traced;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, mintime::testing::Traced, BinaryOp> {
  using ReturnType = mintime::testing::Traced;
};

}  // namespace Eigen
