#include "mintime/solve_request.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "flag_names.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/dubins_car_problem.hpp"
#include "mintime/error.hpp"

namespace mintime {
namespace {

using R = SolveRequest;
using Option = RequestOption<R>;
namespace value = option_value;
using options::angle;
using options::choice;
using options::integer;
using options::number;

// The problem, its transcription and each problem's own options.
std::vector<Option> problem_options() {
  Option problem{"problem", OptionKind::Choice, "the problem",
                 {"double-integrator", "arm-acceleration", "arm-torque", "dubins-car"}, "double-integrator", {}, {}};
  problem.set = [choices = problem.choices](R& r, const OptionValue& v) {
    r.problem = value::one_of("problem", v, choices);
  };
  const std::vector<Option> first = {
      problem,
      choice<R, CollocationMethod>("method", "the transcription", [](auto& r) -> auto& { return r.method; }),
      integer<R>("intervals", "mesh intervals N", [](auto& r) -> auto& { return r.intervals; }),
      angle<R>("x1", "double integrator: initial position (pi forms accepted); target 0", "pi",
            [](auto& r) -> auto& { return r.x1; }),
      number<R>("x2", "double integrator: initial velocity", [](auto& r) -> auto& { return r.x2; }),
      number<R>("v_min", "lower bound on u (double integrator) or on each joint acceleration",
             [](auto& r) -> auto& { return r.v_min; }),
      number<R>("v_max", "upper bound on u or on each joint acceleration", [](auto& r) -> auto& { return r.v_max; }),
  };
  const std::vector<Option> arm = options::arm_case<R>([](auto& r) -> auto& { return r.arm; },
                                                       [](auto& r) -> auto& { return r.start; },
                                                       [](auto& r) -> auto& { return r.target; });
  return joined<R>({first, arm, {
      choice<R, CoriolisModel>("coriolis", "arm: the Coriolis vector of the model",
                            [](auto& r) -> auto& { return r.coriolis; }),
      choice<R, ArmJoints>("joints", "arm-acceleration: which joints must reach their targets",
                        [](auto& r) -> auto& { return r.joints; }),
      number<R>("tau1_max", "arm-torque: |tau1| bound, N*m", [](auto& r) -> auto& { return r.tau1_max; }),
      number<R>("tau2_max", "arm-torque: |tau2| bound, N*m", [](auto& r) -> auto& { return r.tau2_max; }),
      number<R>("target_x", "dubins-car: the point to reach, x", [](auto& r) -> auto& { return r.target_x; }),
      number<R>("target_y", "dubins-car: the point to reach, y", [](auto& r) -> auto& { return r.target_y; }),
      number<R>("turning_rate_max", "dubins-car: |omega| bound, rad/s",
             [](auto& r) -> auto& { return r.turning_rate_max; }),
  }});
}

// The final-time guesses, Ipopt's options and the refinement.
std::vector<Option> solver_options() {
  Option guesses{"tf_guess", OptionKind::NumberList,
                 "final-time guesses, comma-separated: one solve each, the best converged kept (default 1 for "
                 "the double integrator, whose optimum is unique; 1,0.5,0.25,2 for the others, whose collocation "
                 "optima are local)",
                 {}, "", {}, {}};
  guesses.set = [](R& r, const OptionValue& v) { r.tf_guess = value::numbers("tf_guess", v); };
  Option options_file{"ipopt_options", OptionKind::File,
                      "an Ipopt options file (name value per line) read after mintime's options, so its values "
                      "win; none by default, not even ./ipopt.opt",
                      {}, "", {}, {}};
  options_file.set = [](R& r, const OptionValue& v) {
    const std::string path = value::text("ipopt_options", v);
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
      throw InvalidInput("ipopt_options", "'" + path + "'", "is not a file that exists");
    r.ipopt.options_file = path;
  };
  const Option refine = options::flag<R>(
      "refine",
      "refine the switching times of a bang-bang optimum to near rounding and check Pontryagin's conditions on "
      "it; exit 1 when they fail, 3 when the refinement does not apply or fails",
      [](auto& r) -> auto& { return r.refine; });
  return {
      guesses,
      number<R>("tf_max", "upper bound on the final time, s", [](auto& r) -> auto& { return r.tf_max; }),
      number<R>("tolerance", "Ipopt tol", [](auto& r) -> auto& { return r.ipopt.tolerance; }),
      integer<R>("max_iterations", "Ipopt max_iter", [](auto& r) -> auto& { return r.ipopt.max_iterations; }),
      number<R>("max_seconds",
             "wall-clock budget of each final-time guess's solve, s (0: none); past it the solve is unconverged",
             [](auto& r) -> auto& { return r.ipopt.max_wall_seconds; }),
      integer<R>("ipopt_print_level", "Ipopt print_level (0 to 12)", [](auto& r) -> auto& { return r.ipopt.print_level; }),
      choice<R, LinearSolver>("linear_solver",
                           "sparse LDL^T of the KKT systems: mintime's multifrontal solver (through Ipopt's MA27 "
                           "interface) or Debian's MUMPS",
                           [](auto& r) -> auto& { return r.ipopt.linear.solver; }),
      choice<R, MumpsOrdering>("mumps_ordering", "MUMPS ordering (amd is reproducible), with --linear-solver mumps",
                            [](auto& r) -> auto& { return r.ipopt.linear.mumps_ordering; }),
      choice<R, MuStrategy>("mu_strategy", "Ipopt mu_strategy", [](auto& r) -> auto& { return r.ipopt.mu_strategy; }),
      choice<R, MuOracle>("mu_oracle",
                       "Ipopt mu_oracle for adaptive mu; automatic: probing for linear dynamics (the double "
                       "integrator), quality-function otherwise",
                       [](auto& r) -> auto& { return r.ipopt.mu_oracle; }),
      options_file,
      choice<R, StartStrategy>("start",
                            "direct, feasible-first (fixed-tf feasibility, tf grown until feasible), or direct then "
                            "feasible-first on failure",
                            [](auto& r) -> auto& { return r.ipopt.start.strategy; }),
      number<R>("bound_relax_factor",
             "Ipopt bound_relax_factor: bounds relaxed by this factor before the solve (Ipopt's own default 1e-8 "
             "shortens a bang-bang tf by about as much)",
             [](auto& r) -> auto& { return r.ipopt.bound_relax_factor; }),
      refine,
  };
}

}  // namespace

const std::vector<RequestOption<SolveRequest>>& solve_options() {
  static const std::vector<Option> table = joined<R>({problem_options(), solver_options()});
  return table;
}

void set_solve_option(SolveRequest& request, const std::string& name, const OptionValue& value) {
  set_option(solve_options(), request, name, value, "solve");
}

std::vector<double> final_time_guesses(const SolveRequest& r) {
  if (!r.tf_guess.empty()) return r.tf_guess;
  if (r.front_end_problem) return {r.front_end_problem->problem.initial_guess.final_time};
  // A collocation optimum is local: where there is no closed form, several starts (docs/solvers.md).
  return r.problem == "double-integrator" ? std::vector<double>{1.0} : std::vector<double>{1.0, 0.5, 0.25, 2.0};
}

namespace {

// Options of another problem are refused by name rather than ignored.
void refuse_other_problems_options(const SolveRequest& r) {
  const std::string what = "does not apply to " + option_reference("problem") + " " + r.problem;
  const auto refuse = [&](std::initializer_list<const char*> names) {
    for (const char* name : names)
      if (is_given(r, name)) throw InvalidInput(name, "given", what);
  };
  const bool arm = r.problem == "arm-acceleration" || r.problem == "arm-torque";
  if (r.problem != "double-integrator") refuse({"x1", "x2"});
  if (r.problem != "dubins-car") refuse({"target_x", "target_y", "turning_rate_max"});
  if (r.problem != "arm-torque") refuse({"tau1_max", "tau2_max"});
  if (r.problem != "arm-acceleration") refuse({"joints"});
  if (!arm)
    refuse({"m1", "m2", "l1", "l2", "g", "theta1_start", "theta2_start", "theta1_target", "theta2_target", "coriolis"});
  if (r.problem == "dubins-car" || r.problem == "arm-torque") refuse({"v_min", "v_max"});
}

// The fields of the transcription, the problems' guesses, IpoptOptions and solve_multistart as options.
const FlagNames solver_fields = {{"intervals", "intervals"},
                                 {"final_time_guesses", "tf_guess"},
                                 {"initial_guess.final_time", "tf_guess"},
                                 {"final_time_max", "tf_max"},
                                 {"tolerance", "tolerance"},
                                 {"max_iterations", "max_iterations"},
                                 {"max_wall_seconds", "max_seconds"},
                                 {"print_level", "ipopt_print_level"},
                                 {"bound_relax_factor", "bound_relax_factor"},
                                 {"options_file", "ipopt_options"}};

// Each built-in problem's fields as options (its builder validates them).
const FlagNames double_integrator_fields = {
    {"start[0]", "x1"}, {"start[1]", "x2"}, {"bounds.lower", "v_min"}, {"bounds.upper", "v_max"}};
const FlagNames dubins_car_fields = {
    {"target[0]", "target_x"}, {"target[1]", "target_y"}, {"turning_rate_max", "turning_rate_max"}};
const FlagNames arm_acceleration_fields = {{"acceleration.lower", "v_min"}, {"acceleration.upper", "v_max"}};
const FlagNames arm_torque_fields = {{"torque_limit[0]", "tau1_max"}, {"torque_limit[1]", "tau2_max"}};

// The arm's case, its physical scales checked.
ArmCase arm_case(const SolveRequest& r, double tf_guess) {
  require_arm_scales(r.arm);
  require_angle_scales(r.start, r.target);
  return {r.arm, r.coriolis, r.start, r.target, tf_guess, r.tf_max};
}

// An arm problem and what its report names.
Problem build_arm(const SolveRequest& r, double tf_guess, SolveReport& report) {
  const ArmCase c = arm_case(r, tf_guess);
  report.parameters = {{"m1", c.arm.m1},
                       {"m2", c.arm.m2},
                       {"l1", c.arm.l1},
                       {"l2", c.arm.l2},
                       {"g", c.arm.g},
                       {"coriolis", to_string(r.coriolis)},
                       {"start", {c.start(0), c.start(1)}},
                       {"target", {c.target(0), c.target(1)}}};
  report.state_names = {"theta1", "theta2", "theta1_dot", "theta2_dot"};
  report.control_names = {"tau1", "tau2"};
  if (r.problem == "arm-acceleration") {
    const ControlBounds bounds{r.v_min, r.v_max};  // validated by the problem
    report.parameters["joints"] = enum_name(r.joints);
    report.parameters["v_min"] = bounds.lower;
    report.parameters["v_max"] = bounds.upper;
    report.path_names = {"theta1_ddot", "theta2_ddot"};
    report.signals = {{"theta1_ddot", true, 0}, {"theta2_ddot", true, 1}};
    return validate_under_options(arm_acceleration_fields, [&] { return arm_acceleration_problem(c, bounds, r.joints); });
  }
  require_between("tau1_max", r.tau1_max, 1e-3, 1e5, "N*m");
  require_between("tau2_max", r.tau2_max, 1e-3, 1e5, "N*m");
  report.parameters["tau_max"] = {r.tau1_max, r.tau2_max};
  report.signals = {{"tau1", false, 0}, {"tau2", false, 1}};
  return validate_under_options(arm_torque_fields,
                              [&] { return arm_torque_problem(c, Eigen::Vector2d(r.tau1_max, r.tau2_max)); });
}

// The request's problem, and the report's names for it.
Problem build(const SolveRequest& r, double tf_guess, SolveReport& report) {
  if (r.problem == "double-integrator" || r.problem == "arm-acceleration") require_acceleration_scales({r.v_min, r.v_max});
  if (r.problem == "double-integrator") {
    DoubleIntegratorProblemOptions o;
    o.start = {r.x1, r.x2};
    o.bounds = {r.v_min, r.v_max};
    o.final_time_guess = tf_guess;
    o.final_time_max = r.tf_max;
    report.parameters = {{"start", {o.start(0), o.start(1)}}, {"v_min", r.v_min}, {"v_max", r.v_max}};
    report.state_names = {"x1", "x2"};
    report.control_names = {"u"};
    report.signals = {{"u", false, 0}};
    return validate_under_options(double_integrator_fields, [&] { return double_integrator_problem(o); });
  }
  if (r.problem == "dubins-car") {
    DubinsCarProblemOptions o;
    o.target = {r.target_x, r.target_y};
    o.turning_rate_max = r.turning_rate_max;
    o.final_time_guess = tf_guess;
    o.final_time_max = r.tf_max;
    report.parameters = {{"target", {r.target_x, r.target_y}}, {"turning_rate_max", r.turning_rate_max}};
    report.state_names = {"x", "y", "psi"};
    report.control_names = {"omega"};
    report.signals = {{"omega", false, 0}};
    return validate_under_options(dubins_car_fields, [&] { return dubins_car_problem(o); });
  }
  return build_arm(r, tf_guess, report);
}

// A front end's problem: the built-in problems' options, and tf_max, which its bounds hold, are refused.
void refuse_built_in_options(const SolveRequest& r) {
  const std::string what = "does not apply to a problem of your own, whose Problem holds its model and bounds";
  for (const Option& o : problem_options())
    if (o.name != "method" && o.name != "intervals" && is_given(r, o.name)) throw InvalidInput(o.name, "given", what);
  if (is_given(r, "tf_max")) throw InvalidInput("tf_max", "given", what);
}

// A front end's problem, its names in the report.
Problem front_end_problem(const SolveRequest& r, SolveReport& report) {
  const FrontEndProblem p = named(*r.front_end_problem);
  report.problem = p.problem.name;
  report.parameters = nlohmann::json::object();
  report.state_names = p.state_names;
  report.control_names = p.control_names;
  report.path_names = p.path_names;
  for (int j = 0; j < p.problem.control_count(); ++j)
    report.signals.push_back({p.control_names[static_cast<std::size_t>(j)], false, j});
  return p.problem;
}

}  // namespace

SolveReport run_solve(const SolveRequest& r) {
  if (r.intervals < std::numeric_limits<int>::min() || r.intervals > std::numeric_limits<int>::max())
    throw InvalidInput("intervals", std::to_string(r.intervals), "must be between 1 and 1000000");
  if (r.front_end_problem) {
    refuse_built_in_options(r);
  } else {
    refuse_other_problems_options(r);
  }
  const std::vector<double> guesses = final_time_guesses(r);
  SolveReport report;
  report.problem = r.problem;
  report.mesh = {r.method, static_cast<int>(r.intervals), {}};
  const Problem problem = r.front_end_problem
                              ? front_end_problem(r, report)
                              : validate_under_options(solver_fields, [&] { return build(r, guesses.front(), report); });
  // The library validates every field (before any solve starts); the names are the options'.
  const Transcription transcription = validate_under_options(solver_fields, [&] { return Transcription(problem, report.mesh); });
  report.run = validate_under_options(solver_fields, [&] { return solve_multistart(transcription, guesses, r.ipopt); });
  if (r.refine) report.refinement = refine_switching_times(problem, report.run.result());
  return report;
}

}  // namespace mintime
