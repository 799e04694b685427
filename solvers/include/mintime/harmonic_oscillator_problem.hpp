#pragma once
// The harmonic oscillator ẍ = −x + u, |u| ≤ U, from any state to rest at the origin in minimum
// time: Pontryagin's own example (Pontryagin et al. 1962, §I.6; Athans & Falb 1966, §7.2), whose
// arcs are circles about (±U, 0) and whose optimal feedback is make_semicircle_law (joint_laws.hpp).

#include <Eigen/Core>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// ẋ1 = x2, ẋ2 = −x1 + u.
struct HarmonicOscillatorModel {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  /// f(x, u) = (x2, −x1 + u).
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), -x(0) + u(0)};
  }
};

/// The minimum-time problem from `start` to the origin with |u| ≤ bound; throws InvalidInput for a
/// non-finite start or a bound that is not positive.
Problem harmonic_oscillator_problem(const Eigen::Vector2d& start, double bound = 1.0, double final_time_guess = 4.0);

}  // namespace mintime
