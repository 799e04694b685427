#pragma once
// Second-order adjoints, "reverse over forward" (Griewank and Walther, "Evaluating Derivatives",
// 2nd ed., 2008, ch. 5): a function of N variables runs once in TapedDual<N>, a first-order dual
// (value and N tangents) whose every operation records its partials, themselves duals, on this
// thread's tape; one reverse sweep of the adjoints of s = Σ wᵢ yᵢ over the tape, each adjoint a
// dual too, leaves at variable i both ∂s/∂zᵢ and ∂²s/∂zᵢ∂z_j. It gives the weighted Hessian of
// the collocation points in O(N) passes' work where SecondOrderDual needs O(N²) (measured in
// docs/solvers.md, "Performance", "Second-order adjoints").
//
// A model's templated dynamics that compile with SecondOrderDual compile with this: the same
// operators and functions, found by argument-dependent lookup after `using std::sin;` and the like.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "mintime/elementary_derivatives.hpp"

namespace mintime {

/// A value and its N directional derivatives: a first-order dual.
template <int N>
struct Tangent {
  double v = 0.0;
  Eigen::Matrix<double, N, 1> d = Eigen::Matrix<double, N, 1>::Zero();
};

/// The operations of one evaluation, in order: variables first, then per operation its inputs
/// and partials, constants (sums, scalings) in the node, duals in `partials`.
template <int N>
class Tape {
 public:
  struct Node {
    int in[2];
    int partials;  ///< −1: the constants c; else the index of this node's two dual partials
    double c[2];
  };

  /// This thread's tape: reused, so that it allocates only while it grows.
  static Tape& current() {
    thread_local Tape tape;
    return tape;
  }
  /// Forgets the last evaluation (keeping the memory); call before its variables are made.
  void clear() {
    nodes_.clear();
    partials_.clear();
  }
  /// Records a node; its index.
  int push(const Node& node) {
    nodes_.push_back(node);
    return static_cast<int>(nodes_.size()) - 1;
  }
  /// Records a general operation's two dual partials; the index of the first.
  int push_partials(const Tangent<N>& a, const Tangent<N>& b) {
    partials_.push_back(a);
    partials_.push_back(b);
    return static_cast<int>(partials_.size()) - 2;
  }

  /// Starts the reverse sweep: every adjoint zero.
  void begin_sweep() { adjoints_.assign(nodes_.size(), Tangent<N>{}); }
  /// Adds w to the adjoint of the recorded value at `index` (none for −1, a constant).
  void seed(int index, double w) {
    if (index >= 0) adjoints_[static_cast<std::size_t>(index)].v += w;
  }
  /// The sweep; then ∂s/∂z_i is gradient(i) and ∂²s/∂z_i∂z_j is hessian(i, j), for the N variables.
  void sweep() {
    for (std::size_t k = nodes_.size(); k-- > static_cast<std::size_t>(N);) {
      const Node& node = nodes_[k];
      const Tangent<N>& a = adjoints_[k];
      for (int j = 0; j < 2; ++j) {
        if (node.in[j] < 0) continue;
        Tangent<N>& target = adjoints_[static_cast<std::size_t>(node.in[j])];
        if (node.partials < 0) {
          target.v += node.c[j] * a.v;
          target.d += node.c[j] * a.d;
        } else {
          const Tangent<N>& p = partials_[static_cast<std::size_t>(node.partials + j)];
          target.v += a.v * p.v;
          target.d += a.v * p.d + p.v * a.d;
        }
      }
    }
  }
  /// After sweep(): ∂s/∂z_i.
  [[nodiscard]] double gradient(int i) const { return adjoints_[static_cast<std::size_t>(i)].v; }
  /// After sweep(): ∂²s/∂z_i∂z_j (symmetric to rounding).
  [[nodiscard]] double hessian(int i, int j) const { return adjoints_[static_cast<std::size_t>(i)].d(j); }

 private:
  std::vector<Node> nodes_;
  std::vector<Tangent<N>> partials_;
  std::vector<Tangent<N>> adjoints_;
};

/// A scalar whose operations are recorded on this thread's Tape<N>: value and N tangents, and
/// the index of its node (−1 for a constant, which is not recorded).
template <int N>
class TapedDual {
 public:
  /// A constant.
  TapedDual(double value = 0.0) { t_.v = value; }
  /// Variable i, node i: make variables 0 … N − 1 first, in order, on a cleared tape.
  static TapedDual variable(double value, int i) {
    TapedDual r(value);
    r.t_.d(i) = 1.0;
    r.index_ = Tape<N>::current().push({{-1, -1}, -1, {0.0, 0.0}});
    return r;
  }
  /// The value.
  [[nodiscard]] double value() const { return t_.v; }
  /// ∂/∂z (from the forward pass).
  [[nodiscard]] const Eigen::Matrix<double, N, 1>& gradient() const { return t_.d; }
  /// The node, −1 for a constant.
  [[nodiscard]] int index() const { return index_; }

  TapedDual& operator+=(const TapedDual& b) { return *this = *this + b; }
  TapedDual& operator-=(const TapedDual& b) { return *this = *this - b; }
  TapedDual& operator*=(const TapedDual& b) { return *this = *this * b; }
  TapedDual& operator/=(const TapedDual& b) { return *this = *this / b; }

  friend TapedDual operator+(const TapedDual& a, const TapedDual& b) {
    return linear({a.t_.v + b.t_.v, a.t_.d + b.t_.d}, a, 1.0, b.index_, 1.0);
  }
  friend TapedDual operator-(const TapedDual& a, const TapedDual& b) {
    return linear({a.t_.v - b.t_.v, a.t_.d - b.t_.d}, a, 1.0, b.index_, -1.0);
  }
  friend TapedDual operator+(const TapedDual& a) { return a; }
  friend TapedDual operator-(const TapedDual& a) { return linear({-a.t_.v, -a.t_.d}, a, -1.0, -1, 0.0); }
  friend TapedDual operator*(const TapedDual& a, double k) { return linear({a.t_.v * k, a.t_.d * k}, a, k, -1, 0.0); }
  friend TapedDual operator*(double k, const TapedDual& a) { return a * k; }
  friend TapedDual operator+(const TapedDual& a, double k) { return linear({a.t_.v + k, a.t_.d}, a, 1.0, -1, 0.0); }
  friend TapedDual operator+(double k, const TapedDual& a) { return a + k; }
  friend TapedDual operator-(const TapedDual& a, double k) { return a + (-k); }
  friend TapedDual operator-(double k, const TapedDual& a) { return -a + k; }
  friend TapedDual operator/(const TapedDual& a, double k) { return a * (1.0 / k); }
  /// (ab)' = a'b + ab'; the partials b and a carry their tangents.
  friend TapedDual operator*(const TapedDual& a, const TapedDual& b) {
    if (a.index_ < 0) return b * a.t_.v;  // a constant's tangent is zero
    if (b.index_ < 0) return a * b.t_.v;
    return chain2(a, b, a.t_.v * b.t_.v, b.t_.v, a.t_.v, 0.0, 0.0, 1.0);
  }
  friend TapedDual operator/(const TapedDual& a, const TapedDual& b) { return a * reciprocal(b); }
  friend TapedDual operator/(double k, const TapedDual& b) { return reciprocal(b) * k; }

  friend bool operator==(const TapedDual& a, const TapedDual& b) { return a.t_.v == b.t_.v; }
  friend bool operator!=(const TapedDual& a, const TapedDual& b) { return a.t_.v != b.t_.v; }
  friend bool operator<(const TapedDual& a, const TapedDual& b) { return a.t_.v < b.t_.v; }
  friend bool operator<=(const TapedDual& a, const TapedDual& b) { return a.t_.v <= b.t_.v; }
  friend bool operator>(const TapedDual& a, const TapedDual& b) { return a.t_.v > b.t_.v; }
  friend bool operator>=(const TapedDual& a, const TapedDual& b) { return a.t_.v >= b.t_.v; }

  friend TapedDual abs(const TapedDual& x) { return x.t_.v < 0 ? -x : x; }
  friend TapedDual abs2(const TapedDual& x) { return x * x; }
  friend TapedDual sqrt(const TapedDual& x) { return chain(x, elementary::sqrt(x.t_.v)); }
  friend TapedDual exp(const TapedDual& x) { return chain(x, elementary::exp(x.t_.v)); }
  friend TapedDual log(const TapedDual& x) { return chain(x, elementary::log(x.t_.v)); }
  friend TapedDual pow(const TapedDual& x, double p) { return chain(x, elementary::pow(x.t_.v, p)); }
  friend TapedDual sin(const TapedDual& x) { return chain(x, elementary::sin(x.t_.v)); }
  friend TapedDual cos(const TapedDual& x) { return chain(x, elementary::cos(x.t_.v)); }
  friend TapedDual tan(const TapedDual& x) { return chain(x, elementary::tan(x.t_.v)); }
  friend TapedDual asin(const TapedDual& x) { return chain(x, elementary::asin(x.t_.v)); }
  friend TapedDual acos(const TapedDual& x) { return chain(x, elementary::acos(x.t_.v)); }
  friend TapedDual atan(const TapedDual& x) { return chain(x, elementary::atan(x.t_.v)); }
  friend TapedDual sinh(const TapedDual& x) { return chain(x, elementary::sinh(x.t_.v)); }
  friend TapedDual cosh(const TapedDual& x) { return chain(x, elementary::cosh(x.t_.v)); }
  friend TapedDual tanh(const TapedDual& x) { return chain(x, elementary::tanh(x.t_.v)); }
  friend TapedDual atan2(const TapedDual& y, const TapedDual& x) {
    return chain2(y, x, elementary::atan2(y.t_.v, x.t_.v));
  }
  friend TapedDual min(const TapedDual& a, const TapedDual& b) { return b < a ? b : a; }
  friend TapedDual max(const TapedDual& a, const TapedDual& b) { return a < b ? b : a; }

 private:
  // k_a a + k_b b (b the node `b`, −1: none or a constant): constant partials.
  static TapedDual linear(const Tangent<N>& t, const TapedDual& a, double ka, int b, double kb) {
    TapedDual r;
    r.t_ = t;
    if (a.index_ >= 0 || b >= 0) r.index_ = Tape<N>::current().push({{a.index_, b}, -1, {ka, kb}});
    return r;
  }
  // φ(x) from φ(x₀), φ'(x₀), φ''(x₀): tangent φ'x', partial φ' with tangent φ''x'.
  static TapedDual chain(const TapedDual& x, double f0, double f1, double f2) {
    TapedDual r;
    r.t_.v = f0;
    r.t_.d = f1 * x.t_.d;
    if (x.index_ < 0) return r;
    Tape<N>& tape = Tape<N>::current();
    const int at = tape.push_partials({f1, f2 * x.t_.d}, {});
    r.index_ = tape.push({{x.index_, -1}, at, {0.0, 0.0}});
    return r;
  }
  static TapedDual reciprocal(const TapedDual& x) { return chain(x, elementary::reciprocal(x.t_.v)); }
  static TapedDual chain(const TapedDual& x, const elementary::Derivatives& d) { return chain(x, d.f0, d.f1, d.f2); }
  static TapedDual chain2(const TapedDual& a, const TapedDual& b, const elementary::Derivatives2& d) {
    return chain2(a, b, d.f0, d.fa, d.fb, d.faa, d.fbb, d.fab);
  }
  // φ(a, b) from φ and its first and second partial derivatives at (a₀, b₀): partial φ_a with
  // tangent φ_aa a' + φ_ab b', partial φ_b with tangent φ_ab a' + φ_bb b'.
  static TapedDual chain2(const TapedDual& a, const TapedDual& b, double f0, double fa, double fb, double faa,
                          double fbb, double fab) {
    TapedDual r;
    r.t_.v = f0;
    r.t_.d = fa * a.t_.d + fb * b.t_.d;
    if (a.index_ < 0 && b.index_ < 0) return r;
    Tape<N>& tape = Tape<N>::current();
    const int at = tape.push_partials({fa, faa * a.t_.d + fab * b.t_.d}, {fb, fab * a.t_.d + fbb * b.t_.d});
    r.index_ = tape.push({{a.index_, b.index_}, at, {0.0, 0.0}});
    return r;
  }

  Tangent<N> t_;
  int index_ = -1;
};

}  // namespace mintime

namespace Eigen {

/// Lets TapedDual be the scalar of Eigen matrices, as AutoDiffScalar is.
template <int N>
struct NumTraits<mintime::TapedDual<N>> : NumTraits<double> {
  using Real = mintime::TapedDual<N>;
  using NonInteger = mintime::TapedDual<N>;
  using Nested = mintime::TapedDual<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N,
    AddCost = 1 + N,
    MulCost = 3 * (1 + N)
  };
};

/// double ⊙ TapedDual and TapedDual ⊙ double in Eigen expressions.
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<mintime::TapedDual<N>, double, BinaryOp> {
  using ReturnType = mintime::TapedDual<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, mintime::TapedDual<N>, BinaryOp> {
  using ReturnType = mintime::TapedDual<N>;
};

}  // namespace Eigen
