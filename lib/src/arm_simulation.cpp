#include "mintime/arm_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mintime/arm_dynamics.hpp"
#include "mintime/call_control.hpp"
#include "mintime/control_law.hpp"
#include "mintime/error.hpp"
#include "mintime/feedback_linearization.hpp"
#include "mintime/printf_string.hpp"

namespace mintime {
namespace {

using PlantState = Eigen::Matrix<double, 4, 1>;  // (θ1, θ2, θ̇1, θ̇2)

// Guards against a horizon so long that the sample log would not fit in memory.
constexpr double max_samples = 5e7;

PlantState plant_derivative(const ArmParameters& p, CoriolisModel c, const PlantState& x,
                            const Eigen::Vector2d& tau) {
  PlantState dx;
  dx.head<2>() = x.tail<2>();
  dx.tail<2>() = forward_dynamics<double>(p, x.head<2>(), x.tail<2>(), tau, c);
  return dx;
}

// Classical fourth-order Runge–Kutta step with the torque held constant (zero-order hold).
PlantState rk4_step(const ArmParameters& p, CoriolisModel c, const PlantState& x,
                    const Eigen::Vector2d& tau, double h) {
  const PlantState k1 = plant_derivative(p, c, x, tau);
  const PlantState k2 = plant_derivative(p, c, x + 0.5 * h * k1, tau);
  const PlantState k3 = plant_derivative(p, c, x + 0.5 * h * k2, tau);
  const PlantState k4 = plant_derivative(p, c, x + h * k3, tau);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

int sign_of(double v) { return (v > 0.0) - (v < 0.0); }

bool inside_band(const Eigen::Vector2d& error_state, const ArrivalTolerance& tol) {
  return std::abs(error_state(0)) <= tol.position && std::abs(error_state(1)) <= tol.velocity;
}

// Index of the first sample from which joint i's true state stays in the band, if any.
std::optional<std::size_t> first_index_staying_inside(const std::vector<ArmSample>& samples,
                                                      const Eigen::Vector2d& target, int i,
                                                      const ArrivalTolerance& tol) {
  std::optional<std::size_t> first;
  for (std::size_t k = samples.size(); k-- > 0;) {
    const Eigen::Vector2d e(samples[k].theta(i) - target(i), samples[k].theta_dot(i));
    if (!inside_band(e, tol)) break;
    first = k;
  }
  return first;
}

// The torque (4) the controller holds over the sample starting at (θ, θ̇) with control v.
Eigen::Vector2d held_torque(const ArmSimulationOptions& o, const Eigen::Vector2d& theta,
                            const Eigen::Vector2d& theta_dot, const Eigen::Vector2d& v) {
  if (o.torque_evaluation == TorqueEvaluation::SampleStart)
    return feedback_linearization_torque<double>(o.controller_model, theta, theta_dot, v,
                                                 o.controller_coriolis);
  const double half = 0.5 * o.sample_period;
  const Eigen::Vector2d theta_mid = theta + theta_dot * half + 0.5 * v * half * half;
  const Eigen::Vector2d theta_dot_mid = theta_dot + v * half;
  return feedback_linearization_torque<double>(o.controller_model, theta_mid, theta_dot_mid, v,
                                               o.controller_coriolis);
}

}  // namespace

void validate(const ArmSimulationOptions& o) {
  validate(o.plant, "plant.");
  if (o.estimation.enabled) {
    validate(o.estimation.noise, "estimation.noise.");
    require_positive("estimation.observer.acceleration_intensity",
                     o.estimation.observer.acceleration_intensity);
    require_positive("estimation.observer.bandwidth", o.estimation.observer.bandwidth);
    if (o.estimation.observer.kind == ObserverKind::Kalman &&
        o.estimation.noise.distribution == NoiseDistribution::None)
      throw InvalidInput("estimation.noise.distribution", "none",
                         "gives the Kalman observer no measurement variance; use the Luenberger "
                         "observer");
  }
  validate(o.controller_model, "controller_model.");
  for (int i = 0; i < 2; ++i) {
    const std::string joint = "theta" + std::to_string(i + 1);
    require_finite(joint + "_start", o.start(i));
    require_finite(joint + "_start_velocity", o.start_velocity(i));
    require_finite(joint + "_target", o.target(i));
  }
  validate(o.bounds, "bounds.");
  require_positive("sample_period", o.sample_period);
  if (o.substeps < 1 || o.substeps > 10000)
    throw InvalidInput("substeps", std::to_string(o.substeps), "must be between 1 and 10000");
  require_non_negative("duration", o.duration);
  require_positive("tolerance.position", o.tolerance.position);
  require_positive("tolerance.velocity", o.tolerance.velocity);
  require_positive("hold.bandwidth", o.hold.bandwidth);
  const double horizon = o.duration > 0.0 ? o.duration : default_duration(o);
  if (horizon / o.sample_period > max_samples)
    throw InvalidInput("duration", format_value(horizon),
                       "needs more than 5e7 samples at sample_period " +
                           format_value(o.sample_period));
  require_integration_budget(horizon, o.sample_period, o.substeps, {"sample_period", "substeps", 10});
}

void require_integration_budget(double horizon, double sample_period, int substeps, const IntegrationFields& fields) {
  const double steps = std::ceil(horizon / sample_period) * substeps;
  if (steps <= max_integration_steps) return;
  const bool more_substeps = substeps > fields.default_substeps;
  throw InvalidInput(more_substeps ? fields.substeps : fields.sample_period,
                     more_substeps ? std::to_string(substeps) : format_value(sample_period),
                     printf_string("gives %.3g integration steps over the %.4g s run (%d per period of %g s); at "
                                   "most %.0e, some 30 s of the arm",
                                   steps, horizon, substeps, sample_period, max_integration_steps));
}

double default_duration(const ArmSimulationOptions& o) {
  double slowest = 0.0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d e(o.start(i) - o.target(i), o.start_velocity(i));
    slowest = std::max(slowest, time_to_go(e, o.bounds));
  }
  return slowest + 1.0;
}

ArmSimulationResult simulate_arm(const ArmSimulationOptions& o, const JointLaw& law) {
  const TimedJointLaw timed = [&law](double, const Eigen::Vector2d& e) { return law(e); };
  return simulate_arm(o, {timed, timed});
}

namespace {

// What the controller sees at each sample: the true state, or the observers' estimates from
// noisy angles.
class ControllerView {
 public:
  explicit ControllerView(const ArmSimulationOptions& o) : o_(o) {
    if (!o.estimation.enabled) return;
    noise_.emplace(o.estimation.noise);
    const ObserverGain gain = observer_gain(o.estimation.observer, o.sample_period, noise_variance(o.estimation.noise));
    for (int i = 0; i < 2; ++i)
      observers_.emplace_back(gain, o.sample_period, Eigen::Vector2d(o.start(i) - o.target(i), o.start_velocity(i)));
  }

  /// At sample k of the plant's state x, with v held over the sample before: the measured angles,
  /// and the angles and velocities the controller uses.
  void sense(std::size_t k, const PlantState& x, const Eigen::Vector2d& v, Eigen::Vector2d& measured,
             Eigen::Vector2d& theta, Eigen::Vector2d& theta_dot) {
    theta = x.head<2>();
    theta_dot = x.tail<2>();
    measured = theta;
    if (!noise_) return;
    measured += noise_->next();
    // At k = 0 the estimate is the known start; afterwards predict with the v just held.
    for (int i = 0; i < 2; ++i) {
      auto& observer = observers_[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& e = k == 0 ? observer.estimate() : observer.update(measured(i) - o_.target(i), v(i));
      theta(i) = o_.target(i) + e(0);
      theta_dot(i) = e(1);
    }
  }

 private:
  const ArmSimulationOptions& o_;
  std::optional<NoiseSource> noise_;
  std::vector<JointObserver> observers_;
};

// One joint's controller: the law until the band is reached, the linear hold after it (when
// enabled), the control saturated, its sign changes counted.
struct JointController {
  bool held = false;
  int last_sign = 0;

  double control(const ArmSimulationOptions& o, const TimedJointLaw& law, int i, double t, const Eigen::Vector2d& e,
                 JointOutcome& joint) {
    const double w = o.hold.bandwidth;
    if (o.hold.enabled && !held && inside_band(e, o.tolerance)) {
      held = true;
      joint.hold_time = t;
    }
    const double raw = held ? -(w * w * e(0) + 2.0 * w * e(1)) : law(t, e);
    if (!std::isfinite(raw))
      throw LawFailure("the law returned " + format_value(raw) + " for joint " + std::to_string(i + 1) +
                       " at t = " + format_value(t));
    const double v = std::clamp(raw, o.bounds.lower, o.bounds.upper);
    const int s = sign_of(v);
    if (s == 0) return v;
    if (last_sign != 0 && s != last_sign) {
      ++joint.sign_changes;
      if (held) {
        ++joint.sign_changes_after_hold;
      } else {
        joint.switch_times.push_back(t);
      }
    }
    last_sign = s;
    return v;
  }
};

// Joint i's figures over the run: peak torque, arrival, and after it the RMS error and sign changes.
void summarize_joint(const ArmSimulationOptions& o, int i, ArmSimulationResult& result) {
  JointOutcome& joint = result.joints[static_cast<std::size_t>(i)];
  for (const ArmSample& s : result.samples) joint.peak_abs_torque = std::max(joint.peak_abs_torque, std::abs(s.tau(i)));
  const auto first = first_index_staying_inside(result.samples, o.target, i, o.tolerance);
  if (!first) return;
  joint.arrival_time = result.samples[*first].t;
  double sum_squares = 0.0;
  int last = 0;
  for (std::size_t k = *first; k < result.samples.size(); ++k) {
    const double e = result.samples[k].theta(i) - o.target(i);
    sum_squares += e * e;
    const int s = sign_of(result.samples[k].v(i));
    if (s != 0 && last != 0 && s != last) ++joint.sign_changes_after_arrival;
    if (s != 0) last = s;
  }
  joint.rms_error_after_arrival = std::sqrt(sum_squares / static_cast<double>(result.samples.size() - *first));
}

}  // namespace

ArmSimulationResult simulate_arm(const ArmSimulationOptions& o, const std::array<TimedJointLaw, 2>& laws) {
  validate(o);
  ArmSimulationResult result;
  result.duration = o.duration > 0.0 ? o.duration : default_duration(o);
  // The last sample lands on the horizon (the 1e-9 absorbs rounding of duration / Ts).
  const auto periods = static_cast<std::size_t>(std::ceil(result.duration / o.sample_period - 1e-9));
  result.samples.reserve(periods + 1);
  PlantState x;
  x << o.start, o.start_velocity;
  const double h = o.sample_period / o.substeps;
  ControllerView view(o);
  std::array<JointController, 2> controllers;
  Eigen::Vector2d v = Eigen::Vector2d::Zero();  // the control held over the previous sample
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * o.sample_period;
    if (k % 1024 == 0) throw_if_interrupted();  // a caller's Ctrl-C (call_control.hpp)
    Eigen::Vector2d measured, theta, theta_dot;
    view.sense(k, x, v, measured, theta, theta_dot);
    for (int i = 0; i < 2; ++i) {
      const auto j = static_cast<std::size_t>(i);
      v(i) = controllers[j].control(o, laws[j], i, t, Eigen::Vector2d(theta(i) - o.target(i), theta_dot(i)),
                                    result.joints[j]);
    }
    const Eigen::Vector2d tau = held_torque(o, theta, theta_dot, v);
    result.samples.push_back({t, x.head<2>(), x.tail<2>(), v, tau, measured, theta, theta_dot});
    if (k == periods) break;
    for (int s = 0; s < o.substeps; ++s) x = rk4_step(o.plant, o.plant_coriolis, x, tau, h);
  }
  for (int i = 0; i < 2; ++i) summarize_joint(o, i, result);
  return result;
}

}  // namespace mintime
