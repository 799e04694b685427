#pragma once
// An experiment toward a cheaper per-point Hessian (issue 17; docs/solvers.md, "Performance"):
// second-order adjoints, "reverse over forward" (Griewank and Walther, "Evaluating Derivatives",
// 2nd ed., 2008, ch. 5). The model runs once in a first-order dual over the N variables (value
// and N tangents), recording each operation's partials, themselves duals, on a tape; one reverse
// sweep of the adjoints of s = Σ w_i f_i, each a dual too, leaves at variable i the adjoint
// ∂s/∂z_i and its tangents ∂²s/∂z_i∂z_j: the whole weighted Hessian in O(N) passes' work instead
// of SecondOrderDual's O(N²). Only what the arm's dynamics use (+, −, ×, ÷, sin, cos); not shipped.

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace mintime::experiment {

/// A value and its N directional derivatives.
template <int N>
struct Tangent {
  double v = 0.0;
  Eigen::Matrix<double, N, 1> d = Eigen::Matrix<double, N, 1>::Zero();
};

/// The recorded operations of one evaluation: per node up to two inputs and their partials,
/// constants (sums, scalings) in the node, duals in `partials` (two per general node).
template <int N>
struct Tape {
  struct Node {
    int in[2];
    int partials;  ///< −1: the constants c; else the index of this node's two duals
    double c[2];
  };
  std::vector<Node> nodes;
  std::vector<Tangent<N>> partials;
  std::vector<Tangent<N>> adjoints;
  /// Empties the tape for the next evaluation, keeping its memory.
  void clear() {
    nodes.clear();
    partials.clear();
  }
};

/// This thread's tape (reused: no allocation once it has grown).
template <int N>
Tape<N>& tape() {
  thread_local Tape<N> t;
  return t;
}

/// A scalar whose operations are recorded on this thread's tape.
template <int N>
class Recorded {
 public:
  Recorded(double value = 0.0) { t_.v = value; }  // a constant: no node
  /// Variable i, node i: call for i = 0 … N − 1 first, on a cleared tape.
  static Recorded variable(double value, int i) {
    Recorded r(value);
    r.t_.d(i) = 1.0;
    r.index_ = static_cast<int>(tape<N>().nodes.size());
    tape<N>().nodes.push_back({{-1, -1}, -1, {0.0, 0.0}});
    return r;
  }
  [[nodiscard]] double value() const { return t_.v; }
  [[nodiscard]] const Tangent<N>& tangent() const { return t_; }
  [[nodiscard]] int index() const { return index_; }

  // a ± b, a · k: partials are constants.
  static Recorded linear(const Tangent<N>& t, const Recorded& a, double ca, const Recorded* b, double cb) {
    Recorded r;
    r.t_ = t;
    const bool any = a.index_ >= 0 || (b && b->index_ >= 0);
    if (!any) return r;
    r.index_ = push({{a.index_, b ? b->index_ : -1}, -1, {ca, cb}});
    return r;
  }
  // A general operation: partials are duals.
  static Recorded general(const Tangent<N>& t, const Recorded& a, const Tangent<N>& pa, const Recorded* b,
                          const Tangent<N>* pb) {
    Recorded r;
    r.t_ = t;
    const bool any = a.index_ >= 0 || (b && b->index_ >= 0);
    if (!any) return r;
    Tape<N>& recorded = tape<N>();
    const int at = static_cast<int>(recorded.partials.size());
    recorded.partials.push_back(pa);
    if (b)
      recorded.partials.push_back(*pb);
    else
      recorded.partials.emplace_back();
    r.index_ = push({{a.index_, b ? b->index_ : -1}, at, {0.0, 0.0}});
    return r;
  }

  friend Recorded operator+(const Recorded& a, const Recorded& b) {
    return linear({a.t_.v + b.t_.v, a.t_.d + b.t_.d}, a, 1.0, &b, 1.0);
  }
  friend Recorded operator-(const Recorded& a, const Recorded& b) {
    return linear({a.t_.v - b.t_.v, a.t_.d - b.t_.d}, a, 1.0, &b, -1.0);
  }
  friend Recorded operator-(const Recorded& a) { return linear({-a.t_.v, -a.t_.d}, a, -1.0, nullptr, 0.0); }
  friend Recorded operator+(const Recorded& a) { return a; }
  friend Recorded operator*(const Recorded& a, double k) {
    return linear({a.t_.v * k, a.t_.d * k}, a, k, nullptr, 0.0);
  }
  friend Recorded operator*(double k, const Recorded& a) { return a * k; }
  friend Recorded operator+(const Recorded& a, double k) { return linear({a.t_.v + k, a.t_.d}, a, 1.0, nullptr, 0.0); }
  friend Recorded operator+(double k, const Recorded& a) { return a + k; }
  friend Recorded operator-(const Recorded& a, double k) { return a + (-k); }
  friend Recorded operator-(double k, const Recorded& a) { return -a + k; }
  friend Recorded operator/(const Recorded& a, double k) { return a * (1.0 / k); }
  friend Recorded operator*(const Recorded& a, const Recorded& b) {
    if (a.index_ < 0) return b * a.t_.v;  // a constant's tangent is zero
    if (b.index_ < 0) return a * b.t_.v;
    const Tangent<N> t{a.t_.v * b.t_.v, a.t_.v * b.t_.d + a.t_.d * b.t_.v};
    return general(t, a, b.t_, &b, &a.t_);
  }
  friend Recorded operator/(const Recorded& a, const Recorded& b) { return a * reciprocal(b); }
  friend Recorded operator/(double k, const Recorded& b) { return reciprocal(b) * k; }
  friend Recorded sin(const Recorded& a) {
    const double s = std::sin(a.t_.v), c = std::cos(a.t_.v);
    return general({s, c * a.t_.d}, a, {c, -s * a.t_.d}, nullptr, nullptr);
  }
  friend Recorded cos(const Recorded& a) {
    const double s = std::sin(a.t_.v), c = std::cos(a.t_.v);
    return general({c, -s * a.t_.d}, a, {-s, -c * a.t_.d}, nullptr, nullptr);
  }
  friend Recorded reciprocal(const Recorded& a) {
    const double r = 1.0 / a.t_.v;
    // d(1/a) = −a'/a²; the partial −1/a² has tangent 2a'/a³.
    return general({r, -r * r * a.t_.d}, a, {-r * r, 2.0 * r * r * r * a.t_.d}, nullptr, nullptr);
  }
  Recorded& operator+=(const Recorded& b) { return *this = *this + b; }
  Recorded& operator-=(const Recorded& b) { return *this = *this - b; }
  Recorded& operator*=(const Recorded& b) { return *this = *this * b; }
  Recorded& operator/=(const Recorded& b) { return *this = *this / b; }

 private:
  static int push(const typename Tape<N>::Node& node) {
    tape<N>().nodes.push_back(node);
    return static_cast<int>(tape<N>().nodes.size()) - 1;
  }
  Tangent<N> t_;
  int index_ = -1;
};

/// The reverse sweep from adjoints w of the recorded `outputs`: ∇s into gradient (N) and ∇²s
/// into hessian (the lower triangle row by row).
template <int N, int M>
void second_order_adjoints(const Eigen::Matrix<Recorded<N>, M, 1>& outputs, const double* w, double* gradient,
                           double* hessian) {
  Tape<N>& t = tape<N>();
  t.adjoints.assign(t.nodes.size(), Tangent<N>{});
  for (int i = 0; i < M; ++i)
    if (outputs(i).index() >= 0) t.adjoints[static_cast<std::size_t>(outputs(i).index())].v += w[i];
  for (std::size_t k = t.nodes.size(); k-- > N;) {
    const auto& node = t.nodes[k];
    const Tangent<N>& a = t.adjoints[k];
    for (int j = 0; j < 2; ++j) {
      if (node.in[j] < 0) continue;
      Tangent<N>& target = t.adjoints[static_cast<std::size_t>(node.in[j])];
      if (node.partials < 0) {
        target.v += node.c[j] * a.v;
        target.d += node.c[j] * a.d;
      } else {
        const Tangent<N>& p = t.partials[static_cast<std::size_t>(node.partials + j)];
        target.v += a.v * p.v;
        target.d += a.v * p.d + p.v * a.d;
      }
    }
  }
  for (int r = 0; r < N; ++r) {
    gradient[r] = t.adjoints[static_cast<std::size_t>(r)].v;
    for (int c = 0; c <= r; ++c) hessian[r * (r + 1) / 2 + c] = t.adjoints[static_cast<std::size_t>(r)].d(c);
  }
}

}  // namespace mintime::experiment

namespace Eigen {
/// Lets Recorded be the scalar of Eigen matrices.
template <int N>
struct NumTraits<mintime::experiment::Recorded<N>> : NumTraits<double> {
  using Real = mintime::experiment::Recorded<N>;
  using NonInteger = mintime::experiment::Recorded<N>;
  using Nested = mintime::experiment::Recorded<N>;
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
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<mintime::experiment::Recorded<N>, double, BinaryOp> {
  using ReturnType = mintime::experiment::Recorded<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, mintime::experiment::Recorded<N>, BinaryOp> {
  using ReturnType = mintime::experiment::Recorded<N>;
};
}  // namespace Eigen
