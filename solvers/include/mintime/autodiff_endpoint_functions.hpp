#pragma once
// EndpointFunctions for a user's model, by automatic differentiation as for its dynamics
// (autodiff_point_functions.hpp): first derivatives by Eigen's AutoDiff, the weighted Hessian by
// SecondOrderDual. A model opts in with either or both of
//   static constexpr int endpoint_count;
//   template <class S> Eigen::Matrix<S, endpoint_count, 1> endpoint(x0, xf, tf) const;  // ψ
//   template <class S> S mayer_cost(x0, xf, tf) const;                                 // Φ
// with x0, xf an Eigen::Matrix<S, state_count, 1> and tf an S; ProblemBounds::endpoint bounds ψ.
// A model with static parameters (parameter_count) may give either a last argument p, an
// Eigen::Matrix<S, parameter_count, 1>: endpoint(x0, xf, tf, p).

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <utility>

#include "mintime/endpoint_functions.hpp"
#include "mintime/second_order_dual.hpp"

namespace mintime {

namespace detail {

template <class M>
constexpr int endpoint_count_of() {
  if constexpr (requires { M::endpoint_count; }) {
    return M::endpoint_count;
  } else {
    return 0;
  }
}

/// The model's static parameter count, 0 unless it declares parameter_count.
template <class M>
constexpr int parameter_count_of() {
  if constexpr (requires { M::parameter_count; }) {
    return M::parameter_count;
  } else {
    return 0;
  }
}

template <class M, class S>
constexpr bool has_mayer = requires(const M& m, const Eigen::Matrix<S, M::state_count, 1>& x, const S& t) {
  m.template mayer_cost<S>(x, x, t);
}
|| (parameter_count_of<M>() > 0 &&
    requires(const M& m, const Eigen::Matrix<S, M::state_count, 1>& x, const S& t,
             const Eigen::Matrix<S, parameter_count_of<M>(), 1>& p) { m.template mayer_cost<S>(x, x, t, p); });

/// ∂y/∂z_j of an Eigen AutoDiff result; a constant (an output that does not depend on the
/// variables) has an empty derivative vector, so 0. For the point and the endpoint functions.
template <class AD>
double derivative(const AD& y, int j) {
  return y.derivatives().size() == 0 ? 0.0 : y.derivatives()(j);
}

/// True when the model defines endpoint constraints or a Mayer cost.
template <class M>
constexpr bool has_endpoint_functions = endpoint_count_of<M>() > 0 || has_mayer<M, double>;

/// The model's ψ, called with p when it takes it.
template <class S, class M, class X, class P>
auto call_endpoint(const M& model, const X& x0, const X& xf, const S& tf, const P& p) {
  if constexpr (requires { model.template endpoint<S>(x0, xf, tf, p); }) {
    return model.template endpoint<S>(x0, xf, tf, p);
  } else {
    return model.template endpoint<S>(x0, xf, tf);
  }
}

/// The model's Φ, called with p when it takes it; 0 without one.
template <class S, class M, class X, class P>
S call_mayer(const M& model, const X& x0, const X& xf, const S& tf, const P& p) {
  if constexpr (requires { model.template mayer_cost<S>(x0, xf, tf, p); }) {
    return model.template mayer_cost<S>(x0, xf, tf, p);
  } else if constexpr (has_mayer<M, S>) {
    return model.template mayer_cost<S>(x0, xf, tf);
  } else {
    return S(0.0);
  }
}

}  // namespace detail

/// The model's ψ and Φ with exact derivatives, behind the EndpointFunctions interface.
template <class M>
class AutoDiffEndpointFunctions final : public EndpointFunctions {
 public:
  static constexpr int n = M::state_count;
  static constexpr int k = detail::endpoint_count_of<M>();
  static constexpr int np = detail::parameter_count_of<M>();
  static constexpr int ne = 2 * n + np + 1;  // e = (x0, xf, p, tf)

  explicit AutoDiffEndpointFunctions(M model) : model_(std::move(model)) {}

  int state_count() const override { return n; }
  int parameter_count() const override { return np; }
  int constraint_count() const override { return k; }
  bool has_mayer_cost() const override { return detail::has_mayer<M, double>; }

  void values(const double* e, double* psi, double* phi) const override {
    Eigen::Matrix<double, ne, 1> ee;
    for (int i = 0; i < ne; ++i) ee(i) = e[i];
    const auto out = evaluate<double>(ee);
    for (int i = 0; i < k; ++i) psi[i] = out.psi(i);
    *phi = out.phi;
  }

  void first_derivatives(const double* e, double* psi, double* jpsi, double* phi, double* gphi) const override {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, ne, 1>>;
    Eigen::Matrix<AD, ne, 1> ee;
    for (int i = 0; i < ne; ++i) ee(i) = AD(e[i], ne, i);
    const auto out = evaluate<AD>(ee);
    for (int i = 0; i < k; ++i) {
      psi[i] = out.psi(i).value();
      for (int j = 0; j < ne; ++j) jpsi[i * ne + j] = detail::derivative(out.psi(i), j);
    }
    *phi = out.phi.value();
    for (int j = 0; j < ne; ++j) gphi[j] = detail::derivative(out.phi, j);
  }

  void weighted_hessian(const double* e, const double* wpsi, double wphi, double* hessian) const override {
    using Dual = SecondOrderDual<ne>;
    Eigen::Matrix<Dual, ne, 1> ee;
    for (int i = 0; i < ne; ++i) ee(i) = Dual::variable(e[i], i);
    const auto out = evaluate<Dual>(ee);
    Dual sum = out.phi * wphi;
    for (int i = 0; i < k; ++i) sum += out.psi(i) * wpsi[i];
    const auto& packed = sum.packed_hessian();
    for (int j = 0; j < Dual::packed_size; ++j) hessian[j] = packed(j);
  }

 private:
  template <class S>
  struct Outputs {
    Eigen::Matrix<S, k, 1> psi;
    S phi;
  };

  template <class S>
  Outputs<S> evaluate(const Eigen::Matrix<S, ne, 1>& e) const {
    const Eigen::Matrix<S, n, 1> x0 = e.template head<n>(), xf = e.template segment<n>(n);
    const Eigen::Matrix<S, np, 1> p = e.template segment<np>(2 * n);
    const S tf = e(ne - 1);
    Outputs<S> out;
    if constexpr (k > 0) out.psi = detail::call_endpoint<S>(model_, x0, xf, tf, p);
    out.phi = detail::call_mayer<S>(model_, x0, xf, tf, p);
    return out;
  }

  M model_;
};

}  // namespace mintime
