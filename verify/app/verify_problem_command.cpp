// `mintime verify --problem NAME`: the general verifier (problem_verification.hpp) on a built-in
// problem other than the paper's case, with a built-in law or one loaded from a shared library.

#include <iostream>
#include <sstream>

#include "angle_parse.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "flag_names.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/law_library.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/problem_sweep.hpp"
#include "mintime/torque_feasible_law.hpp"
#include "progress_bar.hpp"
#include "sweep_output.hpp"
#include "verification_laws.hpp"
#include "verify_arguments.hpp"
#include "version.hpp"

namespace mintime::cli {
namespace {

// The general verifier's and its sweep's fields (problem_verification.hpp, problem_sweep.hpp) as flags.
const FlagNames general_flags = {{"closed_loop.sample_period", "--sample-period"},
                                 {"closed_loop.substeps", "--substeps"},
                                 {"gap_tolerance", "--gap-tolerance"},
                                 {"sample_lower", "--sample-lower"},
                                 {"sample_upper", "--sample-upper"},
                                 {"coverage_samples", "--coverage-samples"},
                                 {"hjb_samples", "--hjb-samples"},
                                 {"optimum.trapezoidal_meshes", "--meshes"},
                                 {"optimum.hermite_simpson_intervals", "--hs-intervals"},
                                 {"points", "--sweep-points"},
                                 {"samples", "--sweep-samples"},
                                 {"shard", "--shard"},
                                 {"state_seconds", "--state-timeout"}};

// "a,b,…" as numbers, each finite; InvalidInput naming `field`.
Eigen::VectorXd parse_numbers(const std::string& field, const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) values.push_back(parse_angle(field, item));
  if (values.empty() || (!text.empty() && text.back() == ','))
    throw InvalidInput(field, "'" + text + "'", "must be numbers separated by commas");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// The problem, its law under test and the default box of the coverage sample.
struct Case {
  Problem problem;
  LawUnderTest law;
  Eigen::VectorXd sample_lower, sample_upper;
  std::string law_note;  ///< how a built-in law was fitted to the problem
};

Case double_integrator_case(const VerifyArguments& a, const CommandContext& context) {
  DoubleIntegratorProblemOptions po;
  po.start = {parse_angle("--x1", a.x1), a.x2};
  require_finite("--x2", a.x2);
  po.bounds = checked_bounds(a.options.bounds.lower, a.options.bounds.upper);
  // tf of the closed form's scale: the multi-start's guesses are multiples of it.
  po.final_time_guess = std::max(1e-3, time_to_go(po.start, po.bounds));
  if (po.start.isZero(0.0)) throw InvalidInput("--x1", a.x1, "and --x2 = 0 are the target: nothing to verify");
  Case c{double_integrator_problem(po), {}, Eigen::Vector2d(-4.0, -3.0), Eigen::Vector2d(4.0, 3.0), ""};
  if (context.law)
    c.law = context.law->make(c.problem.state_count(), c.problem.control_count());
  else
    c.law = a.law_library.empty() ? verification_law(a.law, po.bounds)
                                  : LawLibrary::open(a.law_library, "--law-library")->law(2, 1);
  return c;
}

Case arm_torque_case(const VerifyArguments& a, const CommandContext& context) {
  const ArmCaseValues values = to_values(a.arm);
  ArmCase arm;
  arm.arm = values.arm;
  arm.start = values.start;
  arm.target = values.target;
  arm.coriolis = a.coriolis;
  require_between("--tau1-max", a.tau1_max, 1e-3, 1e5, "N*m");
  require_between("--tau2-max", a.tau2_max, 1e-3, 1e5, "N*m");
  const Eigen::Vector2d limit(a.tau1_max, a.tau2_max);
  if ((arm.start - arm.target).isZero(0.0))
    throw InvalidInput("--theta1-start", "the start", "is the target: nothing to verify");
  // The multi-start's guesses are multiples of the double integrator's time at |v| <= 1.
  arm.final_time_guess = 2.0 * std::sqrt((arm.start - arm.target).cwiseAbs().maxCoeff());
  Case c{arm_torque_problem(arm, limit), {}, Eigen::VectorXd(4), Eigen::VectorXd(4), ""};
  c.sample_lower << arm.target - Eigen::Vector2d::Constant(0.5), -0.5, -0.5;
  c.sample_upper << arm.target + Eigen::Vector2d::Constant(0.5), 0.5, 0.5;
  if (context.law) {
    c.law = context.law->make(c.problem.state_count(), c.problem.control_count());
    return c;
  }
  if (!a.law_library.empty()) {
    c.law = LawLibrary::open(a.law_library, "--law-library")->law(4, 2);
    return c;
  }
  // The joint law inside the feedback linearization, with the largest |v| bound U that keeps
  // its own motion within the torque limits.
  const TorqueFeasibleLaw fitted = torque_feasible_law(
      arm, limit, [&](const ControlBounds& b) { return verification_law(a.law, b); },
      a.general.closed_loop.sample_period);
  c.law = fitted.law;
  c.law.name = "feedback-linearized " + a.law;
  std::string note;
  note = printf_string("|v| <= %.6f rad/s^2 keeps |tau| <= 0.99 tau_max (peak %.3f, %.3f N*m)", fitted.acceleration,
                       fitted.peak_torque(0), fitted.peak_torque(1));
  c.law_note = note;
  return c;
}

std::string markdown_report(const ProblemVerification& r, const std::string& law_note) {
  std::ostringstream out;
  out << "# mintime verify: " << to_string(r.verdict) << "\n\nProblem `" << r.problem_name << "`, law under test `"
      << r.law_name << "`" << (law_note.empty() ? "" : " (" + law_note + ")") << ". Random draws from seed "
      << r.options.seed << ". mintime " << mintime_version() << ", Eigen " << eigen_version() << ", "
      << compiler_version() << ".\n\n```\n"
      << format_table(r) << "```\n\n## Checks\n\n"
      << markdown_table(r.checks);
  return out.str();
}

}  // namespace

void add_problem_verify_options(CLI::App& cmd, VerifyArguments& a) {
  const std::string group = "Other problems (--problem)";
  cmd.add_option("--problem", a.problem,
                 "paper: the paper's case (joint double integrators, closed-loop arm, closed form); "
                 "double-integrator or arm-torque: the general verifier against the numerical optimum")
      ->check(CLI::IsMember({"paper", "double-integrator", "arm-torque"}))
      ->capture_default_str()
      ->group(group);
  const auto add = [&](CLI::Option* o) { o->capture_default_str()->group(group); };
  add(cmd.add_option("--x1", a.x1, "double-integrator: initial position e (pi forms accepted); target 0"));
  add(cmd.add_option("--x2", a.x2, "double-integrator: initial velocity"));
  add(cmd.add_option("--tau1-max", a.tau1_max, "arm-torque: |tau1| bound, N*m"));
  add(cmd.add_option("--tau2-max", a.tau2_max, "arm-torque: |tau2| bound, N*m"));
  add(cmd.add_option("--sample-period", a.general.closed_loop.sample_period,
                     "the law's sample period Ts (zero-order hold), s"));
  add(cmd.add_option("--substeps", a.general.closed_loop.substeps, "RK4 steps per sample period"));
  add(cmd.add_option("--gap-tolerance", a.general.gap_tolerance,
                     "largest passing T_law - T*, s; 0: derived, (switches + 1 + rho) Ts"));
  add(cmd.add_option("--sample-lower", a.sample_lower,
                     "lowest corner of the box of sampled initial states, comma-separated (default: per problem)"));
  add(cmd.add_option("--sample-upper", a.sample_upper, "highest corner of that box"));
  add(cmd.add_option("--sweep-points", a.sweep_points,
                     "with --sweep: grid points per state component over the sample box (default 11; "
                     "64 seeded states instead when the state has more than 2 components)"));
  add(cmd.add_option("--sweep-samples", a.sweep_samples,
                     "with --sweep: this many seeded states uniform over the sample box instead of a grid"));
  add(cmd.add_option("--hjb-samples", a.general.hjb_samples,
                     "seeded states for the HJB checks of a claimed time-to-go"));
}

void refuse_general_options(const CLI::App& cmd) {
  for (const char* general : {"--x1", "--x2", "--tau1-max", "--tau2-max", "--sample-period", "--substeps",
                              "--gap-tolerance", "--sample-lower", "--sample-upper", "--hjb-samples", "--sweep-points",
                              "--sweep-samples"})
    if (cmd.count(general) > 0) throw InvalidInput(general, "given", "applies only with --problem other than paper");
}

namespace {

// Options of the paper's case, of a sweep or of another problem, given for this one: refused by
// name rather than ignored.
void refuse_options_not_of(const VerifyArguments& a, const CLI::App& cmd) {
  for (const char* paper_only : {"--no-torque-budget", "--closed-loop-step", "--arm-sample-period", "--hjb-grid",
                                 "--v-min", "--v-max", "--x1-min", "--x1-max", "--x1-points", "--x2-min", "--x2-max",
                                 "--x2-points"}) {
    const bool allowed = a.problem == "double-integrator" && std::string(paper_only).rfind("--v-", 0) == 0;
    if (cmd.count(paper_only) > 0 && !allowed)
      throw InvalidInput(paper_only, "given", "does not apply to --problem " + a.problem);
  }
  for (const char* sweep_only : {"--sweep-points", "--sweep-samples"})
    if (cmd.count(sweep_only) > 0 && !a.sweep) throw InvalidInput(sweep_only, "given", "needs --sweep");
  for (const char* torque_only : {"--tau1-max", "--tau2-max"})
    if (cmd.count(torque_only) > 0 && a.problem != "arm-torque")
      throw InvalidInput(torque_only, "given", "does not apply to --problem " + a.problem);
  for (const char* integrator_only : {"--x1", "--x2"})
    if (cmd.count(integrator_only) > 0 && a.problem != "double-integrator")
      throw InvalidInput(integrator_only, "given", "does not apply to --problem " + a.problem);
}

// The general verifier's options: the command's own, and those the paper's case shares when given.
ProblemVerificationOptions general_options(const VerifyArguments& a, const CLI::App& cmd, const Case& c) {
  ProblemVerificationOptions o = a.general;
  o.seed = a.options.seed;
  if (cmd.count("--meshes") > 0) o.optimum.trapezoidal_meshes = parse_meshes(a.meshes);
  if (cmd.count("--hs-intervals") > 0) o.optimum.hermite_simpson_intervals = a.options.hermite_simpson_intervals;
  if (cmd.count("--coverage-samples") > 0) o.coverage_samples = a.options.coverage_samples;
  o.sample_lower = a.sample_lower.empty() ? c.sample_lower : parse_numbers("--sample-lower", a.sample_lower);
  o.sample_upper = a.sample_upper.empty() ? c.sample_upper : parse_numbers("--sample-upper", a.sample_upper);
  validate_under_flags(general_flags, [&] { validate(o, c.problem.state_count()); });
  return o;
}

// The box is --sample-lower/--sample-upper; each state's checks are those from x0 alone.
int run_problem_sweep_command(const VerifyArguments& a, const CLI::App& cmd, const Case& c,
                              const ProblemVerificationOptions& o, CommandContext& context) {
  const int n = c.problem.state_count();
  ProblemSweepOptions sw{o, a.sweep_points, a.sweep_samples, parse_shard(a.shard), a.workers, a.state_seconds};
  if (cmd.count("--sweep-points") == 0 && sw.samples == 0 && n > 2) sw.samples = 64;  // 11^n is too many
  validate_under_flags(general_flags, [&] { validate(sw, n); });
  const ProblemSweepReport report = run_problem_sweep(c.problem, c.law, sw, terminal_progress("sweep", context));
  const bool whole = sw.shard.count == 1;
  // Heat maps over (x1, x2) only where they are the whole state on a grid.
  const bool plot = whole && !a.no_plot && n == 2 && sw.samples == 0;
  const int status = finish_sweep(sweep_table(report), a.output, plot, a.json, "verify --sweep", context);
  if (!whole && !a.json)
    context.out() << "shard " << a.shard << ": join the shards' sweep.csv files with mintime merge\n";
  return status;
}

// The report printed (and written), and its verdict as the exit status.
int report_problem_verification(const ProblemVerification& report, const Case& c, const VerifyArguments& a,
                                CommandContext& context) {
  if (!a.report.empty()) write_file_atomically(a.report, markdown_report(report, c.law_note));
  context.json = to_json(report);
  context.json["law_note"] = c.law_note;
  if (a.json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    if (!c.law_note.empty()) context.out() << "law: " << c.law_note << "\n";
    context.out() << format_table(report);
  }
  if (report.verdict == CheckStatus::Fail) {
    context.err() << "mintime: verification failed:";
    for (const Check& k : report.checks)
      if (k.status == CheckStatus::Fail) context.err() << " " << k.name;
    context.err() << "\n";
    return exit_check_failed;
  }
  if (report.verdict == CheckStatus::Unverified) {
    context.err() << "mintime: unverified: the optimum was not found and certified by both methods, or a check could "
                     "not be made\n";
    return exit_solver_failed;
  }
  return exit_ok;
}

}  // namespace

int run_problem_verify(const VerifyArguments& a, const CLI::App& cmd, CommandContext& context) {
  refuse_options_not_of(a, cmd);
  const Case c = a.problem == "double-integrator" ? double_integrator_case(a, context) : arm_torque_case(a, context);
  const ProblemVerificationOptions o = general_options(a, cmd, c);
  const int n = c.problem.state_count();
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0(i) = c.problem.bounds.initial[static_cast<std::size_t>(i)].lower;
  if (context.law) require_law_fits(c.law, x0, c.problem.control_count(), "--law", "'" + c.law.name + "'");
  if (!a.law_library.empty()) require_law_fits(c.law, x0, c.problem.control_count(), "--law-library", a.law_library);
  if (a.sweep) return run_problem_sweep_command(a, cmd, c, o, context);
  return report_problem_verification(verify_problem(c.problem, c.law, o), c, a, context);
}

}  // namespace mintime::cli
