#pragma once
// Second-order adjoints, "reverse over forward" (Griewank and Walther, "Evaluating Derivatives",
// 2nd ed., 2008, ch. 5): a function of N variables runs once in TapedDual<N>, a first-order dual
// (value and N tangents) whose every operation that mixes recorded values or is nonlinear records
// its partials, themselves duals, on this thread's tape; one reverse sweep of the adjoints of
// s = Σ wᵢ yᵢ over the tape, each adjoint a dual too, leaves at variable i both ∂s/∂zᵢ and
// ∂²s/∂zᵢ∂z_j. It gives the weighted Hessian of the collocation points in O(N) passes' work where
// SecondOrderDual needs O(N²) (docs/solvers.md, "Performance", "Derivatives").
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

template <int N>
class TapedDual;

/// The operations of one evaluation, in order: variables first, then per operation its inputs
/// and partials, a sum's coefficients in the node, a nonlinear operation's dual partials in
/// `partials`.
template <int N>
class Tape {
 public:
  struct Node {
    int in[2];
    int partials;  ///< −1: a sum with coefficients c; else the index of its dual partials (one per input)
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
  /// Records a one-input operation's dual partial (the sweep reads one for a node whose second
  /// input is none); its index.
  int push_partial(const Tangent<N>& a) {
    partials_.push_back(a);
    return static_cast<int>(partials_.size()) - 1;
  }
  /// Records a general operation's two dual partials; the index of the first.
  int push_partials(const Tangent<N>& a, const Tangent<N>& b) {
    partials_.push_back(a);
    partials_.push_back(b);
    return static_cast<int>(partials_.size()) - 2;
  }

  /// Starts the reverse sweep: every adjoint zero.
  void begin_sweep() { adjoints_.assign(nodes_.size(), Tangent<N>{}); }
  /// Adds w ∂y/∂(y's node) to the adjoint of the node `y` is recorded at (none for a constant).
  void seed(const TapedDual<N>& y, double w);
  /// The sweep; then ∂s/∂z_i is gradient(i) and ∂²s/∂z_i∂z_j is hessian(i, j), for the N variables.
  /// Every recorded operation's first input is a node; its second may be none (−1).
  void sweep() {
    Tangent<N>* adjoint = adjoints_.data();
    const Node* nodes = nodes_.data();
    const Tangent<N>* partials = partials_.data();
    for (int k = static_cast<int>(nodes_.size()) - 1; k >= N; --k) {
      const Node& node = nodes[k];
      const Tangent<N> a = adjoint[k];  // a copy: the targets come before k
      if (node.partials < 0) {
        for (int j = 0; j < 2 && node.in[j] >= 0; ++j) {
          Tangent<N>& target = adjoint[node.in[j]];
          target.v += node.c[j] * a.v;
          target.d += node.c[j] * a.d;
        }
      } else {
        const Tangent<N>* p = partials + node.partials;
        for (int j = 0; j < 2 && node.in[j] >= 0; ++j) {
          Tangent<N>& target = adjoint[node.in[j]];
          target.v += a.v * p[j].v;
          target.d += a.v * p[j].d + p[j].v * a.d;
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

/// A scalar whose operations are recorded on this thread's Tape<N>: value and N tangents, the
/// index of a node (−1 for a constant, which is not recorded) and the scale s with dy = s d(node).
/// Sums with constants and products with them change the value, the tangents and s, and record
/// nothing: y + k and k y have the node of y (the same partials up to s), which keeps the tape to
/// the operations that mix variables or are nonlinear (docs/solvers.md, "Performance", "Derivatives").
template <int N>
class TapedDual {
 public:
  /// A constant.
  TapedDual(double value = 0.0) { t_.v = value; }
  /// Variable i, node i: make variables 0 … N − 1 first, in order, on a cleared tape.
  static TapedDual variable(double value, int i) {
    TapedDual r(value);
    r.t_.d(i) = 1.0;
    r.tape_ = &Tape<N>::current();
    r.index_ = r.tape_->push({{-1, -1}, -1, {0.0, 0.0}});
    return r;
  }
  /// The value.
  [[nodiscard]] double value() const { return t_.v; }
  /// ∂/∂z (from the forward pass).
  [[nodiscard]] const Eigen::Matrix<double, N, 1>& gradient() const { return t_.d; }
  /// The node, −1 for a constant.
  [[nodiscard]] int index() const { return index_; }
  /// s in dy = s d(node): what a seed of y's adjoint is multiplied by.
  [[nodiscard]] double scale() const { return scale_; }

  TapedDual& operator+=(const TapedDual& b) { return *this = *this + b; }
  TapedDual& operator-=(const TapedDual& b) { return *this = *this - b; }
  TapedDual& operator*=(const TapedDual& b) { return *this = *this * b; }
  TapedDual& operator/=(const TapedDual& b) { return *this = *this / b; }

  friend TapedDual operator+(const TapedDual& a, const TapedDual& b) { return sum(a, b, 1.0); }
  friend TapedDual operator-(const TapedDual& a, const TapedDual& b) { return sum(a, b, -1.0); }
  friend TapedDual operator+(const TapedDual& a) { return a; }
  friend TapedDual operator-(const TapedDual& a) { return a * -1.0; }
  friend TapedDual operator*(const TapedDual& a, double k) {
    TapedDual r = a;
    r.t_.v *= k;
    r.t_.d *= k;
    r.scale_ *= k;
    return r;
  }
  friend TapedDual operator*(double k, const TapedDual& a) { return a * k; }
  friend TapedDual operator+(const TapedDual& a, double k) {
    TapedDual r = a;
    r.t_.v += k;
    return r;
  }
  friend TapedDual operator+(double k, const TapedDual& a) { return a + k; }
  friend TapedDual operator-(const TapedDual& a, double k) { return a + (-k); }
  friend TapedDual operator-(double k, const TapedDual& a) { return -a + k; }
  friend TapedDual operator/(const TapedDual& a, double k) {
    TapedDual r = a;
    r.t_.v /= k;
    r.t_.d /= k;
    r.scale_ /= k;
    return r;
  }
  /// (ab)' = a'b + ab'; the partials b and a carry their tangents.
  friend TapedDual operator*(const TapedDual& a, const TapedDual& b) {
    if (a.index_ < 0) return b * a.t_.v;  // a constant's tangent is zero
    if (b.index_ < 0) return a * b.t_.v;
    TapedDual r;
    r.t_.v = a.t_.v * b.t_.v;
    r.t_.d = b.t_.v * a.t_.d + a.t_.v * b.t_.d;
    Tape<N>& tape = *a.tape_;
    r.tape_ = a.tape_;
    const int at = tape.push_partials({b.t_.v * a.scale_, a.scale_ * b.t_.d}, {a.t_.v * b.scale_, b.scale_ * a.t_.d});
    r.index_ = tape.push({{a.index_, b.index_}, at, {0.0, 0.0}});
    return r;
  }
  /// One node for a/b (not a · (1/b)); by a constant b, none.
  friend TapedDual operator/(const TapedDual& a, const TapedDual& b) {
    if (b.index_ < 0) return a / b.t_.v;
    return chain2(a, b, elementary::quotient(a.t_.v, b.t_.v));
  }
  friend TapedDual operator/(double k, const TapedDual& b) { return TapedDual(k) / b; }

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
  // a ± b: a node when both are recorded, else the recorded one's node (a constant's part is
  // only the value).
  static TapedDual sum(const TapedDual& a, const TapedDual& b, double sign) {
    TapedDual r;
    r.t_.v = a.t_.v + sign * b.t_.v;
    r.t_.d = a.t_.d + sign * b.t_.d;
    if (a.index_ >= 0 && b.index_ >= 0) {
      r.tape_ = a.tape_;
      r.index_ = r.tape_->push({{a.index_, b.index_}, -1, {a.scale_, sign * b.scale_}});
    } else if (a.index_ >= 0) {
      r.tape_ = a.tape_;
      r.index_ = a.index_;
      r.scale_ = a.scale_;
    } else if (b.index_ >= 0) {
      r.tape_ = b.tape_;
      r.index_ = b.index_;
      r.scale_ = sign * b.scale_;
    }
    return r;
  }
  // φ(x) from φ(x₀), φ'(x₀), φ''(x₀): tangent φ'x', partial φ' s with tangent φ''x' s (s: x's scale).
  static TapedDual chain(const TapedDual& x, double f0, double f1, double f2) {
    TapedDual r;
    r.t_.v = f0;
    r.t_.d = f1 * x.t_.d;
    if (x.index_ < 0) return r;
    Tape<N>& tape = *x.tape_;
    r.tape_ = x.tape_;
    const int at = tape.push_partial({f1 * x.scale_, (f2 * x.scale_) * x.t_.d});
    r.index_ = tape.push({{x.index_, -1}, at, {0.0, 0.0}});
    return r;
  }
  static TapedDual chain(const TapedDual& x, const elementary::Derivatives& d) { return chain(x, d.f0, d.f1, d.f2); }
  static TapedDual chain2(const TapedDual& a, const TapedDual& b, const elementary::Derivatives2& d) {
    return chain2(a, b, d.f0, d.fa, d.fb, d.faa, d.fbb, d.fab);
  }
  // φ(a, b) from φ and its first and second partial derivatives at (a₀, b₀): partial φ_a s_a with
  // tangent (φ_aa a' + φ_ab b') s_a, partial φ_b s_b with tangent (φ_ab a' + φ_bb b') s_b; with one
  // of them a constant, φ of the other alone.
  static TapedDual chain2(const TapedDual& a, const TapedDual& b, double f0, double fa, double fb, double faa,
                          double fbb, double fab) {
    if (b.index_ < 0) return chain(a, f0, fa, faa);
    if (a.index_ < 0) return chain(b, f0, fb, fbb);
    TapedDual r;
    r.t_.v = f0;
    r.t_.d = fa * a.t_.d + fb * b.t_.d;
    Tape<N>& tape = *a.tape_;
    r.tape_ = a.tape_;
    const int at = tape.push_partials({fa * a.scale_, a.scale_ * (faa * a.t_.d + fab * b.t_.d)},
                                      {fb * b.scale_, b.scale_ * (fab * a.t_.d + fbb * b.t_.d)});
    r.index_ = tape.push({{a.index_, b.index_}, at, {0.0, 0.0}});
    return r;
  }

  Tangent<N> t_;
  int index_ = -1;
  double scale_ = 1.0;
  Tape<N>* tape_ = nullptr;  ///< the tape of the node, set with index_ ≥ 0 (thread-local storage looked up once)
};

template <int N>
void Tape<N>::seed(const TapedDual<N>& y, double w) {
  if (y.index() >= 0) adjoints_[static_cast<std::size_t>(y.index())].v += w * y.scale();
}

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
