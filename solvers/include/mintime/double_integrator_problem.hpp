#pragma once
// The double integrator ẍ = u, lower ≤ u ≤ upper, from any state to a target at rest, in
// minimum time: the problem whose closed form lib/ knows (double_integrator.hpp).

#include <Eigen/Core>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// ẋ1 = x2, ẋ2 = u.
struct DoubleIntegratorModel {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  /// f(x, u) = (x2, u).
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), u(0)};
  }
};

/// Start, target and bounds of a double-integrator problem; the target is reached at rest.
struct DoubleIntegratorProblemOptions {
  Eigen::Vector2d start{1.0, 0.0};
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  ControlBounds bounds;
  double final_time_guess = 1.0;
  double final_time_max = 100.0;
};

/// The minimum-time problem from start to target; throws InvalidInput for bad options.
Problem double_integrator_problem(const DoubleIntegratorProblemOptions& options);

}  // namespace mintime
