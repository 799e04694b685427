#pragma once
// `mintime reproduce`: the paper's noise-free run on the full nonlinear arm, compared per joint with
// the closed form and with the paper's printed arrival times.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mintime/arm_simulation.hpp"
#include "mintime/control_law.hpp"

namespace mintime {

/// What to simulate, and with which law (joint_laws.hpp).
struct ReproductionRequest {
  ArmSimulationOptions simulation;
  JointLawKind law = JointLawKind::SwitchingCurve;
  PtosParameters ptos;  ///< used when law is Ptos
  /// Instead of `law`: a law of two states (e, ė) and one control v (a front end's, such as a
  /// Python callable), an instance of its own per joint; the report names it by its name.
  std::optional<LawUnderTest> custom_law;
};

/// The name of the request's law: the custom law's, or the built-in law's.
std::string law_name(const ReproductionRequest& request);

/// One joint's figures: closed form, simulated, printed in the paper.
struct JointReproduction {
  double start;
  double target;
  double closed_form_switch_time;   ///< √… : switch_time of (θ0 − θd, θ̇0)
  double closed_form_arrival_time;  ///< T(θ0 − θd, θ̇0)
  std::vector<double> switch_times;
  std::optional<double> arrival_time;
  std::optional<double> paper_arrival_time;  ///< only for the paper's own case
  std::optional<double> hold_time;
  int sign_changes_after_hold;
  int sign_changes;                ///< of v over the run
  int sign_changes_after_arrival;  ///< of v from the arrival on
  std::optional<double> rms_error_after_arrival;  ///< of the true angle error, rad
  double peak_abs_torque;  ///< max |τᵢ| over the run, N·m
};

/// The request, the run, and the per-joint figures.
struct ReproductionReport {
  ReproductionRequest request;
  ArmSimulationResult simulation;
  std::array<JointReproduction, 2> joints;
};

/// True when arm, start, target and start velocity are the paper's (so its printed times apply).
bool is_paper_case(const ArmSimulationOptions& options);

/// Runs the simulation and gathers the figures; throws InvalidInput for bad options.
ReproductionReport run_reproduction(const ReproductionRequest& request);

/// The report as JSON: parameters, software versions and per joint `switch_times`,
/// `arrival_time`, `closed_form_switch_time`, `closed_form_arrival_time` and the differences.
nlohmann::json to_json(const ReproductionReport& report);

/// The request's parameters as JSON (arm models, case, bounds, law, controller, estimation),
/// with the simulated horizon `duration`.
nlohmann::json parameters_json(const ReproductionRequest& request, double duration);

/// A readable table, one row per joint.
std::string format_table(const ReproductionReport& report);

/// The trajectory as CSV, one row per sample: t, θ, θ̇, v, τ, the end effector's x and y, then
/// what the controller saw: measured θ, estimated θ and θ̇, and the estimated end effector.
std::string trajectory_csv(const ReproductionReport& report);

}  // namespace mintime
