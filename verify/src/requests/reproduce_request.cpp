#include "mintime/reproduce_request.hpp"

#include <algorithm>

#include "flag_names.hpp"
#include "mintime/error.hpp"
#include "mintime/verification_laws.hpp"

namespace mintime {
namespace {

using R = ReproduceRequest;
using Option = RequestOption<R>;

const char* const noise_group = "Noisy measurements and observers";

// Under noise the true state fluctuates by a few mrad and tens of mrad/s after arrival
// (docs/math.md), so the noise-free band would never be "stayed in"; these are the defaults then.
constexpr double noisy_position_tolerance = 0.01;  // rad
constexpr double noisy_velocity_tolerance = 0.05;  // rad/s

// The arm, its start and target, the controller's model and the law.
std::vector<Option> arm_options() {
  const std::string model_doc = "the controller model's value, for mismatch studies (default: the plant's)";
  const std::vector<Option> arm = options::arm_case<R>([](auto& r) -> auto& { return r.simulation.plant; },
                                                       [](auto& r) -> auto& { return r.simulation.start; },
                                                       [](auto& r) -> auto& { return r.simulation.target; });
  return joined<R>({arm, {
      options::without_default(
          options::number<R>("controller_m1", model_doc, [](auto& r) -> auto& { return r.controller_m1; })),
      options::without_default(
          options::number<R>("controller_m2", model_doc, [](auto& r) -> auto& { return r.controller_m2; })),
      options::without_default(
          options::number<R>("controller_l1", model_doc, [](auto& r) -> auto& { return r.controller_l1; })),
      options::without_default(
          options::number<R>("controller_l2", model_doc, [](auto& r) -> auto& { return r.controller_l2; })),
      options::number<R>("v_min", "lower bound on each v_i, rad/s^2",
                         [](auto& r) -> auto& { return r.simulation.bounds.lower; }),
      options::number<R>("v_max", "upper bound on each v_i, rad/s^2",
                         [](auto& r) -> auto& { return r.simulation.bounds.upper; }),
      options::choice<R, JointLawKind>("law", "the law on each joint", [](auto& r) -> auto& { return r.law; }),
      options::choice<R, CoriolisModel>("plant_coriolis", "the plant's Coriolis vector",
                                        [](auto& r) -> auto& { return r.simulation.plant_coriolis; }),
      options::choice<R, CoriolisModel>("controller_coriolis", "the Coriolis vector in the feedback linearization",
                                        [](auto& r) -> auto& { return r.simulation.controller_coriolis; }),
      options::choice<R, TorqueEvaluation>(
          "torque_at",
          "where the held torque (4) is evaluated: the predicted mid-sample state, or the sampled state",
          [](auto& r) -> auto& { return r.simulation.torque_evaluation; }),
  }});
}

// The digital controller, the arrival band, the hold and PTOS's tuning.
std::vector<Option> controller_options() {
  return {
      options::number<R>("sample_period", "controller sample period Ts, s",
                         [](auto& r) -> auto& { return r.simulation.sample_period; }),
      options::integer<R>("substeps", "RK4 steps of the plant per sample period",
                          [](auto& r) -> auto& { return r.simulation.substeps; }),
      options::number<R>("duration", "simulated horizon, s (0: the slower joint's closed-form time + 1 s)",
                         [](auto& r) -> auto& { return r.simulation.duration; }),
      options::number<R>("position_tolerance", "arrival band on |e|, rad (with --noise the default is 0.01)",
                         [](auto& r) -> auto& { return r.simulation.tolerance.position; }),
      options::number<R>("velocity_tolerance", "arrival band on |de/dt|, rad/s (with --noise the default is 0.05)",
                         [](auto& r) -> auto& { return r.simulation.tolerance.velocity; }),
      options::number<R>("hold_bandwidth", "bandwidth of the linear hold once a joint has arrived, rad/s",
                         [](auto& r) -> auto& { return r.simulation.hold.bandwidth; }),
      options::flag<R>("no_hold", "keep running the law after arrival instead of holding",
                       [](auto& r) -> auto& { return r.no_hold; }),
      options::number<R>("ptos_bandwidth", "--law ptos: sqrt(k1) of the linear zone, rad/s",
                         [](auto& r) -> auto& { return r.ptos.bandwidth; }),
      options::number<R>("ptos_alpha", "--law ptos: fraction of the bound used for braking, in (0, 1]",
                         [](auto& r) -> auto& { return r.ptos.acceleration_fraction; }),
  };
}

// Measurement noise, the observers and the Monte Carlo study: they need `noise`.
std::vector<Option> noise_options() {
  std::vector<Option> group = {
      options::flag<R>("noise",
                       "measure the angles with noise and run an observer per joint; the law and the torque (4) use "
                       "the estimates",
                       [](auto& r) -> auto& { return r.noise; }),
      options::choice<R, NoiseDistribution>("noise_distribution", "noise on each angle",
                                            [](auto& r) -> auto& { return r.simulation.estimation.noise.distribution; }),
      options::number<R>("noise_bound", "half-width of the uniform noise, rad",
                         [](auto& r) -> auto& { return r.simulation.estimation.noise.half_width; }),
      options::number<R>("noise_sigma", "standard deviation of the Gaussian noise, rad",
                         [](auto& r) -> auto& { return r.simulation.estimation.noise.standard_deviation; }),
      options::seed<R>("seed", "seed of the noise (with --runs: of the first run)",
                       [](auto& r) -> auto& { return r.seed; }),
      options::choice<R, ObserverKind>("observer", "the observer on each joint",
                                       [](auto& r) -> auto& { return r.simulation.estimation.observer.kind; }),
      options::number<R>("acceleration_intensity", "q of the Kalman design (white acceleration noise), rad^2/s^3",
                         [](auto& r) -> auto& { return r.simulation.estimation.observer.acceleration_intensity; }),
      options::number<R>("observer_bandwidth", "bandwidth of the Luenberger observer (double pole), rad/s",
                         [](auto& r) -> auto& { return r.simulation.estimation.observer.bandwidth; }),
      options::without_default(options::integer<R>(  // none: one run unless given
          "runs",
          "Monte Carlo: run this many seeds (seed, seed+1, ...) for the law and for ptos, in parallel, and print "
          "statistics",
          [](auto& r) -> auto& { return r.runs; })),
      options::integer<R>("threads", "threads for --runs (0: every core)", [](auto& r) -> auto& { return r.threads; }),
  };
  for (Option& o : group) o.group = noise_group;
  return group;
}

}  // namespace

const std::vector<RequestOption<ReproduceRequest>>& reproduce_options() {
  static const std::vector<Option> table = joined<R>({arm_options(), controller_options(), noise_options()});
  return table;
}

void set_reproduce_option(ReproduceRequest& request, const std::string& name, const OptionValue& value) {
  set_option(reproduce_options(), request, name, value, "reproduce");
}

bool is_monte_carlo(const ReproduceRequest& request) { return is_given(request, "runs"); }

namespace {

// ArmSimulationOptions' fields (validate in arm_simulation.hpp) that an option sets.
const FlagNames simulation_fields = {{"controller_model.m1", "controller_m1"},
                                     {"controller_model.m2", "controller_m2"},
                                     {"controller_model.l1", "controller_l1"},
                                     {"controller_model.l2", "controller_l2"},
                                     {"sample_period", "sample_period"},
                                     {"substeps", "substeps"},
                                     {"duration", "duration"},
                                     {"tolerance.position", "position_tolerance"},
                                     {"tolerance.velocity", "velocity_tolerance"},
                                     {"hold.bandwidth", "hold_bandwidth"},
                                     {"estimation.observer.bandwidth", "observer_bandwidth"},
                                     {"estimation.noise.distribution", "noise_distribution"}};

// An option of the noise group given without `noise` is refused by name rather than ignored.
void refuse_noise_options_without_noise(const R& r) {
  if (r.noise) return;
  for (const Option& o : reproduce_options())
    if (o.group == noise_group && o.name != "noise" && is_given(r, o.name.c_str()))
      throw InvalidInput(o.name, "given", "needs " + option_reference("noise"));
}

// The noise and the observers, checked where the library leaves them open.
void set_estimation(const R& r, ArmSimulationOptions& o) {
  EstimationOptions& e = o.estimation;
  e.enabled = r.noise;
  if (!r.noise) return;
  e.noise.seed = r.seed;
  // An angle's noise beyond 10 rad (more than a turn and a half) is no measurement; its variance
  // also stays finite for the observer's design.
  require_positive("noise_bound", e.noise.half_width);
  require_positive("noise_sigma", e.noise.standard_deviation);
  require_between("noise_bound", e.noise.half_width, 0.0, 10.0, "rad");
  require_between("noise_sigma", e.noise.standard_deviation, 0.0, 10.0, "rad");
  // Beyond these the Kalman design's Riccati recursion loses its precision (1e-20 did not converge).
  require_between("acceleration_intensity", e.observer.acceleration_intensity, 1e-12, 1e12, "rad^2/s^3");
  if (!is_given(r, "position_tolerance")) o.tolerance.position = noisy_position_tolerance;
  if (!is_given(r, "velocity_tolerance")) o.tolerance.velocity = noisy_velocity_tolerance;
}

}  // namespace

namespace {

// The front end's law for one joint (n = 2, m = 1), refused naming `law` when the option law was
// given too, in a Monte Carlo study (which compares the built-in laws), or when it does not give
// a v at joint 1's first state.
LawUnderTest front_end_joint_law(const ReproduceRequest& r, const ArmSimulationOptions& o) {
  const std::string name = "'" + r.front_end_law->name + "'";
  if (is_given(r, "law")) throw InvalidInput("law", name, "is given twice: as a callable and as a built-in law's name");
  if (is_monte_carlo(r))
    throw InvalidInput("law", name, "is one run's: a Monte Carlo study (runs) compares the built-in laws");
  LawUnderTest law = r.front_end_law->make(2, 1);
  require_law_fits(law, Eigen::Vector2d(o.start(0) - o.target(0), o.start_velocity(0)), 1, "law", name);
  return law;
}

}  // namespace

ReproductionRequest reproduction_request(const ReproduceRequest& r) {
  refuse_noise_options_without_noise(r);
  if (is_monte_carlo(r) && (r.runs < 1 || r.runs > 1000000))
    throw InvalidInput("runs", std::to_string(r.runs), "must be between 1 and 1000000");
  ReproductionRequest request{r.simulation, r.law, r.ptos, {}};
  ArmSimulationOptions& o = request.simulation;
  require_arm_scales(o.plant);
  require_angle_scales(o.start, o.target);
  // The controller's model is the plant unless a controller_* option says otherwise.
  o.controller_model = o.plant;
  if (is_given(r, "controller_m1")) o.controller_model.m1 = r.controller_m1;
  if (is_given(r, "controller_m2")) o.controller_model.m2 = r.controller_m2;
  if (is_given(r, "controller_l1")) o.controller_model.l1 = r.controller_l1;
  if (is_given(r, "controller_l2")) o.controller_model.l2 = r.controller_l2;
  validate_under_options({{"lower", "v_min"}, {"upper", "v_max"}}, [&] { validate(o.bounds); });
  require_acceleration_scales(o.bounds);
  o.hold.enabled = !r.no_hold;
  // PTOS's tuning is checked whatever the law, so that a bad value given is never ignored.
  validate_under_options({{"ptos.bandwidth", "ptos_bandwidth"}, {"ptos.acceleration_fraction", "ptos_alpha"}},
                       [&] { validate(r.ptos, "ptos."); });
  set_estimation(r, o);
  validate_under_options(simulation_fields, [&] { validate(o); });
  if (r.front_end_law) request.custom_law = front_end_joint_law(r, o);
  return request;
}

MonteCarloRequest monte_carlo_request(const ReproduceRequest& r) {
  const ReproductionRequest base = reproduction_request(r);
  MonteCarloRequest mc{base, static_cast<std::size_t>(r.runs), {base.law}, r.threads};
  if (base.law != JointLawKind::Ptos) mc.laws.push_back(JointLawKind::Ptos);  // the remedy beside the law asked for
  return mc;
}

}  // namespace mintime
