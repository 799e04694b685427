#pragma once
// f(x, u) of a problem through its pointwise functions, into buffers it owns: what the closed
// loop's RK4, the arrival band and the HJB checks evaluate. Private to verify/.

#include <Eigen/Core>
#include <algorithm>

#include "mintime/problem.hpp"

namespace mintime::detail {

/// f(x, u) at one point at a time.
class DynamicsRate {
 public:
  explicit DynamicsRate(const Problem& problem)
      : functions_(*problem.functions),
        n_(problem.state_count()),
        z_(n_ + problem.control_count()),
        f_(n_),
        c_(std::max(1, problem.path_count())) {
    require_autonomous(*problem.functions, "problem");
  }

  /// f(x, u) (n values); valid until the next call.
  const Eigen::VectorXd& operator()(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    const Eigen::Ref<const Eigen::VectorXd>& u) {
    z_.head(n_) = x;
    z_.tail(z_.size() - n_) = u;
    double cost = 0.0;
    functions_.values(z_.data(), f_.data(), c_.data(), &cost);
    return f_;
  }

 private:
  const PointFunctions& functions_;
  int n_;
  Eigen::VectorXd z_, f_, c_;
};

}  // namespace mintime::detail
