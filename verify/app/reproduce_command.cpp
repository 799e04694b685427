// `mintime reproduce`: the paper's case on the full nonlinear arm, with every parameter an option.

#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "arm_options.hpp"
#include "commands.hpp"
#include "mintime/atomic_file.hpp"
#include "mintime/error.hpp"
#include "mintime/reproduction.hpp"

namespace mintime::cli {
namespace {

struct ReproduceArguments {
  ArmArguments arm;
  ArmSimulationOptions sim;
  std::string law = "switching-curve";
  std::string plant_coriolis = "euler-lagrange";
  std::string controller_coriolis = "euler-lagrange";
  std::string torque_at = "midpoint";
  std::array<double, 4> controller_arm = {1.0, 1.0, 1.0, 1.0};
  std::array<CLI::Option*, 4> controller_arm_options{};
  bool no_hold = false;
  bool json = false;
  std::string csv;
};

// Checks every value under its flag's name, before anything runs or is written.
ReproductionRequest to_request(const ReproduceArguments& a) {
  ReproductionRequest request{a.sim, a.law};
  ArmSimulationOptions& o = request.simulation;
  const ArmCaseValues arm = to_values(a.arm);
  o.plant = arm.arm;
  o.start = arm.start;
  o.target = arm.target;
  // The controller's model is the plant unless a --controller-* flag says otherwise.
  o.controller_model = o.plant;
  double* model[] = {&o.controller_model.m1, &o.controller_model.m2, &o.controller_model.l1,
                     &o.controller_model.l2};
  for (std::size_t k = 0; k < 4; ++k) {
    if (a.controller_arm_options[k]->count() == 0) continue;
    require_positive(a.controller_arm_options[k]->get_name(), a.controller_arm[k]);
    *model[k] = a.controller_arm[k];
  }
  o.bounds = checked_bounds(o.bounds.lower, o.bounds.upper);
  require_positive("--sample-period", o.sample_period);
  require_non_negative("--duration", o.duration);
  require_positive("--position-tolerance", o.tolerance.position);
  require_positive("--velocity-tolerance", o.tolerance.velocity);
  require_positive("--hold-bandwidth", o.hold.bandwidth);
  o.plant_coriolis = *parse_coriolis_model(a.plant_coriolis);  // IsMember checked the names
  o.controller_coriolis = *parse_coriolis_model(a.controller_coriolis);
  o.torque_evaluation = a.torque_at == "sample" ? TorqueEvaluation::SampleStart
                                                : TorqueEvaluation::PredictedMidpoint;
  o.hold.enabled = !a.no_hold;
  return request;
}

int run_reproduce(const ReproduceArguments& arguments) {
  const ReproductionRequest request = to_request(arguments);
  const ReproductionReport report = run_reproduction(request);
  if (!arguments.csv.empty()) write_file_atomically(arguments.csv, trajectory_csv(report));
  if (arguments.json) {
    std::cout << to_json(report).dump(2) << "\n";
  } else {
    std::cout << format_table(report);
    if (!arguments.csv.empty()) std::cout << "trajectory written to " << arguments.csv << "\n";
  }
  return exit_ok;
}

}  // namespace

void add_reproduce_command(CLI::App& app, std::function<int()>& run) {
  auto arguments = std::make_shared<ReproduceArguments>();
  ReproduceArguments& a = *arguments;
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Simulate the paper's case on the full nonlinear arm (feedback linearization, switching-"
      "curve law per joint, zero-order-hold controller) and compare switch and arrival times "
      "with the closed form and the paper.");
  add_arm_options(*cmd, a.arm);
  const char* names[] = {"--controller-m1", "--controller-m2", "--controller-l1",
                         "--controller-l2"};
  for (std::size_t k = 0; k < 4; ++k)
    a.controller_arm_options[k] =
        cmd->add_option(names[k], a.controller_arm[k],
                        "the controller model's value, for mismatch studies (default: the plant's)");
  cmd->add_option("--v-min", a.sim.bounds.lower, "lower bound on each v_i, rad/s^2")
      ->capture_default_str();
  cmd->add_option("--v-max", a.sim.bounds.upper, "upper bound on each v_i, rad/s^2")
      ->capture_default_str();
  cmd->add_option("--law", a.law, "the law on each joint")
      ->check(CLI::IsMember(law_names()))
      ->capture_default_str();
  const std::vector<std::string> coriolis = {"euler-lagrange", "paper"};
  cmd->add_option("--plant-coriolis", a.plant_coriolis, "the plant's Coriolis vector")
      ->check(CLI::IsMember(coriolis))
      ->capture_default_str();
  cmd->add_option("--controller-coriolis", a.controller_coriolis,
                  "the Coriolis vector in the feedback linearization")
      ->check(CLI::IsMember(coriolis))
      ->capture_default_str();
  cmd->add_option("--torque-at", a.torque_at,
                  "where the held torque (4) is evaluated: the predicted mid-sample state, or the "
                  "sampled state")
      ->check(CLI::IsMember({"midpoint", "sample"}))
      ->capture_default_str();
  cmd->add_option("--sample-period", a.sim.sample_period, "controller sample period Ts, s")
      ->capture_default_str();
  cmd->add_option("--substeps", a.sim.substeps, "RK4 steps of the plant per sample period")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--duration", a.sim.duration,
                  "simulated horizon, s (0: the slower joint's closed-form time + 1 s)")
      ->capture_default_str();
  cmd->add_option("--position-tolerance", a.sim.tolerance.position, "arrival band on |e|, rad")
      ->capture_default_str();
  cmd->add_option("--velocity-tolerance", a.sim.tolerance.velocity,
                  "arrival band on |de/dt|, rad/s")
      ->capture_default_str();
  cmd->add_option("--hold-bandwidth", a.sim.hold.bandwidth,
                  "bandwidth of the linear hold once a joint has arrived, rad/s")
      ->capture_default_str();
  cmd->add_flag("--no-hold", a.no_hold, "keep running the law after arrival instead of holding");
  cmd->add_flag("--json", a.json, "print the results as JSON instead of a table");
  cmd->add_option("--csv", a.csv, "write the trajectory (t, theta, theta_dot, v, tau, x, y) here");
  cmd->callback([&run, arguments] { run = [arguments] { return run_reproduce(*arguments); }; });
}

}  // namespace mintime::cli
