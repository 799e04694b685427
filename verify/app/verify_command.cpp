// `mintime verify`: every optimality check on the paper's case (or a user's), with a verdict.

#include <charconv>
#include <iostream>
#include <memory>
#include <sstream>

#include "arm_options.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "enum_option.hpp"
#include "flag_names.hpp"
#include "mintime/check_catalog.hpp"
#include "mintime/error.hpp"
#include "mintime/law_library.hpp"
#include "mintime/sweep.hpp"
#include "mintime/verification.hpp"
#include "progress_bar.hpp"
#include "sweep_output.hpp"
#include "verification_laws.hpp"
#include "verify_arguments.hpp"

namespace mintime::cli {
namespace {

}  // namespace

std::vector<int> parse_meshes(const std::string& text) {
  std::vector<int> meshes;
  for (const std::string& item : list_items("--meshes", text)) {
    int v = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (error != std::errc() || end != item.data() + item.size())
      throw InvalidInput("--meshes", "'" + text + "'", "must be whole numbers separated by commas");
    meshes.push_back(v);
  }
  return meshes;  // their sizes and doubling are the library's rules (validate)
}

namespace {

int run_sweep_command(const VerifyArguments& a, CommandContext& context) {
  const SweepOptions s{a.options, a.grid, parse_shard(a.shard), a.workers, a.state_seconds};
  validate_under_flags({{"x1_min", "--x1-min"},
                        {"x1_max", "--x1-max"},
                        {"x2_min", "--x2-min"},
                        {"x2_max", "--x2-max"},
                        {"x1_points", "--x1-points"},
                        {"x2_points", "--x2-points"},
                        {"shard", "--shard"},
                        {"state_seconds", "--state-timeout"}},
                       [&] { validate(s); });
  const SweepReport report = run_sweep(s, terminal_progress("sweep", context));
  const bool whole = s.shard.count == 1;
  const int status = finish_sweep(sweep_table(report), a.output, whole && !a.no_plot, a.json, "verify --sweep", context);
  if (!whole && !a.json)
    context.out() << "shard " << a.shard << ": join the shards' sweep.csv files with mintime merge\n";
  return status;
}

// The paper's case's options, validated under their flags, with the law under test.
VerificationOptions paper_options(VerifyArguments& a, const CommandContext& context) {
  const ArmCaseValues values = to_values(a.arm);
  VerificationOptions& o = a.options;
  o.arm_case.arm = values.arm;
  o.arm_case.start = values.start;
  o.arm_case.target = values.target;
  o.arm_case.coriolis = a.coriolis;
  o.bounds = checked_bounds(o.bounds.lower, o.bounds.upper);
  o.trapezoidal_meshes = parse_meshes(a.meshes);
  o.torque_budget = !a.no_torque_budget;
  // The joint law: n = 2 (e, de/dt), m = 1 (v), each joint and run with a state of its own.
  if (context.law)
    o.law = context.law->make(2, 1);  // a joint's (e, de/dt) and v
  else
    o.law = a.law_library.empty() ? verification_law(a.law, o.bounds)
                                  : LawLibrary::open(a.law_library, "--law-library")->law(2, 1);
  // The library validates every field; the command line names its flag.
  validate_under_flags({{"trapezoidal_meshes", "--meshes"},
                        {"hermite_simpson_intervals", "--hs-intervals"},
                        {"closed_loop_step", "--closed-loop-step"},
                        {"arm_sample_period", "--arm-sample-period"},
                        {"hjb_grid", "--hjb-grid"},
                        {"coverage_samples", "--coverage-samples"},
                        {"arm_case.start[0]", "--theta1-start"},
                        {"arm_case.start[1]", "--theta2-start"}},
                       [&] { validate(o); });
  if (context.law)
    require_law_fits(o.law, Eigen::Vector2d(o.arm_case.start(0) - o.arm_case.target(0), 0.0), 1, "--law",
                     "'" + o.law.name + "'");
  return o;
}

// The report printed (and written), and its verdict as the exit status.
int report_verification(const VerificationReport& report, const VerifyArguments& a, CommandContext& context) {
  if (!a.report.empty()) write_file_atomically(a.report, markdown_report(report));
  context.json = to_json(report);
  if (a.json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << format_table(report);
  }
  if (report.verdict == CheckStatus::Fail) {
    context.err() << "mintime: verification failed:";
    for (const auto& j : report.joints)
      for (const Check& c : j.checks)
        if (c.status == CheckStatus::Fail) context.err() << " " << c.name << " (joint " << j.joint << ")";
    for (const Check& c : report.shared_checks)
      if (c.status == CheckStatus::Fail) context.err() << " " << c.name;
    context.err() << "\n";
    return exit_check_failed;
  }
  if (report.verdict == CheckStatus::Unverified) {
    context.err() << "mintime: unverified: a solver did not converge or a check could not be made\n";
    return exit_solver_failed;
  }
  return exit_ok;
}

int run_verify(VerifyArguments a, const CLI::App& cmd, CommandContext& context) {
  if (a.list_checks) {
    context.out() << check_catalog_markdown();
    return exit_ok;
  }
  if (context.law && a.sweep)
    throw InvalidInput("--law", "'" + context.law->name + "'",
                       "is a law of this process, which a sweep's worker processes cannot call: sweep a built-in "
                       "law or a --law-library");
  if (a.problem != "paper") return run_problem_verify(a, cmd, context);
  refuse_general_options(cmd);
  const VerificationOptions o = paper_options(a, context);
  if (a.sweep) return run_sweep_command(a, context);
  return report_verification(verify(o), a, context);
}

// --sweep and the options only a sweep takes.
void add_sweep_options(CLI::App& command, VerifyArguments& a) {
  CLI::App* cmd = &command;
  const std::string sweep_group = "Sweeps over the phase plane";
  CLI::Option* sweep =
      cmd->add_flag("--sweep", a.sweep,
                    "repeat the double-integrator checks (time, switches, Pontryagin, NLopt) over a "
                    "grid of initial states (e, de/dt); writes DIR/sweep.csv and heat maps")
          ->group(sweep_group)
          ->excludes(cmd->get_option("--report"));
  auto swept = [&](CLI::Option* option) { option->needs(sweep)->group(sweep_group)->capture_default_str(); };
  swept(cmd->add_option("--x1-min", a.grid.x1_min, "box: lowest e, rad"));
  swept(cmd->add_option("--x1-max", a.grid.x1_max, "box: highest e, rad"));
  swept(cmd->add_option("--x1-points", a.grid.x1_points, "grid points along e"));
  swept(cmd->add_option("--x2-min", a.grid.x2_min, "box: lowest de/dt, rad/s"));
  swept(cmd->add_option("--x2-max", a.grid.x2_max, "box: highest de/dt, rad/s"));
  swept(cmd->add_option("--x2-points", a.grid.x2_points, "grid points along de/dt"));
  swept(cmd->add_option("--shard", a.shard, "run slice K of N (states i with i mod N = K-1); join with mintime merge"));
  swept(cmd->add_option("--output", a.output, "directory for sweep.csv and the heat maps"));
  swept(cmd->add_option("--workers", a.workers, "worker processes (0: one per core)"));
  swept(cmd->add_option("--state-timeout", a.state_seconds,
                        "seconds a state may take before its worker is killed and the state reported unverified "
                        "(0: no watchdog)"));
  cmd->add_flag("--no-plot", a.no_plot, "with --sweep: do not draw the heat maps")->needs(sweep)->group(sweep_group);
}

}  // namespace

void add_verify_command(CLI::App& app, std::function<int()>& run, CommandContext& context) {
  auto arguments = std::make_shared<VerifyArguments>();
  VerifyArguments& a = *arguments;
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Cross-check a joint law against the closed form, collocation optima, Pontryagin's and the HJB "
      "conditions, the closed-loop arm and its torque budget; a verdict per check. Exit status 0 all "
      "pass, 1 a check failed, 3 unverified.");
  CLI::Option* law = cmd->add_option("--law", a.law, "the law under test (the wrong ones must fail)")
                         ->check(CLI::IsMember(verification_law_names()))
                         ->capture_default_str();
  cmd->add_option("--law-library", a.law_library,
                  "verify the law of this shared library instead (the C ABI of mintime/law_abi.h, "
                  "n = 2: (e, de/dt), m = 1: v)")
      ->excludes(law);
  add_arm_options(*cmd, a.arm);
  add_enum_option(*cmd, "--coriolis", a.coriolis, "the arm's Coriolis vector");
  cmd->add_option("--v-min", a.options.bounds.lower, "lower bound on each v_i, rad/s^2")->capture_default_str();
  cmd->add_option("--v-max", a.options.bounds.upper, "upper bound on each v_i, rad/s^2")->capture_default_str();
  cmd->add_option("--closed-loop-step", a.options.closed_loop_step, "sample step of the double-integrator run, s")
      ->capture_default_str();
  cmd->add_option("--arm-sample-period", a.options.arm_sample_period, "sample period of the closed-loop arm, s")
      ->capture_default_str();
  cmd->add_option("--meshes", a.meshes, "trapezoidal mesh sequence, each twice the last")->capture_default_str();
  cmd->add_option("--hs-intervals", a.options.hermite_simpson_intervals, "Hermite–Simpson intervals")
      ->capture_default_str();
  cmd->add_option("--hjb-grid", a.options.hjb_grid, "HJB grid points per side")->capture_default_str();
  cmd->add_option("--coverage-samples", a.options.coverage_samples,
                  "seeded initial states run closed loop (and as many for HJB) beyond the paper's two; 0: none")
      ->capture_default_str();
  cmd->add_option("--seed", a.options.seed, "seed of the coverage sample (printed and reported)")
      ->check(whole_number())
      ->capture_default_str();
  cmd->add_flag("--no-torque-budget", a.no_torque_budget, "skip the torque-budget solve");
  cmd->add_flag("--json", a.json, "print verdict and checks as JSON");
  cmd->add_option("--report", a.report, "also write a Markdown report here");
  add_sweep_options(*cmd, a);
  add_problem_verify_options(*cmd, a);
  cmd->add_flag("--list-checks", a.list_checks,
                "print every check of both verifiers (name, scope, tolerance rule, what it measures) as a "
                "Markdown table, and exit");
  cmd->callback([&run, &context, arguments, cmd] {
    run = [&context, arguments, cmd] { return run_verify(*arguments, *cmd, context); };
  });
}

}  // namespace mintime::cli
