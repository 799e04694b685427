#pragma once
// `mintime verify`: the closed-form law cross-checked against numerical optima, with a verdict per
// optimality condition. The law under test is a parameter, so that a wrong law can fail.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mintime/arm_problems.hpp"
#include "mintime/check.hpp"
#include "mintime/control_law.hpp"
#include "mintime/double_integrator.hpp"

namespace mintime {

/// What to verify. Defaults: the paper's case, law (22), |v| ≤ 1.
struct VerificationOptions {
  ArmCase arm_case;
  ControlBounds bounds;
  /// The joint law under test (n = 2: (e, ė); m = 1: v), one fresh instance per closed-loop run
  /// and joint; by default law (22) for the paper's bounds.
  LawUnderTest law = joint_law_under_test("switching-curve", make_switching_curve_law(ControlBounds{}));
  double closed_loop_step = 1e-5;             ///< h of the sampled double-integrator run, s
  double arm_sample_period = 1e-5;            ///< Ts of the closed-loop arm run, s
  std::vector<int> trapezoidal_meshes = {50, 100, 200, 400};  ///< N, each twice the last
  int hermite_simpson_intervals = 50;
  int hjb_grid = 21;                          ///< points per side of the HJB grid
  /// Seeded initial states, uniform over the HJB box [−4, 4] × [−3, 3], each run closed loop on
  /// the double integrator against the closed form (coverage.closed_loop_double_integrator), and
  /// as many again for the HJB checks: a law wrong only where the paper's two trajectories never
  /// go fails by default.
  int coverage_samples = 64;
  std::uint64_t seed = 1;                     ///< of every random draw; printed and reported
  bool torque_budget = true;
};

/// The checks of one joint's double-integrator problem, x0 = (θ0 − θd, 0).
struct JointVerification {
  int joint;
  Eigen::Vector2d initial_state;
  double closed_form_time;
  double closed_form_switch_time;
  std::vector<Check> checks;  ///< the paper's case's own: against the closed form, on the full arm
  /// The general verifier's (problem_verification.hpp) on this joint's double integrator from x0,
  /// sampled every closed_loop_step: the law against the numerical optimum, as on any problem.
  std::vector<Check> general_checks;
};

/// Everything verified, and the overall verdict: fail if any check failed, else unverified if
/// any was, else pass.
struct VerificationReport {
  VerificationOptions options;
  std::vector<JointVerification> joints;
  std::vector<Check> shared_checks;  ///< not tied to one joint: HJB over the phase plane, torque budget
  CheckStatus verdict;
};

/// The double-integrator checks of one initial state x0 (closed loop, collocation, costates, the
/// independent method): what a sweep repeats over the phase plane.
std::vector<Check> verify_state(const Eigen::Vector2d& x0, const VerificationOptions& options);

/// Throws InvalidInput naming the first bad field: bounds, arm, steps, a mesh sequence that is not
/// three or more meshes each twice the last, intervals, grid, samples, a law that does not fit.
void validate(const VerificationOptions& options);

/// Runs every check; throws InvalidInput for bad options or a law that does not fit (n = 2, m = 1).
VerificationReport verify(const VerificationOptions& options);

/// `verdict` and `checks` (each with `name`, `status`, `value`, `tolerance`), the parameters,
/// the seed and the software versions.
nlohmann::json to_json(const VerificationReport& report);
/// A readable table, one row per check.
std::string format_table(const VerificationReport& report);
/// A Markdown report: case, verdict, and per check its status, figure, tolerance, the tolerance's
/// source and the detail; the software versions.
std::string markdown_report(const VerificationReport& report);

}  // namespace mintime
