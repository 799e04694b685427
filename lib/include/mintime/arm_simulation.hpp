#pragma once
// The full nonlinear arm under a digital controller: per joint a feedback law on (e, ė), the
// feedback linearization (4), zero-order hold of the torque over each sample period.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mintime/arm_parameters.hpp"
#include "mintime/coriolis_model.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/enum_names.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/joint_observer.hpp"
#include "mintime/measurement_noise.hpp"
#include "mintime/paper_case.hpp"

namespace mintime {

/// The band a joint must enter and stay in to have arrived: |e| ≤ position, |ė| ≤ velocity.
/// Entering it at speed U = 1 on the last arc happens min(velocity/U, √(2·position/U)) before the
/// exact arrival, 1 ms with the defaults.
struct ArrivalTolerance {
  double position = 1e-4;  ///< rad
  double velocity = 1e-3;  ///< rad/s
};

/// What the controller does with a joint once it has seen it inside the arrival band: hold it
/// with v = sat(−ω²e − 2ωė), a critically damped linear law, so the bang-bang law does not chatter
/// about the target. Disabled, the joint's law keeps running.
struct HoldOptions {
  bool enabled = true;
  double bandwidth = 10.0;  ///< ω, rad/s; with Ts = 1 ms, ωTs ≪ 1 keeps the discrete loop damped
};

/// Where the controller evaluates the torque (4) that it holds over a sample period.
/// SampleStart uses the sampled state; with τ held, θ̈ then drifts from v during the sample by
/// about (d/dt M⁻¹(τ − C − G))·t, a bias of O(Ts) that the paper's case turns into ≈ 5 mm-rad of
/// error and a late arrival. PredictedMidpoint evaluates (4) at the state the linearized model
/// predicts for mid-sample, θ + θ̇Ts/2 + vTs²/8 and θ̇ + vTs/2, which cancels that bias to first
/// order (the mean of θ̈ − v over the sample becomes O(Ts²)).
enum class TorqueEvaluation { SampleStart, PredictedMidpoint };

/// The names of TorqueEvaluation (enum_names.hpp), the default first.
constexpr std::array<EnumName<TorqueEvaluation>, 2> enum_names(TorqueEvaluation) {
  return {{{TorqueEvaluation::PredictedMidpoint, "midpoint"}, {TorqueEvaluation::SampleStart, "sample"}}};
}

/// What the controller measures. Disabled, it reads the true (θ, θ̇); enabled, it reads θ + n once
/// per sample and runs an observer per joint, whose (ê, ê̇) feed the law, the hold and the torque
/// (4), while the plant keeps the true state. The observer starts at the known start state.
struct EstimationOptions {
  bool enabled = false;
  MeasurementNoise noise;
  ObserverDesign observer;
};

/// Everything a simulation run needs. Plant and controller models are separate so that a
/// mismatch (e.g. the paper's printed C in the controller) can be studied.
struct ArmSimulationOptions {
  ArmParameters plant = paper::arm();
  CoriolisModel plant_coriolis = CoriolisModel::EulerLagrange;
  ArmParameters controller_model = paper::arm();
  CoriolisModel controller_coriolis = CoriolisModel::EulerLagrange;
  Eigen::Vector2d start = paper::start();             ///< θ(0), rad
  Eigen::Vector2d start_velocity = Eigen::Vector2d::Zero();  ///< θ̇(0), rad/s
  Eigen::Vector2d target = paper::target();           ///< θd, rad
  ControlBounds bounds;                               ///< on each vᵢ, rad/s²
  double sample_period = 1e-3;                        ///< Ts, s
  TorqueEvaluation torque_evaluation = TorqueEvaluation::PredictedMidpoint;
  int substeps = 10;          ///< RK4 steps per sample period
  double duration = 0.0;      ///< s; 0 picks max_i T_i + 1 s (closed-form T)
  ArrivalTolerance tolerance;
  HoldOptions hold;
  EstimationOptions estimation;
};

/// Throws InvalidInput naming the first field that is out of range.
void validate(const ArmSimulationOptions& options);

/// The state at one sample instant and the controls held from it until the next.
struct ArmSample {
  double t;
  Eigen::Vector2d theta;
  Eigen::Vector2d theta_dot;
  Eigen::Vector2d v;    ///< synthetic control, saturated to the bounds
  Eigen::Vector2d tau;  ///< torque (4) from the controller's model
  Eigen::Vector2d measured_theta;       ///< θ + n; θ without estimation
  Eigen::Vector2d estimated_theta;      ///< θd + ê; θ without estimation
  Eigen::Vector2d estimated_theta_dot;  ///< ê̇; θ̇ without estimation
};

/// What happened to one joint.
struct JointOutcome {
  std::vector<double> switch_times;   ///< sample instants where v changed sign, before the hold
  std::optional<double> arrival_time; ///< first sample from which the true state stays in band
  std::optional<double> hold_time;    ///< sample at which the controller started holding
  int sign_changes_after_hold = 0;    ///< chatter that the hold did not remove
  int sign_changes = 0;               ///< of v over the whole run (a zero v keeps the last sign)
  int sign_changes_after_arrival = 0; ///< of v from the arrival sample on
  std::optional<double> rms_error_after_arrival;  ///< √mean e² of the true error from arrival on, rad
  double peak_abs_torque = 0.0;       ///< max |τᵢ| over the run, N·m
};

/// A whole run: every sample, and per joint its outcome.
struct ArmSimulationResult {
  std::vector<ArmSample> samples;
  std::array<JointOutcome, 2> joints;
  double duration;  ///< simulated horizon, s
};

/// The most integration steps (samples × substeps) one simulated run may take: some 30 s of the
/// arm's dynamics on this kind of machine. A run that needs more is refused, naming the option
/// that makes it so fine, rather than left to run for minutes.
inline constexpr double max_integration_steps = 2e7;

/// The fields of a run's sample period and substeps, and the substeps it has by default.
struct IntegrationFields {
  std::string sample_period, substeps;
  int default_substeps = 1;
};

/// InvalidInput when `horizon` / `sample_period` × `substeps` passes max_integration_steps, naming
/// the substeps where there are more than by default, else the sample period.
void require_integration_budget(double horizon, double sample_period, int substeps, const IntegrationFields& fields);

/// The horizon used when options.duration is 0: the slower joint's closed-form time plus 1 s.
double default_duration(const ArmSimulationOptions& options);

/// Simulates the arm with `law` on each joint; validates the options first.
ArmSimulationResult simulate_arm(const ArmSimulationOptions& options, const JointLaw& law);

/// A joint law that also sees the time since the run's start, v = law(t, (e, ė)).
using TimedJointLaw = std::function<double(double t, const Eigen::Vector2d& error_state)>;

/// Simulates the arm with laws[i] on joint i, so that each joint's law may keep a memory of its
/// own; validates the options first.
ArmSimulationResult simulate_arm(const ArmSimulationOptions& options, const std::array<TimedJointLaw, 2>& laws);

}  // namespace mintime
