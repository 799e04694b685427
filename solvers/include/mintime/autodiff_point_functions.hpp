#pragma once
// PointFunctions for a user's model, with derivatives by forward-mode automatic differentiation:
// first derivatives from one pass of Eigen's AutoDiff with nz directions, the weighted Hessian
// from second-order adjoints (taped_dual.hpp: one recorded pass, one reverse sweep). No finite
// differences.
//
// A model is a struct with
//   static constexpr int state_count, control_count;
//   template <class S> Eigen::Matrix<S, state_count, 1> dynamics(x, u) const;
// and optionally
//   static constexpr int path_count;
//   template <class S> Eigen::Matrix<S, path_count, 1> path(x, u) const;
//   template <class S> void dynamics_and_path(x, u, f&, c&) const;  // both at once, when they share work (no t, p)
//   template <class S> S running_cost(x, u) const;
// and the endpoint functions of autodiff_endpoint_functions.hpp (constraints ψ, a Mayer cost Φ),
// with x an Eigen::Matrix<S, state_count, 1> and u an Eigen::Matrix<S, control_count, 1>.
// Static parameters: a model that declares `static constexpr int parameter_count` (bounded by
// ProblemBounds::parameters) gives any of these functions a last argument p, an
// Eigen::Matrix<S, parameter_count, 1>: dynamics(x, u, p). Time: any of them may take the time t
// (an S) first: dynamics(t, x, u) or dynamics(t, x, u, p); t runs from 0 to tf. Each function
// takes the arguments it needs, independently of the others.
// S is double, Eigen::AutoDiffScalar or mintime::TapedDual (the endpoint functions: SecondOrderDual);
// the functions they provide are listed in second_order_dual.hpp and taped_dual.hpp. Call them unqualified after `using
// std::sin;` and the like
// (`using std::pow; pow(x(0), 3)`): argument-dependent lookup then finds the AD scalars' own,
// while `std::pow(x(0), 3)` names only the arithmetic types' overloads and does not compile.

#include <Eigen/Core>
#include <concepts>
#include <unsupported/Eigen/AutoDiff>
#include <utility>

#include "mintime/autodiff_endpoint_functions.hpp"
#include "mintime/problem.hpp"
#include "mintime/second_order_dual.hpp"
#include "mintime/taped_dual.hpp"

namespace mintime {

namespace detail {

template <class M>
constexpr int path_count_of() {
  if constexpr (requires { M::path_count; }) {
    return M::path_count;
  } else {
    return 0;
  }
}

/// The arguments a model's point function may take, in the order it may take them.
template <class M, class S>
struct PointArguments {
  S t;
  Eigen::Matrix<S, M::state_count, 1> x;
  Eigen::Matrix<S, M::control_count, 1> u;
  Eigen::Matrix<S, parameter_count_of<M>(), 1> p;
};

// The model's functions as generic lambdas, callable exactly when the model defines them for
// those arguments (the trailing return type makes a missing member a substitution failure).
template <class S, class M>
auto dynamics_of(const M& m) {
  return [&m](const auto&... a) -> decltype(m.template dynamics<S>(a...)) { return m.template dynamics<S>(a...); };
}
template <class S, class M>
auto path_of(const M& m) {
  return [&m](const auto&... a) -> decltype(m.template path<S>(a...)) { return m.template path<S>(a...); };
}
template <class S, class M>
auto running_cost_of(const M& m) {
  return
      [&m](const auto&... a) -> decltype(m.template running_cost<S>(a...)) { return m.template running_cost<S>(a...); };
}
template <class S, class M>
using DynamicsOf = decltype(dynamics_of<S>(std::declval<const M&>()));
template <class S, class M>
using PathOf = decltype(path_of<S>(std::declval<const M&>()));
template <class S, class M>
using RunningCostOf = decltype(running_cost_of<S>(std::declval<const M&>()));

/// True when F (one of the lambdas above) takes t first, with or without p.
template <class M, class S, class F>
constexpr bool takes_time = requires(const F& fn, const PointArguments<M, S>& a) {
  fn(a.t, a.x, a.u, a.p);
}
|| requires(const F& fn, const PointArguments<M, S>& a) { fn(a.t, a.x, a.u); };

/// True when F can be called with some of (t, x, u, p), as call_point calls it.
template <class M, class S, class F>
constexpr bool callable = takes_time<M, S, F> || requires(const F& fn, const PointArguments<M, S>& a) {
  fn(a.x, a.u, a.p);
}
|| requires(const F& fn, const PointArguments<M, S>& a) { fn(a.x, a.u); };

/// fn called with the arguments it takes: (t, x, u, p), (x, u, p), (t, x, u) or (x, u); p only
/// when the model has parameters.
template <class M, class S, class F>
decltype(auto) call_point(const F& fn, const PointArguments<M, S>& a) {
  constexpr bool parameters = parameter_count_of<M>() > 0;
  if constexpr (parameters && requires { fn(a.t, a.x, a.u, a.p); }) {
    return fn(a.t, a.x, a.u, a.p);
  } else if constexpr (parameters && requires { fn(a.x, a.u, a.p); }) {
    return fn(a.x, a.u, a.p);
  } else if constexpr (requires { fn(a.t, a.x, a.u); }) {
    return fn(a.t, a.x, a.u);
  } else {
    return fn(a.x, a.u);
  }
}

template <class M, class S>
constexpr bool has_path = callable<M, S, PathOf<S, M>>;

template <class M, class S>
constexpr bool has_cost = callable<M, S, RunningCostOf<S, M>>;

/// dynamics_and_path(x, u, f, c): for models without t or p only.
template <class M, class S>
constexpr bool has_combined = requires(const M& m, const PointArguments<M, S>& a,
                                       Eigen::Matrix<S, M::state_count, 1>& f,
                                       Eigen::Matrix<S, path_count_of<M>(), 1>& c) {
  m.template dynamics_and_path<S>(a.x, a.u, f, c);
};

/// True when any of the model's point functions takes t.
template <class M>
constexpr bool is_time_dependent =
    takes_time<M, double, DynamicsOf<double, M>> || takes_time<M, double, PathOf<double, M>> ||
    takes_time<M, double, RunningCostOf<double, M>>;

}  // namespace detail

/// What make_problem() needs of a model: state and control counts and dynamics taking (x, u),
/// or (t, x, u), with p last when it declares parameter_count.
template <class M>
concept DynamicsModel = requires {
  { M::state_count } -> std::convertible_to<int>;
  { M::control_count } -> std::convertible_to<int>;
}
&&detail::callable<M, double, detail::DynamicsOf<double, M>>;

/// The model's functions with exact derivatives, behind the PointFunctions interface.
template <DynamicsModel M>
class AutoDiffPointFunctions final : public PointFunctions {
 public:
  static constexpr int n = M::state_count;
  static constexpr int m = M::control_count;
  static constexpr int nc = detail::path_count_of<M>();
  static constexpr int np = detail::parameter_count_of<M>();
  static constexpr bool timed = detail::is_time_dependent<M>;
  static constexpr int nz = n + m + np + (timed ? 1 : 0);  // z = (x, u, p, t)

  explicit AutoDiffPointFunctions(M model) : model_(std::move(model)) {}

  int state_count() const override { return n; }
  int control_count() const override { return m; }
  int path_count() const override { return nc; }
  bool has_running_cost() const override { return detail::has_cost<M, double>; }
  int parameter_count() const override { return np; }
  bool time_dependent() const override { return timed; }

  void values(const double* z, double* f, double* c, double* cost) const override {
    const Eigen::Map<const Eigen::Matrix<double, nz, 1>> zz(z);
    const auto out = evaluate<double>(zz);
    for (int i = 0; i < n; ++i) f[i] = out.f(i);
    for (int i = 0; i < nc; ++i) c[i] = out.c(i);
    *cost = out.cost;
  }

  void first_derivatives(const double* z, double* f, double* jf, double* c, double* jc,
                         double* cost, double* gcost) const override {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, nz, 1>>;
    Eigen::Matrix<AD, nz, 1> zz;
    for (int i = 0; i < nz; ++i) zz(i) = AD(z[i], nz, i);
    const auto out = evaluate<AD>(zz);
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

  // Second-order adjoints (taped_dual.hpp): one recorded first-order pass and one reverse sweep of
  // the weighted sum's adjoints.
  void weighted_hessian(const double* z, const double* wf, const double* wc, double wcost,
                        double* hessian, double* jf, double* gcost) const override {
    using Dual = TapedDual<nz>;
    Tape<nz>& tape = Tape<nz>::current();
    tape.clear();
    Eigen::Matrix<Dual, nz, 1> zz;
    for (int i = 0; i < nz; ++i) zz(i) = Dual::variable(z[i], i);
    const auto out = evaluate<Dual>(zz);
    tape.begin_sweep();
    tape.seed(out.cost, wcost);
    for (int i = 0; i < n; ++i) tape.seed(out.f(i), wf[i]);
    for (int i = 0; i < nc; ++i) tape.seed(out.c(i), wc[i]);
    tape.sweep();
    int k = 0;  // the lower triangle row by row, as PointFunctions wants
    for (int r = 0; r < nz; ++r)
      for (int c = 0; c <= r; ++c) hessian[k++] = tape.hessian(r, c);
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
  Outputs<S> evaluate(const Eigen::Matrix<S, nz, 1>& z) const {
    detail::PointArguments<M, S> a;
    a.x = z.template head<n>();
    a.u = z.template segment<m>(n);
    if constexpr (np > 0) a.p = z.template segment<np>(n + m);
    if constexpr (timed) {
      a.t = z(nz - 1);
    } else {
      a.t = S(0.0);
    }
    Outputs<S> out;
    if constexpr (nc > 0 && detail::has_combined<M, S>) {
      model_.template dynamics_and_path<S>(a.x, a.u, out.f, out.c);  // one pass where they share work
    } else {
      out.f = detail::call_point<M, S>(detail::dynamics_of<S>(model_), a);
      if constexpr (nc > 0) out.c = detail::call_point<M, S>(detail::path_of<S>(model_), a);
    }
    if constexpr (detail::has_cost<M, S>) {
      out.cost = detail::call_point<M, S>(detail::running_cost_of<S>(model_), a);
    } else {
      out.cost = S(0.0);
    }
    return out;
  }

  M model_;
};

/// Wraps a model, its bounds and where to start into a Problem with exact derivatives (its
/// endpoint functions too, when it defines endpoint constraints or a Mayer cost:
/// autodiff_endpoint_functions.hpp).
template <DynamicsModel M>
Problem make_problem(std::string name, M model, ProblemBounds bounds, InitialGuess initial_guess = {}) {
  Problem p{std::move(name),
            std::make_shared<AutoDiffPointFunctions<M>>(model),
            std::move(bounds),
            std::move(initial_guess),
            {},
            false,
            {}};
  if constexpr (detail::has_endpoint_functions<M>) p.endpoints = std::make_shared<AutoDiffEndpointFunctions<M>>(model);
  return p;
}

}  // namespace mintime
