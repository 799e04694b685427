// A verify request validated and run: the paper's case, or another problem by the general
// verifier, once or as a sweep; its files and its JSON.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "atomic_file.hpp"
#include "flag_names.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/law_library.hpp"
#include "mintime/law_mutants.hpp"
#include "mintime/optimal_replay_law.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/problem_sweep.hpp"
#include "mintime/torque_feasible_law.hpp"
#include "mintime/verification_laws.hpp"
#include "mintime/verify_request.hpp"
#include "process_pool.hpp"
#include "verify_outcome_wire.hpp"

namespace mintime {
namespace {

using R = VerifyRequest;

// Options of one group given without what the group needs: refused by name rather than ignored.
void refuse_conflicts(const R& r) {
  if (is_given(r, "law") && is_given(r, "law_library"))
    throw InvalidInput("law_library", "given", "excludes " + option_reference("law"));
  if (r.sweep && !r.report.empty()) throw InvalidInput("report", "given", "excludes " + option_reference("sweep"));
  // A general problem's coverage sample runs in worker processes too.
  const auto needs_sweep = [&](const std::string& name) {
    return name != "sweep" && !(name == "workers" && (r.problem != "paper" || r.front_end_problem));
  };
  for (const RequestOption<R>& o : verify_options())
    if (o.group == verify_sweep_group && needs_sweep(o.name) && !r.sweep && is_given(r, o.name))
      throw InvalidInput(o.name, "given", "needs " + option_reference("sweep"));
  if (r.front_end_law && !r.front_end_law->survives_fork && r.sweep)
    throw InvalidInput("law", "'" + r.front_end_law->name + "'",
                       "is a law of this process, which a sweep's worker processes cannot call: sweep a built-in "
                       "law or a " + option_reference("law_library"));
}

// The bounds on v, validated under the options' names.
ControlBounds checked_bounds(const ControlBounds& bounds) {
  validate_under_options({{"lower", "v_min"}, {"upper", "v_max"}}, [&] { validate(bounds); });
  require_acceleration_scales(bounds);
  return bounds;
}

// Where the request's law library runs and how long a call of it may take: law_timeout, or the
// sample period the law is verified at, at least 1 ms (the paper's case: the larger of its two).
LawLibraryOptions library_options(const R& r) {
  LawLibraryOptions o;
  o.in_process = r.law_in_process;
  const bool paper = r.problem == "paper" && !r.front_end_problem;
  const double Ts = paper ? std::max(r.paper.arm_sample_period, r.paper.closed_loop_step)
                          : r.general.closed_loop.sample_period;
  o.call_seconds = r.law_timeout > 0.0 ? r.law_timeout : std::max(1e-3, Ts);
  o.hang_seconds = o.in_process ? 0.0 : std::max(1.0, 2.0 * o.call_seconds);
  return o;
}

// The law under test for n states and m controls: the front end's, the library's or a built-in
// one fitted to `bounds`.
LawUnderTest law_under_test(const R& r, const ControlBounds& bounds, int n, int m) {
  if (r.front_end_law) return r.front_end_law->make(n, m);
  if (!r.law_library.empty()) return LawLibrary::open(r.law_library, "law_library", library_options(r))->law(n, m);
  return verification_law(r.law, bounds);
}

// The law of the request made for bounds believed `scale` times `bounds`: the law itself at 1, the
// switching curve of the believed bounds (its control at the true ones) otherwise.
LawForBounds joint_law_for_bounds(const R& r, const ControlBounds& bounds, int n, int m) {
  return [&r, bounds, n, m](double scale) {
    if (scale == 1.0) return law_under_test(r, bounds, n, m);
    if (r.front_end_law || !r.law_library.empty() || r.law != "switching-curve")
      throw InvalidInput("mutant", "'" + r.mutant + "'",
                         "makes the law for misstated bounds: it needs {law} switching-curve or optimal-replay");
    return joint_law_under_test(r.law, make_scaled_curve_law(bounds, 1.0 / scale));
  };
}

// The request's mutant of the law law_for_bounds(1) (itself for "none") on a problem with this
// target and control box.
LawUnderTest with_mutant(const R& r, const LawForBounds& law_for_bounds, const Eigen::VectorXd& target,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  return law_mutant(*parse_enum<MutantKind>(r.mutant), law_for_bounds, target, lower, upper);
}

// A joint law's mutant: target (0, 0), the box of v.
LawUnderTest joint_law_with_mutant(const R& r, const ControlBounds& bounds) {
  return with_mutant(r, joint_law_for_bounds(r, bounds, 2, 1), Eigen::Vector2d::Zero(),
                     Eigen::VectorXd::Constant(1, bounds.lower), Eigen::VectorXd::Constant(1, bounds.upper));
}

// A general problem's target (a free final component: 0, or the nearest end of its range) and
// control box, as a mutant needs them.
Eigen::VectorXd target_of(const Problem& p) {
  Eigen::VectorXd x(p.state_count());
  for (int i = 0; i < p.state_count(); ++i) {
    const BoundaryCondition& c = p.bounds.final[static_cast<std::size_t>(i)];
    x(i) = std::clamp(0.0, c.lower, c.upper);
  }
  return x;
}

// A general problem's law `law_for_bounds(1)` with the request's mutant.
LawUnderTest problem_law_with_mutant(const R& r, const Problem& p, const LawForBounds& law_for_bounds) {
  Eigen::VectorXd lower(p.control_count()), upper(p.control_count());
  for (int j = 0; j < p.control_count(); ++j) {
    lower(j) = p.bounds.controls[static_cast<std::size_t>(j)].lower;
    upper(j) = p.bounds.controls[static_cast<std::size_t>(j)].upper;
  }
  return with_mutant(r, law_for_bounds, target_of(p), lower, upper);
}

// optimal-replay on `p`, for bounds believed `scale` times its own the optimum of those bounds.
LawUnderTest replay_with_mutant(const R& r, const Problem& p) {
  const double Ts = r.general.closed_loop.sample_period;
  return problem_law_with_mutant(r, p, [&](double scale) {
    Problem believed = p;
    for (Bound& b : believed.bounds.controls) b = {scale * b.lower, scale * b.upper};
    return optimal_replay_law(r.law, believed, Ts);
  });
}

// A law handed over without declared sizes gives a control at x0, or does not fit (InvalidInput).
void require_handed_law_fits(const R& r, const LawUnderTest& law, const Eigen::VectorXd& x0, int m) {
  if (r.front_end_law) require_law_fits(law, x0, m, "law", "'" + law.name + "'");
  if (!r.law_library.empty()) require_law_fits(law, x0, m, "law_library", r.law_library);
}

// The paper's case, validated under the options' names, with the law under test.
VerificationOptions paper_verification_options(const R& r) {
  VerificationOptions o = r.paper;
  require_arm_scales(o.arm_case.arm);
  require_angle_scales(o.arm_case.start, o.arm_case.target);
  o.bounds = checked_bounds(o.bounds);
  o.torque_budget = !r.no_torque_budget;
  // The joint law: n = 2 (e, de/dt), m = 1 (v), each joint and run with a state of its own.
  o.law = joint_law_with_mutant(r, o.bounds);
  // Before validate, which makes the law: a law handed over that cannot be made is named as such.
  if (r.front_end_law)
    require_handed_law_fits(r, o.law, Eigen::Vector2d(o.arm_case.start(0) - o.arm_case.target(0), 0.0), 1);
  validate_under_options({{"trapezoidal_meshes", "meshes"},
                          {"hermite_simpson_intervals", "hs_intervals"},
                          {"closed_loop_step", "closed_loop_step"},
                          {"arm_sample_period", "arm_sample_period"},
                          {"hjb_grid", "hjb_grid"},
                          {"coverage_samples", "coverage_samples"},
                          {"arm_case.start[0]", "theta1_start"},
                          {"arm_case.start[1]", "theta2_start"}},
                         [&] { validate(o); });
  return o;
}

// The paper's sweep over the grid of (e, de/dt), or its shard.
VerifyOutcome paper_sweep(const R& r, const VerificationOptions& o, const ProgressCallback& progress) {
  const SweepOptions s{o, r.grid, parse_shard(r.shard, "shard"), r.workers, r.state_timeout};
  validate_under_options({{"x1_min", "x1_min"},
                          {"x1_max", "x1_max"},
                          {"x2_min", "x2_min"},
                          {"x2_max", "x2_max"},
                          {"x1_points", "x1_points"},
                          {"x2_points", "x2_points"},
                          {"state_seconds", "state_timeout"}},
                         [&] { validate(s); });
  VerifyOutcome outcome;
  outcome.sweep = sweep_table(run_sweep(s, progress));
  outcome.whole_sweep = s.shard.count == 1;
  outcome.heat_maps = outcome.whole_sweep && !r.no_plot;
  return outcome;
}

// Options of the general verifier given for the paper's case: refused by name rather than ignored.
void refuse_general_options(const R& r) {
  for (const char* general : {"x1", "x2", "tau1_max", "tau2_max", "sample_period", "substeps", "gap_tolerance",
                              "sample_lower", "sample_upper", "hjb_samples", "sweep_points", "sweep_samples"})
    if (is_given(r, general))
      throw InvalidInput(general, "given", "applies only with " + option_reference("problem") + " other than paper");
}

// A general sweep's own options given without a sweep: refused by name.
void refuse_sweep_only_without_sweep(const R& r) {
  for (const char* sweep_only : {"sweep_points", "sweep_samples"})
    if (is_given(r, sweep_only) && !r.sweep)
      throw InvalidInput(sweep_only, "given", "needs " + option_reference("sweep"));
}

// Options of the paper's case, of a sweep or of another problem, given for this one: refused by
// name rather than ignored.
void refuse_options_not_of(const R& r) {
  const std::string what = "does not apply to " + option_reference("problem") + " " + r.problem;
  for (const char* paper_only : {"no_torque_budget", "closed_loop_step", "arm_sample_period", "hjb_grid", "v_min",
                                 "v_max", "x1_min", "x1_max", "x1_points", "x2_min", "x2_max", "x2_points"}) {
    const bool allowed = r.problem == "double-integrator" && std::string(paper_only).rfind("v_", 0) == 0;
    if (is_given(r, paper_only) && !allowed) throw InvalidInput(paper_only, "given", what);
  }
  refuse_sweep_only_without_sweep(r);
  for (const char* torque_only : {"tau1_max", "tau2_max"})
    if (is_given(r, torque_only) && r.problem != "arm-torque") throw InvalidInput(torque_only, "given", what);
  for (const char* integrator_only : {"x1", "x2"})
    if (is_given(r, integrator_only) && r.problem != "double-integrator")
      throw InvalidInput(integrator_only, "given", what);
  for (const char* arm_only : {"m1", "m2", "l1", "l2", "g", "theta1_start", "theta2_start", "theta1_target",
                               "theta2_target", "coriolis"})
    if (is_given(r, arm_only) && r.problem == "double-integrator") throw InvalidInput(arm_only, "given", what);
}

// A front end's problem: the options of the built-in problems are refused by name (v_min and
// v_max remain, the bounds a built-in joint law is made for).
void refuse_built_in_problem_options(const R& r) {
  const std::string what = "does not apply to a problem of your own, whose Problem holds its model and bounds";
  for (const char* built_in : {"problem", "x1", "x2", "tau1_max", "tau2_max", "m1", "m2", "l1", "l2", "g",
                               "theta1_start", "theta2_start", "theta1_target", "theta2_target", "coriolis",
                               "no_torque_budget", "closed_loop_step", "arm_sample_period", "hjb_grid", "x1_min",
                               "x1_max", "x1_points", "x2_min", "x2_max", "x2_points"})
    if (is_given(r, built_in)) throw InvalidInput(built_in, "given", what);
  refuse_sweep_only_without_sweep(r);
}

// A problem other than the paper's case, its law under test and the default box of the coverage sample.
struct GeneralCase {
  Problem problem;
  LawUnderTest law;
  Eigen::VectorXd sample_lower, sample_upper;
  std::string law_note;  ///< how a built-in law was fitted to the problem
};

GeneralCase double_integrator_case(const R& r) {
  DoubleIntegratorProblemOptions po;
  po.start = {r.x1, r.x2};
  po.bounds = checked_bounds(r.paper.bounds);
  // tf of the closed form's scale: the multi-start's guesses are multiples of it.
  po.final_time_guess = std::max(1e-3, time_to_go(po.start, po.bounds));
  if (!(po.final_time_guess <= po.final_time_max))
    throw InvalidInput("x1", format_value(r.x1),
                       "and " + option_reference("x2") + " = " + format_value(r.x2) + " take " +
                           format_value(po.final_time_guess) + " s to the target at the bounds, beyond the final-time "
                           "bound " + format_value(po.final_time_max) + " s");
  if (po.start.isZero(0.0))
    throw InvalidInput("x1", format_value(r.x1),
                       "and " + option_reference("x2") + " = 0 are the target: nothing to verify");
  GeneralCase c{double_integrator_problem(po), {}, Eigen::Vector2d(-4.0, -3.0), Eigen::Vector2d(4.0, 3.0), ""};
  c.law = r.law == "optimal-replay" && !r.front_end_law && r.law_library.empty()
              ? replay_with_mutant(r, c.problem)
              : joint_law_with_mutant(r, po.bounds);
  return c;
}

// The arm's case of the paper's options (arm, start, target, Coriolis) with the torque limits.
ArmCase torque_arm_case(const R& r) {
  ArmCase arm = r.paper.arm_case;
  require_arm_scales(arm.arm);
  require_angle_scales(arm.start, arm.target);
  require_between("tau1_max", r.tau1_max, 1e-3, 1e5, "N*m");
  require_between("tau2_max", r.tau2_max, 1e-3, 1e5, "N*m");
  if ((arm.start - arm.target).isZero(0.0))
    throw InvalidInput("theta1_start", "the start", "is the target: nothing to verify");
  // The multi-start's guesses are multiples of the double integrator's time at |v| <= 1.
  arm.final_time_guess = 2.0 * std::sqrt((arm.start - arm.target).cwiseAbs().maxCoeff());
  return arm;
}

// The built-in law, made for joint bounds believed `scale` times those it is fitted to, fitted to
// the torque limits; InvalidInput naming both limits when none fits.
TorqueFeasibleLaw fitted_law(const R& r, const ArmCase& arm, const Eigen::Vector2d& limit, double scale) {
  try {
    return torque_feasible_law(
        arm, limit, [&](const ControlBounds& b) { return joint_law_for_bounds(r, b, 2, 1)(scale); },
        r.general.closed_loop.sample_period);
  } catch (const InvalidInput& e) {
    if (e.field() != "torque_limit") throw;
    throw InvalidInput(option_reference("tau1_max") + ", " + option_reference("tau2_max"), e.value(), e.requirement());
  }
}

GeneralCase arm_torque_case(const R& r) {
  const ArmCase arm = torque_arm_case(r);
  const Eigen::Vector2d limit(r.tau1_max, r.tau2_max);
  GeneralCase c{arm_torque_problem(arm, limit), {}, Eigen::VectorXd(4), Eigen::VectorXd(4), ""};
  c.sample_lower << arm.target - Eigen::Vector2d::Constant(0.5), -0.5, -0.5;
  c.sample_upper << arm.target + Eigen::Vector2d::Constant(0.5), 0.5, 0.5;
  if (r.front_end_law || !r.law_library.empty()) {
    c.law = problem_law_with_mutant(r, c.problem, joint_law_for_bounds(r, {}, 4, 2));
    return c;
  }
  if (r.law == "optimal-replay") {
    c.law = replay_with_mutant(r, c.problem);
    c.law_note = "the refined optimum from each run's first state, played back as its mean over each sample period";
    return c;
  }
  // The joint law inside the feedback linearization, with the largest |v| bound U that keeps
  // its own motion within the torque limits.
  const TorqueFeasibleLaw fitted = fitted_law(r, arm, limit, 1.0);
  c.law = problem_law_with_mutant(r, c.problem, [&](double scale) {
    LawUnderTest law = scale == 1.0 ? fitted.law : fitted_law(r, arm, limit, scale).law;
    law.name = "feedback-linearized " + r.law;
    return law;
  });
  c.law_note = printf_string("|v| <= %.6f rad/s^2 keeps |tau| <= 0.99 tau_max (peak %.3f, %.3f N*m)",
                             fitted.acceleration, fitted.peak_torque(0), fitted.peak_torque(1));
  return c;
}

// A front end's problem; its coverage box, unless given, derived from its optimum.
GeneralCase front_end_case(const R& r) {
  GeneralCase c{r.front_end_problem->problem, {}, {}, {}, ""};
  if (r.law == "optimal-replay" && !r.front_end_law && r.law_library.empty()) {
    c.law = replay_with_mutant(r, c.problem);
    c.law_note = "the refined optimum from each run's first state, played back as its mean over each sample period";
    return c;
  }
  const ControlBounds bounds = checked_bounds(r.paper.bounds);  // a built-in joint law's
  c.law = problem_law_with_mutant(r, c.problem,
                                  joint_law_for_bounds(r, bounds, c.problem.state_count(), c.problem.control_count()));
  return c;
}

// The general verifier's and its sweep's fields (problem_verification.hpp, problem_sweep.hpp) as options.
const FlagNames general_fields = {{"closed_loop.sample_period", "sample_period"},
                                  {"closed_loop.substeps", "substeps"},
                                  {"gap_tolerance", "gap_tolerance"},
                                  {"sample_lower", "sample_lower"},
                                  {"sample_upper", "sample_upper"},
                                  {"coverage_samples", "coverage_samples"},
                                  {"hjb_samples", "hjb_samples"},
                                  {"optimum.trapezoidal_meshes", "meshes"},
                                  {"optimum.hermite_simpson_intervals", "hs_intervals"},
                                  {"points", "sweep_points"},
                                  {"samples", "sweep_samples"},
                                  {"state_seconds", "state_timeout"}};

// The general verifier's options: its own, and those the paper's case shares when given.
ProblemVerificationOptions general_options(const R& r, const GeneralCase& c) {
  ProblemVerificationOptions o = r.general;
  o.seed = r.paper.seed;
  if (is_given(r, "meshes")) o.optimum.trapezoidal_meshes = r.paper.trapezoidal_meshes;
  if (is_given(r, "hs_intervals")) o.optimum.hermite_simpson_intervals = r.paper.hermite_simpson_intervals;
  if (is_given(r, "coverage_samples")) o.coverage_samples = r.paper.coverage_samples;
  const auto vector = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  o.sample_lower = r.sample_lower.empty() ? c.sample_lower : Eigen::VectorXd(vector(r.sample_lower));
  o.sample_upper = r.sample_upper.empty() ? c.sample_upper : Eigen::VectorXd(vector(r.sample_upper));
  // A front end's own law that does not survive a fork runs in this process only.
  o.workers = r.front_end_law && !r.front_end_law->survives_fork ? 1 : r.workers;
  validate_under_options(general_fields, [&] { validate(o, c.problem.state_count()); });
  return o;
}

// A problem's sweep over its sample box, each state's checks those from x0 alone.
VerifyOutcome problem_sweep(const R& r, const GeneralCase& c, const ProblemVerificationOptions& o,
                            const ProgressCallback& progress) {
  const int n = c.problem.state_count();
  ProblemSweepOptions sw{o, r.sweep_points, r.sweep_samples, parse_shard(r.shard, "shard"), r.workers, r.state_timeout};
  if (!is_given(r, "sweep_points") && sw.samples == 0 && n > 2) sw.samples = 64;  // 11^n is too many
  validate_under_options(general_fields, [&] { validate(sw, n); });
  VerifyOutcome outcome;
  outcome.sweep = sweep_table(run_problem_sweep(c.problem, c.law, sw, progress));
  outcome.whole_sweep = sw.shard.count == 1;
  // Heat maps over (x1, x2) only where they are the whole state on a grid.
  outcome.heat_maps = outcome.whole_sweep && !r.no_plot && n == 2 && sw.samples == 0;
  return outcome;
}

// The general verifier on a problem other than the paper's case.
VerifyOutcome run_general(const R& r, const ProgressCallback& progress) {
  if (r.front_end_problem) {
    refuse_built_in_problem_options(r);
  } else {
    refuse_options_not_of(r);
  }
  const GeneralCase c = r.front_end_problem            ? front_end_case(r)
                        : r.problem == "double-integrator" ? double_integrator_case(r)
                                                           : arm_torque_case(r);
  const ProblemVerificationOptions o = general_options(r, c);
  const int n = c.problem.state_count();
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0(i) = c.problem.bounds.initial[static_cast<std::size_t>(i)].lower;
  require_handed_law_fits(r, c.law, x0, c.problem.control_count());
  if (r.sweep) return problem_sweep(r, c, o, progress);
  VerifyOutcome outcome;
  outcome.problem = verify_problem(c.problem, c.law, o);
  outcome.law_note = c.law_note;
  return outcome;
}

// The request run in this process.
VerifyOutcome run_verify_here(const R& r, const ProgressCallback& progress) {
  if (r.problem != "paper" || r.front_end_problem) return run_general(r, progress);
  refuse_general_options(r);
  const VerificationOptions o = paper_verification_options(r);
  if (r.sweep) return paper_sweep(r, o, progress);
  VerifyOutcome outcome;
  outcome.paper = verify(o);
  return outcome;
}

// The options of a law library given without one, or out of range: refused by name.
void refuse_law_library_options(const R& r) {
  for (const char* library_only : {"law_timeout", "law_in_process"})
    if (is_given(r, library_only) && r.law_library.empty())
      throw InvalidInput(library_only, "given", "needs " + option_reference("law_library"));
  if (!(r.law_timeout >= 0.0 && r.law_timeout <= 1e6))
    throw InvalidInput("law_timeout", format_value(r.law_timeout), "must be between 0 (derived) and 1e6 s");
}

// The law's host process ended before the verification did (`how`), or its law failed outside
// a closed-loop run: the check law.host, failed (unverified where the host was stopped from
// outside), in the report of the request's kind; a sweep's host is a NumericalFailure.
VerifyOutcome host_failure_outcome(const R& r, const std::string& detail, CheckStatus status) {
  if (r.sweep) throw NumericalFailure(detail);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string law = "library:" + r.law_library;
  VerifyOutcome outcome;
  if (r.problem == "paper" && !r.front_end_problem) {
    VerificationReport report{r.paper, {}, {}, status};
    report.options.law = {law, {}, {}};
    report.options.torque_budget = !r.no_torque_budget;
    report.shared_checks = {catalog_check(Verifier::PaperCase, "law.host", status, nan, nan, detail)};
    outcome.paper = std::move(report);
    return outcome;
  }
  ProblemVerification report;
  report.problem_name = r.problem;
  report.law_name = law;
  report.options = r.general;
  report.options.seed = r.paper.seed;
  report.optimum_time = nan;
  report.coverage = "not run: the verification did not complete";
  report.checks = {catalog_check(Verifier::General, "law.host", status, nan, nan, detail)};
  report.verdict = status;
  outcome.problem = std::move(report);
  return outcome;
}

// The request run in a law host process, the only one that loads the library: its file is
// checked here first (exit 2 before any process starts), what the law prints goes to stderr, and
// its outcome comes back typed (verify_outcome_wire.hpp), or how the host ended.
VerifyOutcome run_in_law_host(const R& r, const ProgressCallback& progress) {
  (void)LawLibrary::open(r.law_library, "law_library");
  JobBudget budget;
  budget.own_process = true;
  budget.lost = [](const LostJob& lost) { return std::string(lost.from_outside ? "K" : "D") + lost.how; };
  const std::string result = run_in_processes(
      1, 1,
      [&](std::size_t) -> std::string {
        ::dup2(STDERR_FILENO, STDOUT_FILENO);  // stdout carries mintime's output alone
        try {
          return "O" + detail::encode_verify_outcome(run_verify_here(r, progress));
        } catch (const LawFailure& e) {
          return "L" + std::string(e.what());
        }
      },
      {}, budget).at(0);
  const std::string rest = result.substr(1);
  if (result[0] == 'O') return detail::decode_verify_outcome(rest, r);
  if (result[0] == 'L')
    return host_failure_outcome(r, "the law failed outside a closed-loop run: " + rest, CheckStatus::Fail);
  return host_failure_outcome(r, "the law's host process " + rest,
                              result[0] == 'K' ? CheckStatus::Unverified : CheckStatus::Fail);
}

}  // namespace

VerifyOutcome run_verify(const VerifyRequest& r, const ProgressCallback& progress) {
  refuse_conflicts(r);
  refuse_law_library_options(r);
  if (!r.law_library.empty() && !r.law_in_process) return run_in_law_host(r, progress);
  return run_verify_here(r, progress);
}

CheckStatus verdict(const VerifyOutcome& outcome) {
  if (outcome.paper) return outcome.paper->verdict;
  if (outcome.problem) return outcome.problem->verdict;
  return summarize(*outcome.sweep).verdict;
}

std::string write_verify_files(const VerifyOutcome& outcome, const VerifyRequest& request) {
  if (outcome.sweep) return write_sweep_files(*outcome.sweep, request.output, outcome.heat_maps);
  if (request.report.empty()) return "";
  write_file_atomically(request.report, outcome.paper ? markdown_report(*outcome.paper)
                                                      : markdown_report(*outcome.problem, outcome.law_note));
  return "";
}

nlohmann::json to_json(const VerifyOutcome& outcome, const std::string& sweep_csv) {
  if (outcome.paper) return to_json(*outcome.paper);
  if (outcome.sweep)
    return to_json(summarize(*outcome.sweep), outcome.sweep->parameters, sweep_csv, "verify --sweep");
  nlohmann::json j = to_json(*outcome.problem);
  j["law_note"] = outcome.law_note;
  return j;
}

}  // namespace mintime
