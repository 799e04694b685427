#pragma once
// Minimum-time problems of the full nonlinear two-link arm, states (θ1, θ2, θ̇1, θ̇2), torques as
// controls, dynamics θ̈ = M⁻¹(τ − C − G) from lib/ (the same templates, under AD here).
//
// (a) arm-acceleration: the paper's problem, |θ̈ᵢ| ≤ U as path constraints and τ free, so that it
//     is the pair of double integrators in disguise: tf = maxᵢ 2√(dᵢ/U) (per joint: 2√(dᵢ/U)).
//     With both joints posed together the faster joint's control is not unique (it has slack
//     until the slower one arrives), so its switch time is not a property of the optimum.
// (b) arm-torque: |τᵢ| ≤ τmaxᵢ, the arm's true minimum-time problem (no closed form).

#include <Eigen/Core>
#include <array>

#include "mintime/arm_dynamics.hpp"
#include "mintime/autodiff_point_functions.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/enum_names.hpp"
#include "mintime/paper_case.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// ẋ = (θ̇, M⁻¹(τ − C − G)) with x = (θ, θ̇), u = τ.
struct ArmModel {
  static constexpr int state_count = 4;
  static constexpr int control_count = 2;
  ArmParameters arm;
  CoriolisModel coriolis = CoriolisModel::EulerLagrange;
  /// f(x, τ).
  template <class S>
  Eigen::Matrix<S, 4, 1> dynamics(const Eigen::Matrix<S, 4, 1>& x, const Eigen::Matrix<S, 2, 1>& tau) const {
    Eigen::Matrix<S, 4, 1> dx;
    dx.template head<2>() = x.template tail<2>();
    dx.template tail<2>() = forward_dynamics<S>(arm, x.template head<2>(), x.template tail<2>(), tau, coriolis);
    return dx;
  }
};

/// ArmModel with the joint accelerations θ̈ as path constraints.
struct ArmAccelerationModel : ArmModel {
  static constexpr int path_count = 2;
  /// c(x, τ) = θ̈.
  template <class S>
  Eigen::Matrix<S, 2, 1> path(const Eigen::Matrix<S, 4, 1>& x, const Eigen::Matrix<S, 2, 1>& tau) const {
    return forward_dynamics<S>(arm, x.template head<2>(), x.template tail<2>(), tau, coriolis);
  }
  /// f and c together: θ̈ is computed once for both.
  template <class S>
  void dynamics_and_path(const Eigen::Matrix<S, 4, 1>& x, const Eigen::Matrix<S, 2, 1>& tau,
                         Eigen::Matrix<S, 4, 1>& f, Eigen::Matrix<S, 2, 1>& c) const {
    c = forward_dynamics<S>(arm, x.template head<2>(), x.template tail<2>(), tau, coriolis);
    f.template head<2>() = x.template tail<2>();
    f.template tail<2>() = c;
  }
};

/// Which joints must reach their targets: both, or one (the other's final state is then free).
enum class ArmJoints { Both, Joint1, Joint2 };

/// The names of ArmJoints (enum_names.hpp), the default first.
constexpr std::array<EnumName<ArmJoints>, 3> enum_names(ArmJoints) {
  return {{{ArmJoints::Both, "both"}, {ArmJoints::Joint1, "1"}, {ArmJoints::Joint2, "2"}}};
}

/// The arm's case: parameters, start and target at rest, final-time guess.
struct ArmCase {
  ArmParameters arm = paper::arm();
  CoriolisModel coriolis = CoriolisModel::EulerLagrange;
  Eigen::Vector2d start = paper::start();
  Eigen::Vector2d target = paper::target();
  double final_time_guess = 1.0;
  double final_time_max = 100.0;
};

/// (a): |θ̈ᵢ| within `acceleration` for both joints, `joints` reaching their targets at rest.
Problem arm_acceleration_problem(const ArmCase& arm_case, const ControlBounds& acceleration = {},
                                 ArmJoints joints = ArmJoints::Both);

/// (b): |τᵢ| ≤ torque_limit(i), both joints from rest to rest.
Problem arm_torque_problem(const ArmCase& arm_case, const Eigen::Vector2d& torque_limit);

}  // namespace mintime
