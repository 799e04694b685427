#pragma once
// PointFunctions for a user's model, with derivatives by forward-mode automatic differentiation:
// first derivatives from one pass of Eigen's AutoDiff with nz directions, the weighted Hessian
// from one pass of SecondOrderDual (value, gradient and Hessian together). No finite differences.
//
// A model is a struct with
//   static constexpr int state_count, control_count;
//   template <class S> Eigen::Matrix<S, state_count, 1> dynamics(x, u) const;
// and optionally
//   static constexpr int path_count;
//   template <class S> Eigen::Matrix<S, path_count, 1> path(x, u) const;
//   template <class S> void dynamics_and_path(x, u, f&, c&) const;  // both at once, when they share work
//   template <class S> S running_cost(x, u) const;
// and the endpoint functions of autodiff_endpoint_functions.hpp (constraints ψ, a Mayer cost Φ),
// with x an Eigen::Matrix<S, state_count, 1> and u an Eigen::Matrix<S, control_count, 1>. S is
// double, Eigen::AutoDiffScalar or mintime::SecondOrderDual; the functions both provide are
// listed in second_order_dual.hpp. Call them unqualified after `using std::sin;` and the like
// (`using std::pow; pow(x(0), 3)`): argument-dependent lookup then finds the AD scalars' own,
// while `std::pow(x(0), 3)` names only the arithmetic types' overloads and does not compile.

#include <Eigen/Core>
#include <concepts>
#include <unsupported/Eigen/AutoDiff>
#include <utility>

#include "mintime/autodiff_endpoint_functions.hpp"
#include "mintime/problem.hpp"
#include "mintime/second_order_dual.hpp"

namespace mintime {

/// What make_problem() needs of a model.
template <class M>
concept DynamicsModel = requires(const M& model, const Eigen::Matrix<double, M::state_count, 1>& x,
                                 const Eigen::Matrix<double, M::control_count, 1>& u) {
  { model.template dynamics<double>(x, u) } -> std::convertible_to<Eigen::Matrix<double, M::state_count, 1>>;
};

namespace detail {

template <class M>
constexpr int path_count_of() {
  if constexpr (requires { M::path_count; }) {
    return M::path_count;
  } else {
    return 0;
  }
}

template <class M, class S>
constexpr bool has_path = requires(const M& m, const Eigen::Matrix<S, M::state_count, 1>& x,
                                   const Eigen::Matrix<S, M::control_count, 1>& u) {
  m.template path<S>(x, u);
};

template <class M, class S>
constexpr bool has_combined = requires(const M& m, const Eigen::Matrix<S, M::state_count, 1>& x,
                                       const Eigen::Matrix<S, M::control_count, 1>& u,
                                       Eigen::Matrix<S, M::state_count, 1>& f,
                                       Eigen::Matrix<S, path_count_of<M>(), 1>& c) {
  m.template dynamics_and_path<S>(x, u, f, c);
};

template <class M, class S>
constexpr bool has_cost = requires(const M& m, const Eigen::Matrix<S, M::state_count, 1>& x,
                                   const Eigen::Matrix<S, M::control_count, 1>& u) {
  m.template running_cost<S>(x, u);
};

}  // namespace detail

/// The model's functions with exact derivatives, behind the PointFunctions interface.
template <DynamicsModel M>
class AutoDiffPointFunctions final : public PointFunctions {
 public:
  static constexpr int n = M::state_count;
  static constexpr int m = M::control_count;
  static constexpr int nc = detail::path_count_of<M>();
  static constexpr int nz = n + m;

  explicit AutoDiffPointFunctions(M model) : model_(std::move(model)) {}

  int state_count() const override { return n; }
  int control_count() const override { return m; }
  int path_count() const override { return nc; }
  bool has_running_cost() const override { return detail::has_cost<M, double>; }

  void values(const double* z, double* f, double* c, double* cost) const override {
    const Eigen::Map<const Eigen::Matrix<double, nz, 1>> zz(z);
    const auto out = evaluate<double>(zz.template head<n>(), zz.template tail<m>());
    for (int i = 0; i < n; ++i) f[i] = out.f(i);
    for (int i = 0; i < nc; ++i) c[i] = out.c(i);
    *cost = out.cost;
  }

  void first_derivatives(const double* z, double* f, double* jf, double* c, double* jc,
                         double* cost, double* gcost) const override {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, nz, 1>>;
    Eigen::Matrix<AD, nz, 1> zz;
    for (int i = 0; i < nz; ++i) zz(i) = AD(z[i], nz, i);
    const auto out = evaluate<AD>(zz.template head<n>(), zz.template tail<m>());
    for (int i = 0; i < n; ++i) {
      f[i] = out.f(i).value();
      for (int j = 0; j < nz; ++j) jf[i * nz + j] = detail::derivative(out.f(i), j);
    }
    for (int i = 0; i < nc; ++i) {
      c[i] = out.c(i).value();
      for (int j = 0; j < nz; ++j) jc[i * nz + j] = detail::derivative(out.c(i), j);
    }
    *cost = out.cost.value();
    for (int j = 0; j < nz; ++j) gcost[j] = detail::derivative(out.cost, j);
  }

  void weighted_hessian(const double* z, const double* wf, const double* wc, double wcost,
                        double* hessian, double* jf, double* gcost) const override {
    using Dual = SecondOrderDual<nz>;
    Eigen::Matrix<Dual, nz, 1> zz;
    for (int i = 0; i < nz; ++i) zz(i) = Dual::variable(z[i], i);
    const auto out = evaluate<Dual>(zz.template head<n>(), zz.template tail<m>());
    Dual sum = out.cost * wcost;
    for (int i = 0; i < n; ++i) sum += out.f(i) * wf[i];
    for (int i = 0; i < nc; ++i) sum += out.c(i) * wc[i];
    const auto& packed = sum.packed_hessian();  // the lower triangle row by row, as PointFunctions wants
    for (int k = 0; k < Dual::packed_size; ++k) hessian[k] = packed(k);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < nz; ++j) jf[i * nz + j] = out.f(i).gradient()(j);
    for (int j = 0; j < nz; ++j) gcost[j] = out.cost.gradient()(j);
  }

 private:
  template <class S>
  struct Outputs {
    Eigen::Matrix<S, n, 1> f;
    Eigen::Matrix<S, nc, 1> c;
    S cost;
  };

  template <class S>
  Outputs<S> evaluate(const Eigen::Matrix<S, n, 1>& x, const Eigen::Matrix<S, m, 1>& u) const {
    Outputs<S> out;
    if constexpr (nc > 0 && detail::has_combined<M, S>) {
      model_.template dynamics_and_path<S>(x, u, out.f, out.c);  // one pass where they share work
    } else {
      out.f = model_.template dynamics<S>(x, u);
      if constexpr (nc > 0) out.c = model_.template path<S>(x, u);
    }
    if constexpr (detail::has_cost<M, S>) {
      out.cost = model_.template running_cost<S>(x, u);
    } else {
      out.cost = S(0.0);
    }
    return out;
  }

  M model_;
};

/// Wraps a model and its bounds into a Problem with exact derivatives (its endpoint functions
/// too, when it defines endpoint constraints or a Mayer cost: autodiff_endpoint_functions.hpp).
template <DynamicsModel M>
Problem make_problem(std::string name, M model, ProblemBounds bounds) {
  Problem p{std::move(name), std::make_shared<AutoDiffPointFunctions<M>>(model), std::move(bounds), {}, false, {}};
  if constexpr (detail::has_endpoint_functions<M>) p.endpoints = std::make_shared<AutoDiffEndpointFunctions<M>>(model);
  return p;
}

}  // namespace mintime
