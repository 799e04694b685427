#pragma once
// The paper's feedback-linearized law made to respect torque limits the only way its structure
// allows: a smaller bound U on each |vᵢ|, the largest for which its own closed loop on the arm
// keeps |τᵢ| ≤ τmaxᵢ. What the torque-limited arm's verification judges against the true optimum.

#include <Eigen/Core>
#include <functional>

#include "mintime/arm_problems.hpp"
#include "mintime/control_law.hpp"
#include "mintime/double_integrator.hpp"

namespace mintime {

/// The calibrated law and what it needs.
struct TorqueFeasibleLaw {
  double acceleration = 0.0;        ///< U: |vᵢ| ≤ U
  Eigen::Vector2d peak_torque;      ///< max |τᵢ| along its closed loop (sample period as given)
  LawUnderTest law;                 ///< n = 4, m = 2: τ from x = (θ, θ̇)
};

/// The largest U (to 1e-6 relative, by bisection) for which the feedback-linearized
/// `joint_law(U)` from arm_case's start to its target keeps every |τᵢ| ≤ margin·τmaxᵢ, each
/// candidate run closed loop on arm_torque_problem at `sample_period`. Throws InvalidInput naming
/// torque_limit when no U ≥ 1e-3 rad/s² does (the limits are below what holding the arm needs).
TorqueFeasibleLaw torque_feasible_law(const ArmCase& arm_case, const Eigen::Vector2d& torque_limit,
                                      const std::function<LawUnderTest(const ControlBounds&)>& joint_law,
                                      double sample_period, double margin = 0.99);

}  // namespace mintime
