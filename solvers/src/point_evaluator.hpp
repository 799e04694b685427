#pragma once
// The model's f and first derivatives at one point (x, u), with the switching functions and their
// rates built from them (private to solvers/: the certificate and the structure detection).

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "mintime/problem.hpp"

namespace mintime::detail {

/// f, ∂f/∂x and ∂f/∂u at one point at a time (into buffers it owns), and second derivatives of
/// λᵀf on request.
class PointEvaluator {
 public:
  explicit PointEvaluator(const PointFunctions& functions)
      : functions_(functions),
        n_(functions.state_count()),
        nz_(n_ + functions.control_count()),
        z_(static_cast<std::size_t>(nz_)),
        f_(static_cast<std::size_t>(n_)),
        jf_(static_cast<std::size_t>(n_ * nz_)),
        c_(static_cast<std::size_t>(std::max(1, functions.path_count())), 0.0),
        jc_(static_cast<std::size_t>(std::max(1, functions.path_count() * nz_))),
        g_(static_cast<std::size_t>(nz_)),
        hessian_(static_cast<std::size_t>(nz_ * (nz_ + 1) / 2)) {
    require_autonomous(functions, "problem");
  }

  void at(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    for (int i = 0; i < n_; ++i) z_[static_cast<std::size_t>(i)] = x(i);
    for (int j = 0; j + n_ < nz_; ++j) z_[static_cast<std::size_t>(n_ + j)] = u(j);
    double cost = 0.0;
    functions_.first_derivatives(z_.data(), f_.data(), jf_.data(), c_.data(), jc_.data(), &cost, g_.data());
  }
  [[nodiscard]] double f(int i) const { return f_[static_cast<std::size_t>(i)]; }
  /// ∂f_i/∂z_c, c < n for states, n + j for control j.
  [[nodiscard]] double jacobian(int i, int c) const { return jf_[static_cast<std::size_t>(i * nz_ + c)]; }
  /// σⱼ = λᵀ ∂f/∂uⱼ.
  [[nodiscard]] double sigma(const Eigen::VectorXd& lambda, int j) const {
    double s = 0.0;
    for (int i = 0; i < n_; ++i) s += lambda(i) * jacobian(i, n_ + j);
    return s;
  }
  /// dσⱼ/dt along the trajectory: −λᵀ A bⱼ + (∂(λᵀbⱼ)/∂x)·f, with ∂(λᵀbⱼ)/∂x from the Hessian of λᵀf.
  [[nodiscard]] double sigma_rate(const Eigen::VectorXd& lambda, int j) {
    double first = 0.0;
    for (int i = 0; i < n_; ++i) {
      double ab = 0.0;
      for (int l = 0; l < n_; ++l) ab += jacobian(i, l) * jacobian(l, n_ + j);
      first -= lambda(i) * ab;
    }
    std::vector<double> jf(jf_.size()), g(g_.size());
    const std::vector<double> weights(lambda.data(), lambda.data() + n_);
    const std::vector<double> path_weights(c_.size(), 0.0);
    functions_.weighted_hessian(z_.data(), weights.data(), functions_.path_count() > 0 ? path_weights.data() : nullptr,
                                0.0, hessian_.data(), jf.data(), g.data());
    const int r = n_ + j;  // lower triangle packed row by row: (r, c ≤ r) at r(r+1)/2 + c
    double second = 0.0;
    for (int c = 0; c < n_; ++c) second += hessian_[static_cast<std::size_t>(r * (r + 1) / 2 + c)] * f(c);
    return first + second;
  }

 private:
  const PointFunctions& functions_;
  int n_, nz_;
  std::vector<double> z_, f_, jf_, c_, jc_, g_, hessian_;
};

}  // namespace mintime::detail
