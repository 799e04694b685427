// `mintime solve`: a minimum-time problem transcribed by collocation and solved by Ipopt.

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "angle_parse.hpp"
#include "arm_options.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "enum_option.hpp"
#include "flag_names.hpp"
#include "mintime/arm_problems.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/dubins_car_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/solve_report.hpp"

namespace mintime::cli {
namespace {

struct SolveArguments {
  std::string problem = "double-integrator";
  CollocationMethod method = CollocationMethod::Trapezoidal;
  int intervals = 100;
  // double integrator
  std::string x1 = "pi";
  double x2 = 0.0;
  // arm
  ArmArguments arm;
  CoriolisModel coriolis = CoriolisModel::EulerLagrange;
  ArmJoints joints = ArmJoints::Both;
  double tau1_max = 30.0, tau2_max = 30.0;
  // Dubins car
  double target_x = 2.0, target_y = 2.0, turning_rate_max = 1.0;
  // both
  double v_min = -1.0, v_max = 1.0;
  std::vector<double> tf_guesses = {1.0};
  double tf_max = 100.0;
  // Ipopt
  IpoptOptions ipopt;  // the enums are bound to their flags directly
  bool json = false;
  bool refine = false;
  std::string csv;
};

// Options of another problem are refused by name rather than ignored.
void refuse_other_problems_options(const SolveArguments& a, const CLI::App& cmd) {
  const std::string what = "--problem " + a.problem;
  const bool arm = a.problem == "arm-acceleration" || a.problem == "arm-torque";
  if (a.problem != "double-integrator") refuse_options(cmd, {"--x1", "--x2"}, what);
  if (a.problem != "dubins-car") refuse_options(cmd, {"--target-x", "--target-y", "--turning-rate-max"}, what);
  if (a.problem != "arm-torque") refuse_options(cmd, {"--tau1-max", "--tau2-max"}, what);
  if (a.problem != "arm-acceleration") refuse_options(cmd, {"--joints"}, what);
  if (!arm)
    refuse_options(cmd, {"--m1", "--m2", "--l1", "--l2", "--g", "--theta1-start", "--theta2-start", "--theta1-target",
                         "--theta2-target", "--coriolis"},
                   what);
  if (a.problem == "dubins-car" || a.problem == "arm-torque") refuse_options(cmd, {"--v-min", "--v-max"}, what);
}

// The fields of the transcription, the problem's bounds and initial guess, IpoptOptions and solve_multistart as flags.
const FlagNames solve_flags = {{"intervals", "--intervals"},
                               {"final_time_guesses", "--tf-guess"},
                               {"initial_guess.final_time", "--tf-guess"},
                               {"final_time_max", "--tf-max"},
                               {"tolerance", "--tolerance"},
                               {"max_iterations", "--max-iterations"},
                               {"max_wall_seconds", "--max-seconds"},
                               {"print_level", "--ipopt-print-level"},
                               {"bound_relax_factor", "--bound-relax-factor"},
                               {"options_file", "--ipopt-options"}};

// Each built-in problem's fields as flags (its builder validates them).
const FlagNames double_integrator_flags = {
    {"start[0]", "--x1"}, {"start[1]", "--x2"}, {"bounds.lower", "--v-min"}, {"bounds.upper", "--v-max"}};
const FlagNames dubins_car_flags = {
    {"target[0]", "--target-x"}, {"target[1]", "--target-y"}, {"turning_rate_max", "--turning-rate-max"}};
const FlagNames arm_acceleration_flags = {{"acceleration.lower", "--v-min"}, {"acceleration.upper", "--v-max"}};
const FlagNames arm_torque_flags = {{"torque_limit[0]", "--tau1-max"}, {"torque_limit[1]", "--tau2-max"}};

SolveReport build(const SolveArguments& a, Problem& problem) {
  SolveReport report;
  report.problem = a.problem;
  report.mesh = {a.method, a.intervals, {}};
  const ControlBounds bounds{a.v_min, a.v_max};  // validated by the problem that uses them
  if (a.problem == "double-integrator") {
    DoubleIntegratorProblemOptions o;
    o.start = {parse_angle("--x1", a.x1), a.x2};
    o.bounds = bounds;
    o.final_time_guess = a.tf_guesses.front();
    o.final_time_max = a.tf_max;
    problem = validate_under_flags(double_integrator_flags, [&] { return double_integrator_problem(o); });
    report.parameters = {{"start", {o.start(0), o.start(1)}}, {"v_min", bounds.lower}, {"v_max", bounds.upper}};
    report.state_names = {"x1", "x2"};
    report.control_names = {"u"};
    report.signals = {{"u", false, 0}};
  } else if (a.problem == "dubins-car") {
    DubinsCarProblemOptions o;
    o.target = {a.target_x, a.target_y};
    o.turning_rate_max = a.turning_rate_max;
    o.final_time_guess = a.tf_guesses.front();
    o.final_time_max = a.tf_max;
    problem = validate_under_flags(dubins_car_flags, [&] { return dubins_car_problem(o); });
    report.parameters = {{"target", {a.target_x, a.target_y}}, {"turning_rate_max", a.turning_rate_max}};
    report.state_names = {"x", "y", "psi"};
    report.control_names = {"omega"};
    report.signals = {{"omega", false, 0}};
  } else {
    const ArmCaseValues values = to_values(a.arm);
    ArmCase c{values.arm, a.coriolis, values.start, values.target, a.tf_guesses.front(), a.tf_max};
    report.parameters = {{"m1", c.arm.m1},
                         {"m2", c.arm.m2},
                         {"l1", c.arm.l1},
                         {"l2", c.arm.l2},
                         {"g", c.arm.g},
                         {"coriolis", to_string(a.coriolis)},
                         {"start", {c.start(0), c.start(1)}},
                         {"target", {c.target(0), c.target(1)}}};
    report.state_names = {"theta1", "theta2", "theta1_dot", "theta2_dot"};
    report.control_names = {"tau1", "tau2"};
    if (a.problem == "arm-acceleration") {
      problem =
          validate_under_flags(arm_acceleration_flags, [&] { return arm_acceleration_problem(c, bounds, a.joints); });
      report.parameters["joints"] = enum_name(a.joints);
      report.parameters["v_min"] = bounds.lower;
      report.parameters["v_max"] = bounds.upper;
      report.path_names = {"theta1_ddot", "theta2_ddot"};
      report.signals = {{"theta1_ddot", true, 0}, {"theta2_ddot", true, 1}};
    } else {
      require_scale("--tau1-max", a.tau1_max, 1e-3, 1e5, "N*m");
      require_scale("--tau2-max", a.tau2_max, 1e-3, 1e5, "N*m");
      problem = validate_under_flags(arm_torque_flags,
                                     [&] { return arm_torque_problem(c, Eigen::Vector2d(a.tau1_max, a.tau2_max)); });
      report.parameters["tau_max"] = {a.tau1_max, a.tau2_max};
      report.signals = {{"tau1", false, 0}, {"tau2", false, 1}};
    }
  }
  return report;
}

int run_solve(SolveArguments a, CommandContext& context) {
  Problem problem;
  // Built in the context, which keeps it for a front end that reads reports (no copy).
  SolveReport& report = context.solve.emplace(validate_under_flags(solve_flags, [&] { return build(a, problem); }));
  // The library validates every field (before any solve starts); the flags name them.
  const Transcription transcription =
      validate_under_flags(solve_flags, [&] { return Transcription(problem, report.mesh); });
  report.run =
      validate_under_flags(solve_flags, [&] { return solve_multistart(transcription, a.tf_guesses, a.ipopt); });
  const bool converged = report.run.best >= 0;
  if (a.refine) report.refinement = refine_switching_times(problem, report.run.result());
  if (!a.csv.empty() && converged) write_file_atomically(a.csv, solution_csv(report));
  context.json = to_json(report);
  if (a.json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << format_table(report);
  }
  if (!converged) {
    const std::string& status = report.run.result().solver_status;
    context.err() << "mintime: error: the solver did not converge (" << status
                  << (status == wall_time_exceeded_status ? ": past --max-seconds" : "")
                  << "); the result is unverified" << (a.csv.empty() ? "" : " and no CSV was written") << "\n";
    return exit_solver_failed;
  }
  if (report.refinement && report.refinement->status != RefinementStatus::Refined) {
    context.err() << "mintime: error: the refinement "
                  << (report.refinement->status == RefinementStatus::Failed ? "failed" : "does not apply") << ": "
                  << report.refinement->reason << "; the collocation result stands unrefined\n";
    return exit_solver_failed;
  }
  if (report.refinement && !report.refinement->certificate.passed()) {
    std::string failed;
    for (const CertificateCondition& c : report.refinement->certificate.conditions)
      if (!c.passed) failed += (failed.empty() ? "" : ", ") + c.name;
    context.err() << "mintime: the refined trajectory fails Pontryagin's conditions: " << failed << "\n";
    return exit_check_failed;
  }
  return exit_ok;
}

std::vector<double> parse_guesses(const std::string& text) {
  std::vector<double> guesses;
  for (const std::string& item : list_items("--tf-guess", text)) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0') throw InvalidInput("--tf-guess", "'" + text + "'", "must be numbers separated by commas");
    guesses.push_back(v);
  }
  if (guesses.empty()) throw InvalidInput("--tf-guess", "''", "needs at least one value");
  return guesses;
}

}  // namespace

void add_solve_command(CLI::App& app, std::function<int()>& run, CommandContext& context) {
  auto arguments = std::make_shared<SolveArguments>();
  auto guesses = std::make_shared<std::string>("1");
  SolveArguments& a = *arguments;
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "Solve a minimum-time problem by direct collocation (free final time, exact derivatives) "
      "with Ipopt. Exit status 3 when the solver does not converge.");
  cmd->add_option("--problem", a.problem, "the problem")
      ->check(CLI::IsMember({"double-integrator", "arm-acceleration", "arm-torque", "dubins-car"}))
      ->capture_default_str();
  add_enum_option(*cmd, "--method", a.method, "the transcription");
  cmd->add_option("--intervals", a.intervals, "mesh intervals N")->capture_default_str();
  cmd->add_option("--x1", a.x1, "double integrator: initial position (pi forms accepted); target 0")
      ->capture_default_str();
  cmd->add_option("--x2", a.x2, "double integrator: initial velocity")->capture_default_str();
  cmd->add_option("--v-min", a.v_min, "lower bound on u (double integrator) or on each joint acceleration")
      ->capture_default_str();
  cmd->add_option("--v-max", a.v_max, "upper bound on u or on each joint acceleration")->capture_default_str();
  add_arm_options(*cmd, a.arm);
  add_enum_option(*cmd, "--coriolis", a.coriolis, "arm: the Coriolis vector of the model");
  add_enum_option(*cmd, "--joints", a.joints, "arm-acceleration: which joints must reach their targets");
  cmd->add_option("--tau1-max", a.tau1_max, "arm-torque: |tau1| bound, N*m")->capture_default_str();
  cmd->add_option("--tau2-max", a.tau2_max, "arm-torque: |tau2| bound, N*m")->capture_default_str();
  cmd->add_option("--target-x", a.target_x, "dubins-car: the point to reach, x")->capture_default_str();
  cmd->add_option("--target-y", a.target_y, "dubins-car: the point to reach, y")->capture_default_str();
  cmd->add_option("--turning-rate-max", a.turning_rate_max, "dubins-car: |omega| bound, rad/s")->capture_default_str();
  cmd->add_option("--tf-guess", *guesses,
                  "final-time guesses, comma-separated: one solve each, the best converged kept (default 1 for "
                  "the double integrator, whose optimum is unique; 1,0.5,0.25,2 for the others, whose collocation "
                  "optima are local)");
  cmd->add_option("--tf-max", a.tf_max, "upper bound on the final time, s")->capture_default_str();
  cmd->add_option("--tolerance", a.ipopt.tolerance, "Ipopt tol")->capture_default_str();
  cmd->add_option("--max-iterations", a.ipopt.max_iterations, "Ipopt max_iter")->capture_default_str();
  cmd->add_option("--max-seconds", a.ipopt.max_wall_seconds,
                  "wall-clock budget of each final-time guess's solve, s (0: none); past it the solve is unconverged")
      ->capture_default_str();
  cmd->add_option("--ipopt-print-level", a.ipopt.print_level, "Ipopt print_level (0 to 12)")->capture_default_str();
  add_enum_option(*cmd, "--linear-solver", a.ipopt.linear.solver,
                  "sparse LDL^T of the KKT systems: mintime's multifrontal solver (through Ipopt's MA27 "
                  "interface) or Debian's MUMPS");
  add_enum_option(*cmd, "--mumps-ordering", a.ipopt.linear.mumps_ordering,
                  "MUMPS ordering (amd is reproducible), with --linear-solver mumps");
  add_enum_option(*cmd, "--mu-strategy", a.ipopt.mu_strategy, "Ipopt mu_strategy");
  add_enum_option(*cmd, "--mu-oracle", a.ipopt.mu_oracle,
                  "Ipopt mu_oracle for adaptive mu; automatic: probing for linear dynamics (the double "
                  "integrator), quality-function otherwise");
  cmd->add_option("--ipopt-options", a.ipopt.options_file,
                  "an Ipopt options file (name value per line) read after mintime's options, so its "
                  "values win; none by default, not even ./ipopt.opt")
      ->check(CLI::ExistingFile);
  add_enum_option(*cmd, "--start", a.ipopt.start.strategy,
                  "direct, feasible-first (fixed-tf feasibility, tf grown until feasible), or "
                  "direct then feasible-first on failure");
  cmd->add_option("--bound-relax-factor", a.ipopt.bound_relax_factor,
                  "Ipopt bound_relax_factor: bounds relaxed by this factor before the solve (Ipopt's own "
                  "default 1e-8 shortens a bang-bang tf by about as much)")
      ->capture_default_str();
  cmd->add_flag("--refine", a.refine,
                "refine the switching times of a bang-bang optimum to near rounding and check Pontryagin's "
                "conditions on it; exit 1 when they fail, 3 when the refinement does not apply or fails");
  cmd->add_flag("--json", a.json, "print the results as JSON instead of a table");
  cmd->add_option("--csv", a.csv, "write the solution and costates here (only when converged)");
  cmd->callback([&run, &context, arguments, guesses, cmd] {
    run = [&context, arguments, guesses, cmd] {
      refuse_other_problems_options(*arguments, *cmd);
      // A collocation optimum is local: where there is no closed form, several starts by default
      // (docs/solvers.md, "Command line").
      arguments->tf_guesses = cmd->count("--tf-guess") == 0 && arguments->problem != "double-integrator"
                                  ? std::vector<double>{1.0, 0.5, 0.25, 2.0}
                                  : parse_guesses(*guesses);
      return run_solve(*arguments, context);
    };
  });
}

}  // namespace mintime::cli
