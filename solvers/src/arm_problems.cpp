#include "mintime/arm_problems.hpp"

#include "mintime/error.hpp"

namespace mintime {
namespace {

void validate_case(const ArmCase& c) {
  validate(c.arm);
  for (int i = 0; i < 2; ++i) {
    require_finite("start[" + std::to_string(i) + "]", c.start(i));
    require_finite("target[" + std::to_string(i) + "]", c.target(i));
  }
}

// Rest at the start; at the end rest at the target for the joints that must arrive.
ProblemBounds rest_to_rest(const ArmCase& c, bool joint1_arrives, bool joint2_arrives) {
  ProblemBounds b;
  b.states = {Bound{}, Bound{}, Bound{}, Bound{}};
  b.initial = {BoundaryCondition::fixed(c.start(0)), BoundaryCondition::fixed(c.start(1)),
               BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  const auto end = [](bool arrives, double value) {
    return arrives ? BoundaryCondition::fixed(value) : BoundaryCondition::free();
  };
  b.final = {end(joint1_arrives, c.target(0)), end(joint2_arrives, c.target(1)), end(joint1_arrives, 0.0),
             end(joint2_arrives, 0.0)};
  b.final_time_max = c.final_time_max;
  return b;
}

// Straight-line motion from start to target in tf at constant rate, with the torques that
// inverse dynamics gives for it (θ̈ = 0), at rest at both ends: meets the dynamics except at the
// end samples and keeps θ̈ small, where a zero torque would start the arm falling.
TrajectoryGuess straight_line_guess(const ArmCase& c, double tf) {
  constexpr int samples = 33;
  TrajectoryGuess g{tf, Eigen::VectorXd::LinSpaced(samples, 0.0, tf), Eigen::MatrixXd(samples, 4),
                    Eigen::MatrixXd(samples, 2)};
  const Eigen::Vector2d rate = (c.target - c.start) / tf;
  for (int k = 0; k < samples; ++k) {
    const double s = static_cast<double>(k) / (samples - 1);
    const Eigen::Vector2d theta = c.start + s * (c.target - c.start);
    const Eigen::Vector2d theta_dot = (k == 0 || k == samples - 1) ? Eigen::Vector2d::Zero() : rate;
    g.states.row(k) << theta.transpose(), theta_dot.transpose();
    g.controls.row(k) =
        inverse_dynamics<double>(c.arm, theta, theta_dot, Eigen::Vector2d::Zero(), c.coriolis).transpose();
  }
  return g;
}

}  // namespace

Problem arm_acceleration_problem(const ArmCase& c, const ControlBounds& acceleration, ArmJoints joints) {
  validate_case(c);
  validate(acceleration, "acceleration.");
  ProblemBounds b = rest_to_rest(c, joints != ArmJoints::Joint2, joints != ArmJoints::Joint1);
  b.controls = {Bound{}, Bound{}};
  b.path = {Bound{acceleration.lower, acceleration.upper}, Bound{acceleration.lower, acceleration.upper}};
  ArmAccelerationModel model;
  model.arm = c.arm;
  model.coriolis = c.coriolis;
  Problem p = make_problem("arm-acceleration", model, std::move(b), {.final_time = c.final_time_guess});
  p.guess = [c](double tf) { return straight_line_guess(c, tf); };
  validate(p);
  return p;
}

Problem arm_torque_problem(const ArmCase& c, const Eigen::Vector2d& torque_limit) {
  validate_case(c);
  require_positive("torque_limit[0]", torque_limit(0));
  require_positive("torque_limit[1]", torque_limit(1));
  ProblemBounds b = rest_to_rest(c, true, true);
  b.controls = {Bound{-torque_limit(0), torque_limit(0)}, Bound{-torque_limit(1), torque_limit(1)}};
  Problem p = make_problem("arm-torque", ArmModel{c.arm, c.coriolis}, std::move(b), {.final_time = c.final_time_guess});
  p.guess = [c](double tf) { return straight_line_guess(c, tf); };
  validate(p);
  return p;
}

}  // namespace mintime
