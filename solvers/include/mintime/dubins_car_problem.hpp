#pragma once
// The Dubins car (Dubins 1957): unit speed, turning rate |ω| ≤ ω_max, from the origin heading
// along +x to a point, heading free, in minimum time. Its optimum to (2, 2) with ω_max = 1 is a
// left arc on the unit circle about (0, 1) and then the tangent line to the point,
// tf = 2 + atan(4/3): the straight segment is a singular arc (ω = 0 between the bounds), the
// standard case that switching times do not describe.

#include <Eigen/Core>
#include <cmath>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// ẋ = cos ψ, ẏ = sin ψ, ψ̇ = ω.
struct DubinsCarModel {
  static constexpr int state_count = 3;
  static constexpr int control_count = 1;
  /// f(x, ω).
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    using std::cos;
    using std::sin;
    return {cos(x(2)), sin(x(2)), u(0)};
  }
};

/// The target point, the turning-rate bound and the final-time guess.
struct DubinsCarProblemOptions {
  Eigen::Vector2d target{2.0, 2.0};
  double turning_rate_max = 1.0;
  double final_time_guess = 4.0;
  double final_time_max = 100.0;
};

/// The minimum-time problem to options.target; throws InvalidInput for bad options.
Problem dubins_car_problem(const DubinsCarProblemOptions& options = {});

}  // namespace mintime
