#pragma once
// `mintime solve` as a typed request: a built-in minimum-time problem, its transcription and
// Ipopt's options, the multi-start and the refinement. The command line (`mintime solve`) and
// Python (`mintime.solve`) are front ends over solve_options() and run_solve().

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mintime/arm_parameters.hpp"
#include "mintime/arm_problems.hpp"
#include "mintime/front_end_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/paper_case.hpp"
#include "mintime/request_options.hpp"
#include "mintime/solve_report.hpp"

namespace mintime {

/// Everything a built-in solve is given; each field is the option of its name (solve_options).
struct SolveRequest {
  std::string problem = "double-integrator";  ///< double-integrator, arm-acceleration, arm-torque, dubins-car
  CollocationMethod method = CollocationMethod::Trapezoidal;
  long long intervals = 100;
  double x1 = 3.14159265358979323846, x2 = 0.0;  ///< double integrator: initial state; target 0
  ArmParameters arm = paper::arm();              ///< m1, m2, l1, l2, g
  Eigen::Vector2d start = paper::start(), target = paper::target();  ///< theta{1,2}_{start,target}, rad
  CoriolisModel coriolis = CoriolisModel::EulerLagrange;
  ArmJoints joints = ArmJoints::Both;
  double tau1_max = 30.0, tau2_max = 30.0;  ///< arm-torque, N*m
  double target_x = 2.0, target_y = 2.0, turning_rate_max = 1.0;  ///< dubins-car
  double v_min = -1.0, v_max = 1.0;  ///< bounds on u, or on each joint acceleration
  std::vector<double> tf_guess;      ///< empty: 1 for the double integrator, 1, 0.5, 0.25, 2 otherwise
  double tf_max = 100.0;             ///< s
  IpoptOptions ipopt;                ///< tolerance, max_iterations, max_seconds, …
  bool refine = false;               ///< refine the switching times and certify them
  /// Instead of `problem` and its options (a Python mintime.Problem); only a front end in the
  /// same process gives it. Its final-time bounds are its own (tf_max does not apply), and
  /// without tf_guess it starts from its InitialGuess::final_time alone.
  std::optional<FrontEndProblem> front_end_problem;
  std::vector<std::string> given;    ///< the options a front end set, in order (set_solve_option)
};

/// The options of a solve, in --help order.
const std::vector<RequestOption<SolveRequest>>& solve_options();

/// Sets option `name` of `request` to `value` and records it as given; InvalidInput naming the
/// option (an unknown name, a value of the wrong kind).
void set_solve_option(SolveRequest& request, const std::string& name, const OptionValue& value);

/// The final-time guesses a request starts from: its tf_guess, or its problem's default (a front
/// end's problem: its InitialGuess::final_time alone).
std::vector<double> final_time_guesses(const SolveRequest& request);

/// Builds the problem, validates everything before any solve (InvalidInput naming the option,
/// an option given that does not apply to the problem too), solves from every guess, keeps the
/// best converged, and refines it when asked. A solve that does not converge is a report whose
/// run has no kept attempt, not an exception.
SolveReport run_solve(const SolveRequest& request);

}  // namespace mintime
