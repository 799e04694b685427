#pragma once
// One test function per operator or function of the AD scalars, written once for every scalar
// type (SecondOrderDual, TapedDual, and Eigen's AutoDiff nested in itself as the reference).

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <utility>
#include <vector>

namespace mintime::testing {

constexpr int N = 3;
using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, N, 1>>;

/// z_i as the reference scalar: value, gradient e_i, Hessian 0.
inline Nested nested_variable(double value, int i) {
  Nested e{Inner(value, N, i)};
  e.derivatives() = Eigen::Matrix<Inner, N, 1>::Constant(Inner(0.0, Eigen::Matrix<double, N, 1>::Zero()));
  e.derivatives()(i) = Inner(1.0, Eigen::Matrix<double, N, 1>::Zero());
  return e;
}

// One test function per operator or function, written once for both scalar types. The
// arguments are shifted into each function's domain (a in (0.2, 0.8) for asin and acos, b and c
// positive for sqrt, log and pow).
// Nested AutoDiff has no pow of its own scalar; the reference uses exp(p log x) instead.
template <class S>
S power(const S& x, double p) {
  return pow(x, p);
}
inline Nested power(const Nested& x, double p) {
  using std::exp, std::log;
  return Nested(exp(Nested(log(x) * p)));
}

template <class S>
std::vector<std::pair<std::string, S>> functions(const S& a, const S& b, const S& c) {
  using std::acos, std::asin, std::atan2, std::cos, std::cosh, std::exp, std::log, std::sin, std::sinh, std::sqrt,
      std::tan, std::tanh;
  S compound = c;  // the compound assignments
  compound *= 2.0;
  compound -= a;
  compound /= 3.0;
  compound += b;
  // S(…) turns AutoDiff's expression types into the scalar.
  return {
      {"sum and difference", S(a + b - c + 2.0 - a * 0.5)},
      {"product", S(a * b * c)},
      {"quotient", S(a / (b + 0.5) + 3.0 / c - b / 4.0)},
      {"negation", S(-(a * b) + c)},
      {"compound assignment", compound},
      {"sqrt", S(sqrt(b * c + 1.0))},
      {"exp", S(exp(a * b))},
      {"log", S(log(b + c))},
      {"pow", power(S(b * c + 0.5), 2.7)},
      {"sin", S(sin(a * b + c))},
      {"cos", S(cos(a - b * c))},
      {"tan", S(tan(a * b * 0.3))},
      {"asin", S(asin(a * 0.9))},
      {"acos", S(acos(a * 0.9))},
      {"sinh", S(sinh(a + b))},
      {"cosh", S(cosh(a - c))},
      {"tanh", S(tanh(a * c))},
      {"atan2", S(atan2(S(a * b - 0.3), S(c - 0.6)))},
      {"abs2", S(abs2(S(a - b)))},
      // TapedDual keeps k·y and y + k on y's node with a scale: products, quotients and sums of
      // scaled operands, operations with one constant operand, and one node on both sides.
      {"scaled operands", S((a * 2.0) * (b * -3.0) + (a * 4.0) / (b * 0.5) - (c + 1.0) * 2.0 + sin(S(-a * 0.5)))},
      {"one constant operand",
       S(atan2(S(0.7), S(c * 2.0)) + atan2(S(b), S(-0.4)) + S(2.0) * S(b) + S(a) / S(4.0) + S(1.5) / S(c * 3.0))},
      {"one variable twice", S((a * 2.0) * (a * 3.0) + (b + 1.0) / (b * 2.0) + (c - a) - (c * 0.5))},
  };
}

}  // namespace mintime::testing
