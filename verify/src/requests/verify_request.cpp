#include "mintime/verify_request.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "angle_parse.hpp"
#include "flag_names.hpp"
#include "mintime/error.hpp"
#include "mintime/law_mutants.hpp"
#include "mintime/verification_laws.hpp"

namespace mintime {
namespace {

using R = VerifyRequest;
using Option = RequestOption<R>;
namespace value = option_value;

const char* const sweep_group = verify_sweep_group;
const char* const problem_group = verify_problem_group;

// Whole numbers, a list or text of digits "50,100"; InvalidInput naming `name` otherwise.
std::vector<int> whole_numbers(const std::string& name, const OptionValue& v) {
  const InvalidInput refused(name, value::shown(v), "must be whole numbers separated by commas");
  std::vector<int> whole;
  if (const auto* text = std::get_if<std::string>(&v)) {
    std::stringstream in(*text);
    for (std::string item; std::getline(in, item, ',');) {
      int n = 0;
      const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), n);
      if (item.empty() || error != std::errc() || end != item.data() + item.size()) throw refused;
      whole.push_back(n);
    }
    if (whole.empty() || text->back() == ',') throw refused;
    return whole;  // their sizes and doubling are the library's rules (validate)
  }
  try {
    for (const double x : value::numbers(name, v)) {
      if (std::trunc(x) != x || std::abs(x) > std::numeric_limits<int>::max()) throw refused;
      whole.push_back(static_cast<int>(x));
    }
  } catch (const InvalidInput&) {
    throw refused;
  }
  return whole;
}

// Radians, a list or text "-pi,1" (each item as parse_angle reads it); InvalidInput naming `name`.
std::vector<double> angles(const std::string& name, const OptionValue& v) {
  const auto* text = std::get_if<std::string>(&v);
  if (text == nullptr) return value::numbers(name, v);
  std::vector<double> values;
  std::stringstream in(*text);
  for (std::string item; std::getline(in, item, ',');) values.push_back(parse_angle(name, item));
  if (values.empty() || text->back() == ',')
    throw InvalidInput(name, "'" + *text + "'", "must be numbers separated by commas");
  return values;
}

// An option that is one of `choices`.
template <class Field>
Option choice_option(std::string name, std::string doc, std::vector<std::string> choices, Field field) {
  Option o{name, OptionKind::Choice, std::move(doc), choices, field(options::defaults<R>()), {}, {}};
  o.set = [name, choices, field](R& r, const OptionValue& v) { field(r) = value::one_of(name, v, choices); };
  return o;
}

// The law, the arm and its bounds, the steps, meshes and grids of the paper's case.
std::vector<Option> paper_options() {
  const std::vector<Option> laws = {
      choice_option("law",
                    "the law under test: switching-curve (the paper's), optimal-replay (the optimum played back, with "
                    "{problem} other than paper), or one of the wrong ones, which must fail",
                    verification_law_names(),
                    [](auto& r) -> auto& { return r.law; }),
      options::text<R>("law_library",
                  "verify the law of this shared library instead (the C ABI of mintime/law_abi.h, n = 2: (e, de/dt), "
                  "m = 1: v)",
                  "", [](auto& r) -> auto& { return r.law_library; }),
      options::number<R>("law_timeout",
                         "with {law_library}: the CPU time one call of the law may take, s (0: the sample period, at "
                         "least 1 ms); past it, or in progress for max(1 s, twice it), the run fails naming the call",
                         [](auto& r) -> auto& { return r.law_timeout; }),
      options::flag<R>("law_in_process",
                       "with {law_library}: load and call the law in mintime's own process, not in a host process of "
                       "its own (a law you trust: a crash in it then ends mintime)",
                       [](auto& r) -> auto& { return r.law_in_process; }),
      choice_option("mutant",
                    "verify a wrong version of the law instead, which must fail: made for bounds believed 5% larger "
                    "or smaller (switching-curve, optimal-replay), flipped where the state moves away from the target, "
                    "half the control within 0.2 of it, or flipped everywhere",
                    enum_name_list<MutantKind>(), [](auto& r) -> auto& { return r.mutant; }),
  };
  const std::vector<Option> arm = options::arm_case<R>([](auto& r) -> auto& { return r.paper.arm_case.arm; },
                                                       [](auto& r) -> auto& { return r.paper.arm_case.start; },
                                                       [](auto& r) -> auto& { return r.paper.arm_case.target; });
  Option meshes{"meshes", OptionKind::NumberList, "trapezoidal mesh sequence, each twice the last", {},
                "50,100,200,400", {}, {}};
  meshes.set = [](R& r, const OptionValue& v) { r.paper.trapezoidal_meshes = whole_numbers("meshes", v); };
  return joined<R>({laws, arm, {
           options::choice<R, CoriolisModel>("coriolis", "the arm's Coriolis vector",
                                             [](auto& r) -> auto& { return r.paper.arm_case.coriolis; }),
           options::number<R>("v_min", "lower bound on each v_i, rad/s^2",
                              [](auto& r) -> auto& { return r.paper.bounds.lower; }),
           options::number<R>("v_max", "upper bound on each v_i, rad/s^2",
                              [](auto& r) -> auto& { return r.paper.bounds.upper; }),
           options::number<R>("closed_loop_step", "sample step of the double-integrator run, s",
                              [](auto& r) -> auto& { return r.paper.closed_loop_step; }),
           options::number<R>("arm_sample_period", "sample period of the closed-loop arm, s",
                              [](auto& r) -> auto& { return r.paper.arm_sample_period; }),
           meshes,
           options::integer<R>("hs_intervals", "Hermite–Simpson intervals",
                               [](auto& r) -> auto& { return r.paper.hermite_simpson_intervals; }),
           options::integer<R>("hjb_grid", "HJB grid points per side",
                               [](auto& r) -> auto& { return r.paper.hjb_grid; }),
           options::integer<R>(
               "coverage_samples",
               "seeded initial states run closed loop (and as many for HJB) beyond the paper's two; 0: none",
               [](auto& r) -> auto& { return r.paper.coverage_samples; }),
           options::seed<R>("seed", "seed of the coverage sample (printed and reported)",
                            [](auto& r) -> auto& { return r.paper.seed; }),
           options::flag<R>("no_torque_budget", "skip the torque-budget solve",
                            [](auto& r) -> auto& { return r.no_torque_budget; }),
           options::text<R>("report", "also write a Markdown report here", "", [](auto& r) -> auto& { return r.report; }),
       }});
}

// A sweep: the paper's grid, the shard, the workers and the outputs.
std::vector<Option> sweep_options() {
  std::vector<Option> group = {
      options::flag<R>("sweep",
                       "repeat the double-integrator checks (time, switches, Pontryagin, NLopt) over a grid of initial "
                       "states (e, de/dt); writes DIR/sweep.csv and heat maps",
                       [](auto& r) -> auto& { return r.sweep; }),
      options::number<R>("x1_min", "box: lowest e, rad", [](auto& r) -> auto& { return r.grid.x1_min; }),
      options::number<R>("x1_max", "box: highest e, rad", [](auto& r) -> auto& { return r.grid.x1_max; }),
      options::integer<R>("x1_points", "grid points along e", [](auto& r) -> auto& { return r.grid.x1_points; }),
      options::number<R>("x2_min", "box: lowest de/dt, rad/s", [](auto& r) -> auto& { return r.grid.x2_min; }),
      options::number<R>("x2_max", "box: highest de/dt, rad/s", [](auto& r) -> auto& { return r.grid.x2_max; }),
      options::integer<R>("x2_points", "grid points along de/dt", [](auto& r) -> auto& { return r.grid.x2_points; }),
      options::text<R>("shard",
                       "run slice K of N (states i with i mod N = K-1), or slurm: this Slurm array task's slice; "
                       "join with mintime merge",
                       "1/1",
                  [](auto& r) -> auto& { return r.shard; }),
      options::text<R>("output", "directory for sweep.csv and the heat maps", "sweep",
                  [](auto& r) -> auto& { return r.output; }),
      options::integer<R>("workers", "worker processes of a sweep, or of {problem}'s coverage sample (0: one per core)",
                          [](auto& r) -> auto& { return r.workers; }),
      options::number<R>("state_timeout",
                         "seconds a state may take before its worker is killed and the state reported unverified "
                         "(0: no watchdog)",
                         [](auto& r) -> auto& { return r.state_timeout; }),
      options::flag<R>("no_plot", "with {sweep}: do not draw the heat maps",
                       [](auto& r) -> auto& { return r.no_plot; }),
  };
  for (Option& o : group) o.group = sweep_group;
  return group;
}

// A problem other than the paper's case: its start or limits, the closed loop, the sample box.
std::vector<Option> problem_options() {
  Option lower{"sample_lower", OptionKind::NumberList,
               "lowest corner of the box of sampled initial states, comma-separated (default: per problem)", {}, "",
               {}, {}};
  lower.set = [](R& r, const OptionValue& v) { r.sample_lower = angles("sample_lower", v); };
  Option upper{"sample_upper", OptionKind::NumberList, "highest corner of that box", {}, "", {}, {}};
  upper.set = [](R& r, const OptionValue& v) { r.sample_upper = angles("sample_upper", v); };
  std::vector<Option> group = {
      choice_option("problem",
                    "paper: the paper's case (joint double integrators, closed-loop arm, closed form); "
                    "double-integrator or arm-torque: the general verifier against the numerical optimum",
                    {"paper", "double-integrator", "arm-torque"}, [](auto& r) -> auto& { return r.problem; }),
      options::angle<R>("x1", "double-integrator: initial position e (pi forms accepted); target 0", "-5pi/6",
                        [](auto& r) -> auto& { return r.x1; }),
      options::number<R>("x2", "double-integrator: initial velocity", [](auto& r) -> auto& { return r.x2; }),
      options::number<R>("tau1_max", "arm-torque: |tau1| bound, N*m", [](auto& r) -> auto& { return r.tau1_max; }),
      options::number<R>("tau2_max", "arm-torque: |tau2| bound, N*m", [](auto& r) -> auto& { return r.tau2_max; }),
      options::number<R>("sample_period", "the law's sample period Ts (zero-order hold), s",
                         [](auto& r) -> auto& { return r.general.closed_loop.sample_period; }),
      options::integer<R>("substeps", "RK4 steps per sample period",
                          [](auto& r) -> auto& { return r.general.closed_loop.substeps; }),
      options::number<R>("gap_tolerance", "largest passing T_law - T*, s; 0: derived, (switches + 1 + rho) Ts",
                         [](auto& r) -> auto& { return r.general.gap_tolerance; }),
      lower,
      upper,
      options::integer<R>("sweep_points",
                          "with {sweep}: grid points per state component over the sample box (default 11; 64 seeded "
                          "states instead when the state has more than 2 components)",
                          [](auto& r) -> auto& { return r.sweep_points; }),
      options::integer<R>("sweep_samples",
                          "with {sweep}: this many seeded states uniform over the sample box instead of a grid",
                          [](auto& r) -> auto& { return r.sweep_samples; }),
      options::integer<R>("hjb_samples", "seeded states for the HJB checks of a claimed time-to-go",
                          [](auto& r) -> auto& { return r.general.hjb_samples; }),
  };
  for (Option& o : group) o.group = problem_group;
  return group;
}

}  // namespace

const std::vector<RequestOption<VerifyRequest>>& verify_options() {
  static const std::vector<Option> table = joined<R>({paper_options(), sweep_options(), problem_options()});
  return table;
}

void set_verify_option(VerifyRequest& request, const std::string& name, const OptionValue& value) {
  set_option(verify_options(), request, name, value, "verify");
}

}  // namespace mintime
