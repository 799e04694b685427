#include "mintime/reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "mintime/arm_kinematics.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "version.hpp"

namespace mintime {
namespace {

nlohmann::json arm_json(const ArmParameters& p, CoriolisModel coriolis) {
  return {{"m1", p.m1}, {"m2", p.m2}, {"l1", p.l1},
          {"l2", p.l2}, {"g", p.g},   {"coriolis", std::string(to_string(coriolis))}};
}

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json estimation_json(const EstimationOptions& e, double sample_period) {
  if (!e.enabled) return {{"enabled", false}};
  const double variance = noise_variance(e.noise);
  const ObserverGain gain = observer_gain(e.observer, sample_period, variance);
  return {{"enabled", true},
          {"noise",
           {{"distribution", std::string(to_string(e.noise.distribution))},
            {"half_width", e.noise.half_width},
            {"standard_deviation", e.noise.standard_deviation},
            {"variance", variance},
            {"seed", e.noise.seed}}},
          {"observer",
           {{"kind", std::string(to_string(e.observer.kind))},
            {"acceleration_intensity", e.observer.acceleration_intensity},
            {"bandwidth", e.observer.bandwidth},
            {"gain", {gain(0), gain(1)}}}}};
}

bool same_arm(const ArmParameters& a, const ArmParameters& b) {
  return a.m1 == b.m1 && a.m2 == b.m2 && a.l1 == b.l1 && a.l2 == b.l2 && a.g == b.g;
}

// "%.5f" or "-" for a missing value.
std::string fixed(const std::optional<double>& value, int decimals = 5) {
  if (!value) return "-";
  std::string buffer;
  buffer = printf_string("%.*f", decimals, *value);
  return buffer;
}

std::string signed_fixed(const std::optional<double>& value, int decimals = 5) {
  if (!value) return "-";
  std::string buffer;
  buffer = printf_string("%+.*f", decimals, *value);
  return buffer;
}

std::optional<double> difference(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b) return std::nullopt;
  return *a - *b;
}

std::optional<double> first_switch(const JointReproduction& j) {
  if (j.switch_times.empty()) return std::nullopt;
  return j.switch_times.front();
}

}  // namespace

bool is_paper_case(const ArmSimulationOptions& o) {
  return same_arm(o.plant, paper::arm()) && o.start == paper::start() &&
         o.target == paper::target() && o.start_velocity.isZero(0.0);
}

std::string law_name(const ReproductionRequest& request) {
  return request.custom_law ? request.custom_law->name : std::string(to_string(request.law));
}

namespace {

// The custom law, an instance per joint, as the simulation's timed joint laws; its LawFailure
// (a Python exception, a non-finite v) ends the run as the failure it is.
std::array<TimedJointLaw, 2> custom_joint_laws(const LawUnderTest& law) {
  std::array<TimedJointLaw, 2> laws;
  for (TimedJointLaw& joint : laws) {
    const std::shared_ptr<ControlLaw> instance = instantiate(law, 2, 1);  // InvalidInput when it does not fit
    instance->reset();
    joint = [instance](double t, const Eigen::Vector2d& x) {
      Eigen::VectorXd v(1);
      instance->evaluate(t, x, v);
      if (!std::isfinite(v(0))) throw LawFailure("the law returned a non-finite v at t = " + format_value(t) + " s");
      return v(0);
    };
  }
  return laws;
}

}  // namespace

ReproductionReport run_reproduction(const ReproductionRequest& request) {
  const ArmSimulationOptions& o = request.simulation;
  validate(o);
  if (request.law == JointLawKind::Ptos) validate(request.ptos, "ptos.");
  ReproductionReport report{request, {}, {}};
  if (request.custom_law) {
    report.simulation = simulate_arm(o, custom_joint_laws(*request.custom_law));
  } else {
    report.simulation = simulate_arm(o, make_law(request.law, o.bounds, o.sample_period, request.ptos));
  }
  const bool paper_case = is_paper_case(o);
  for (int i = 0; i < 2; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const Eigen::Vector2d e0(o.start(i) - o.target(i), o.start_velocity(i));
    const BangBangPlan<double> plan = bang_bang_plan(e0, o.bounds);
    const JointOutcome& outcome = report.simulation.joints[u];
    report.joints[u] = JointReproduction{
        o.start(i),
        o.target(i),
        plan.first_duration,
        plan.total(),
        outcome.switch_times,
        outcome.arrival_time,
        paper_case ? std::optional<double>(paper::printed_arrival_times[u]) : std::nullopt,
        outcome.hold_time,
        outcome.sign_changes_after_hold,
        outcome.sign_changes,
        outcome.sign_changes_after_arrival,
        outcome.rms_error_after_arrival,
        outcome.peak_abs_torque};
  }
  return report;
}

nlohmann::json parameters_json(const ReproductionRequest& request, double duration) {
  const ArmSimulationOptions& o = request.simulation;
  return {
      {"plant", arm_json(o.plant, o.plant_coriolis)},
      {"controller_model", arm_json(o.controller_model, o.controller_coriolis)},
      {"start", {o.start(0), o.start(1)}},
      {"start_velocity", {o.start_velocity(0), o.start_velocity(1)}},
      {"target", {o.target(0), o.target(1)}},
      {"bounds", {{"lower", o.bounds.lower}, {"upper", o.bounds.upper}}},
      {"law", law_name(request)},
      {"sample_period", o.sample_period},
      {"substeps", o.substeps},
      {"torque_evaluation", enum_name(o.torque_evaluation)},
      {"duration", duration},
      {"arrival_tolerance", {{"position", o.tolerance.position}, {"velocity", o.tolerance.velocity}}},
      {"hold", {{"enabled", o.hold.enabled}, {"bandwidth", o.hold.bandwidth}}},
      {"ptos", {{"bandwidth", request.ptos.bandwidth}, {"acceleration_fraction", request.ptos.acceleration_fraction}}},
      {"estimation", estimation_json(o.estimation, o.sample_period)}};
}

nlohmann::json to_json(const ReproductionReport& report) {
  const ArmSimulationOptions& o = report.request.simulation;
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t i = 0; i < 2; ++i) {
    const JointReproduction& j = report.joints[i];
    joints.push_back({
        {"joint", i + 1},
        {"start", j.start},
        {"target", j.target},
        {"closed_form_switch_time", j.closed_form_switch_time},
        {"closed_form_arrival_time", j.closed_form_arrival_time},
        {"switch_times", j.switch_times},
        {"arrival_time", optional_json(j.arrival_time)},
        {"paper_arrival_time", optional_json(j.paper_arrival_time)},
        {"switch_time_error", optional_json(difference(first_switch(j), j.closed_form_switch_time))},
        {"arrival_time_error", optional_json(difference(j.arrival_time, j.closed_form_arrival_time))},
        {"arrival_minus_paper", optional_json(difference(j.arrival_time, j.paper_arrival_time))},
        {"hold_time", optional_json(j.hold_time)},
        {"sign_changes_after_hold", j.sign_changes_after_hold},
        {"sign_changes", j.sign_changes},
        {"sign_changes_after_arrival", j.sign_changes_after_arrival},
        {"rms_error_after_arrival", optional_json(j.rms_error_after_arrival)},
        {"peak_abs_torque", j.peak_abs_torque},
    });
  }
  return {
      {"command", "reproduce"},
      {"paper_case", is_paper_case(o)},
      {"software",
       {{"mintime", mintime_version()}, {"eigen", eigen_version()}, {"compiler", compiler_version()}}},
      {"parameters", parameters_json(report.request, report.simulation.duration)},
      {"joints", joints},
  };
}

std::string format_table(const ReproductionReport& report) {
  const ArmSimulationOptions& o = report.request.simulation;
  std::ostringstream out;
  out << printf_string("mintime reproduce: %s, law %s, Ts = %g s, plant C %s, controller C %s\n",
                       is_paper_case(o) ? "the paper's case" : "user case",
                       law_name(report.request).c_str(), o.sample_period,
                       std::string(to_string(o.plant_coriolis)).c_str(),
                       std::string(to_string(o.controller_coriolis)).c_str());
  const EstimationOptions& e = o.estimation;
  if (e.enabled) {
    out << printf_string("measured angles: %s noise (variance %.3g rad^2), seed %llu; %s observer\n",
                         std::string(to_string(e.noise.distribution)).c_str(), noise_variance(e.noise),
                         static_cast<unsigned long long>(e.noise.seed),
                         std::string(to_string(e.observer.kind)).c_str());
  }
  out << printf_string(
      "arrival: first sample from which |e| <= %g rad and |de| <= %g rad/s hold to the "
      "end (%g s)\n\n",
      o.tolerance.position, o.tolerance.velocity, report.simulation.duration);
  const std::string header =
      printf_string("%-6s %9s %9s | %9s %9s %9s %8s | %9s %9s %9s | %6s %9s\n", "joint", "start", "target", "switch*",
                    "switch", "diff", "switches", "arrival*", "arrival", "diff", "paper", "diff");
  out << header << std::string(header.size() - 1, '-') << "\n";
  for (std::size_t i = 0; i < 2; ++i) {
    const JointReproduction& j = report.joints[i];
    out << printf_string("theta%zu %9.5f %9.5f | %9.5f %9s %9s %8zu | %9.5f %9s %9s | %6s %9s\n", i + 1, j.start,
                         j.target, j.closed_form_switch_time, fixed(first_switch(j)).c_str(),
                         signed_fixed(difference(first_switch(j), j.closed_form_switch_time)).c_str(),
                         j.switch_times.size(), j.closed_form_arrival_time, fixed(j.arrival_time).c_str(),
                         signed_fixed(difference(j.arrival_time, j.closed_form_arrival_time)).c_str(),
                         fixed(j.paper_arrival_time, 2).c_str(),
                         signed_fixed(difference(j.arrival_time, j.paper_arrival_time)).c_str());
  }
  out << "\n* closed form for the double integrator from (theta0 - thetad, dtheta0): its switch "
         "time and T; from rest with |v| <= U, T = 2*sqrt(|e0|/U), switch at T/2.\n";
  for (std::size_t i = 0; i < 2; ++i) {
    const JointReproduction& j = report.joints[i];
    out << printf_string(
        "theta%zu: peak |tau| %.3f N*m, hold from %s s, %d sign changes of v (%d after "
        "arrival), RMS error after arrival %s rad\n",
        i + 1, j.peak_abs_torque, fixed(j.hold_time, 3).c_str(), j.sign_changes, j.sign_changes_after_arrival,
        fixed(j.rms_error_after_arrival, 6).c_str());
  }
  return out.str();
}

std::string trajectory_csv(const ReproductionReport& report) {
  const ArmParameters& p = report.request.simulation.plant;
  std::string csv =
      "t,theta1,theta2,theta1_dot,theta2_dot,v1,v2,tau1,tau2,x,y,measured_theta1,measured_theta2,"
      "estimated_theta1,estimated_theta2,estimated_theta1_dot,estimated_theta2_dot,estimated_x,"
      "estimated_y,measured_x,measured_y\n";
  csv.reserve(csv.size() + report.simulation.samples.size() * 360);
  for (const ArmSample& s : report.simulation.samples) {
    const Eigen::Vector2d xy = end_effector_position<double>(p, s.theta);
    const Eigen::Vector2d est = end_effector_position<double>(p, s.estimated_theta);
    const Eigen::Vector2d measured = end_effector_position<double>(p, s.measured_theta);
    const double row[] = {s.t,
                          s.theta(0),
                          s.theta(1),
                          s.theta_dot(0),
                          s.theta_dot(1),
                          s.v(0),
                          s.v(1),
                          s.tau(0),
                          s.tau(1),
                          xy(0),
                          xy(1),
                          s.measured_theta(0),
                          s.measured_theta(1),
                          s.estimated_theta(0),
                          s.estimated_theta(1),
                          s.estimated_theta_dot(0),
                          s.estimated_theta_dot(1),
                          est(0),
                          est(1),
                          measured(0),
                          measured(1)};
    for (std::size_t c = 0; c < std::size(row); ++c) {
      if (c > 0) csv += ',';
      csv += format_value(row[c]);
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace mintime
