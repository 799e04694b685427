// `mintime reproduce`: the paper's case on the full nonlinear arm, with every parameter an option.

#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "arm_options.hpp"
#include "commands.hpp"
#include "enum_option.hpp"
#include "flag_names.hpp"
#include "mintime/error.hpp"
#include "mintime/monte_carlo.hpp"
#include "mintime/output_transaction.hpp"
#include "mintime/paper_figures.hpp"
#include "mintime/reproduction.hpp"
#include "progress_bar.hpp"

namespace mintime::cli {
namespace {

struct ReproduceArguments {
  ArmArguments arm;
  ArmSimulationOptions sim;  // its enums are bound to their flags directly
  JointLawKind law = JointLawKind::SwitchingCurve;
  std::array<double, 4> controller_arm = {1.0, 1.0, 1.0, 1.0};
  std::array<CLI::Option*, 4> controller_arm_options{};
  bool no_hold = false;
  bool json = false;
  std::string csv;
  // Measurement noise and observers.
  bool noise = false;
  std::uint64_t seed = 1;
  PtosParameters ptos;
  CLI::Option* position_tolerance = nullptr;
  CLI::Option* velocity_tolerance = nullptr;
  std::string plot;
  std::size_t runs = 0;
  unsigned threads = 0;
};

// Under noise the true state fluctuates by a few mrad and tens of mrad/s after arrival
// (docs/math.md), so the noise-free band would never be "stayed in"; these are the defaults then.
constexpr double noisy_position_tolerance = 0.01;  // rad
constexpr double noisy_velocity_tolerance = 0.05;  // rad/s

// ArmSimulationOptions' fields (validate in arm_simulation.hpp) that a flag sets.
const FlagNames simulation_flags = {{"controller_model.m1", "--controller-m1"},
                                    {"controller_model.m2", "--controller-m2"},
                                    {"controller_model.l1", "--controller-l1"},
                                    {"controller_model.l2", "--controller-l2"},
                                    {"sample_period", "--sample-period"},
                                    {"substeps", "--substeps"},
                                    {"duration", "--duration"},
                                    {"tolerance.position", "--position-tolerance"},
                                    {"tolerance.velocity", "--velocity-tolerance"},
                                    {"hold.bandwidth", "--hold-bandwidth"},
                                    {"estimation.observer.bandwidth", "--observer-bandwidth"},
                                    {"estimation.noise.distribution", "--noise-distribution"}};

// Checks every value under its flag's name, before anything runs or is written: the library's
// rules through simulation_flags, and here what the library leaves open (physical scales, and
// options given that the run does not use).
ReproductionRequest to_request(const ReproduceArguments& a) {
  ReproductionRequest request{a.sim, a.law, a.ptos};
  ArmSimulationOptions& o = request.simulation;
  const ArmCaseValues arm = to_values(a.arm);
  o.plant = arm.arm;
  o.start = arm.start;
  o.target = arm.target;
  // The controller's model is the plant unless a --controller-* flag says otherwise.
  o.controller_model = o.plant;
  double* model[] = {&o.controller_model.m1, &o.controller_model.m2, &o.controller_model.l1,
                     &o.controller_model.l2};
  for (std::size_t k = 0; k < 4; ++k)
    if (a.controller_arm_options[k]->count() > 0) *model[k] = a.controller_arm[k];
  o.bounds = checked_bounds(o.bounds.lower, o.bounds.upper);
  o.hold.enabled = !a.no_hold;
  // PTOS's tuning is checked whatever the law, so that a bad value given is never ignored.
  validate_under_flags({{"ptos.bandwidth", "--ptos-bandwidth"}, {"ptos.acceleration_fraction", "--ptos-alpha"}},
                       [&] { validate(a.ptos, "ptos."); });
  EstimationOptions& e = o.estimation;
  e.enabled = a.noise;
  if (a.noise) {
    e.noise.seed = a.seed;
    require_positive("--noise-bound", e.noise.half_width);
    require_positive("--noise-sigma", e.noise.standard_deviation);
    // Beyond these the Kalman design's Riccati recursion loses its precision (1e-20 did not converge).
    require_scale("--acceleration-intensity", e.observer.acceleration_intensity, 1e-12, 1e12, "rad^2/s^3");
    if (a.position_tolerance->count() == 0) o.tolerance.position = noisy_position_tolerance;
    if (a.velocity_tolerance->count() == 0) o.tolerance.velocity = noisy_velocity_tolerance;
  }
  validate_under_flags(simulation_flags, [&] { validate(o); });
  return request;
}

int run_monte_carlo_runs(const ReproduceArguments& arguments, const ReproductionRequest& request,
                         CommandContext& context) {
  MonteCarloRequest mc{request, arguments.runs, {request.law}, arguments.threads};
  if (request.law != JointLawKind::Ptos) mc.laws.push_back(JointLawKind::Ptos);  // the remedy beside the law asked for
  const MonteCarloReport report = run_monte_carlo(mc, terminal_progress("runs", context));
  context.json = to_json(report);
  if (arguments.json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << format_table(report);
  }
  return exit_ok;
}

int run_reproduce(const ReproduceArguments& arguments, CommandContext& context) {
  const ReproductionRequest request = to_request(arguments);
  if (arguments.runs > 0) return run_monte_carlo_runs(arguments, request, context);
  // Kept in the context for a front end that reads reports (no copy: every sample is in it).
  const ReproductionReport& report = context.reproduction.emplace(run_reproduction(request));
  // --csv and --plot appear together or not at all (a figure gnuplot cannot draw keeps keep.csv).
  OutputTransaction outputs;
  if (!arguments.csv.empty()) outputs.stage(arguments.csv, trajectory_csv(report));
  std::vector<std::filesystem::path> figures;
  if (!arguments.plot.empty()) figures = write_paper_figures(report, arguments.plot, outputs);
  outputs.commit();
  context.json = to_json(report);
  if (arguments.json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << format_table(report);
    if (!arguments.csv.empty()) context.out() << "trajectory written to " << arguments.csv << "\n";
    if (!figures.empty())
      context.out() << figures.size() << " files written to " << arguments.plot
                    << " (trajectory.csv, Figs. 2-6 as PNG and SVG)\n";
  }
  return exit_ok;
}

}  // namespace

void add_reproduce_command(CLI::App& app, std::function<int()>& run, CommandContext& context) {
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
  add_enum_option(*cmd, "--law", a.law, "the law on each joint");
  add_enum_option(*cmd, "--plant-coriolis", a.sim.plant_coriolis, "the plant's Coriolis vector");
  add_enum_option(*cmd, "--controller-coriolis", a.sim.controller_coriolis,
                  "the Coriolis vector in the feedback linearization");
  add_enum_option(*cmd, "--torque-at", a.sim.torque_evaluation,
                  "where the held torque (4) is evaluated: the predicted mid-sample state, or the "
                  "sampled state");
  cmd->add_option("--sample-period", a.sim.sample_period, "controller sample period Ts, s")
      ->capture_default_str();
  cmd->add_option("--substeps", a.sim.substeps, "RK4 steps of the plant per sample period")->capture_default_str();
  cmd->add_option("--duration", a.sim.duration,
                  "simulated horizon, s (0: the slower joint's closed-form time + 1 s)")
      ->capture_default_str();
  a.position_tolerance =
      cmd->add_option("--position-tolerance", a.sim.tolerance.position,
                      "arrival band on |e|, rad (with --noise the default is 0.01)")
          ->capture_default_str();
  a.velocity_tolerance =
      cmd->add_option("--velocity-tolerance", a.sim.tolerance.velocity,
                      "arrival band on |de/dt|, rad/s (with --noise the default is 0.05)")
          ->capture_default_str();
  cmd->add_option("--hold-bandwidth", a.sim.hold.bandwidth,
                  "bandwidth of the linear hold once a joint has arrived, rad/s")
      ->capture_default_str();
  cmd->add_flag("--no-hold", a.no_hold, "keep running the law after arrival instead of holding");
  cmd->add_flag("--json", a.json, "print the results as JSON instead of a table");
  cmd->add_option("--csv", a.csv,
                  "write the trajectory (true, measured and estimated state, v, tau) here");
  cmd->add_option("--ptos-bandwidth", a.ptos.bandwidth,
                  "--law ptos: sqrt(k1) of the linear zone, rad/s")
      ->capture_default_str();
  cmd->add_option("--ptos-alpha", a.ptos.acceleration_fraction,
                  "--law ptos: fraction of the bound used for braking, in (0, 1]")
      ->capture_default_str();
  const std::string noise_group = "Noisy measurements and observers";
  CLI::Option* noise =
      cmd->add_flag("--noise", a.noise,
                    "measure the angles with noise and run an observer per joint; the law and "
                    "the torque (4) use the estimates")
          ->group(noise_group);
  auto noisy = [&](CLI::Option* option) { option->needs(noise)->group(noise_group); };
  noisy(add_enum_option(*cmd, "--noise-distribution", a.sim.estimation.noise.distribution, "noise on each angle"));
  noisy(cmd->add_option("--noise-bound", a.sim.estimation.noise.half_width,
                        "half-width of the uniform noise, rad")
            ->capture_default_str());
  noisy(cmd->add_option("--noise-sigma", a.sim.estimation.noise.standard_deviation,
                        "standard deviation of the Gaussian noise, rad")
            ->capture_default_str());
  noisy(cmd->add_option("--seed", a.seed, "seed of the noise (with --runs: of the first run)")
            ->check(whole_number())
            ->capture_default_str());
  noisy(add_enum_option(*cmd, "--observer", a.sim.estimation.observer.kind, "the observer on each joint"));
  noisy(cmd->add_option("--acceleration-intensity",
                        a.sim.estimation.observer.acceleration_intensity,
                        "q of the Kalman design (white acceleration noise), rad^2/s^3")
            ->capture_default_str());
  noisy(cmd->add_option("--observer-bandwidth", a.sim.estimation.observer.bandwidth,
                        "bandwidth of the Luenberger observer (double pole), rad/s")
            ->capture_default_str());
  noisy(cmd->add_option("--runs", a.runs,
                        "Monte Carlo: run this many seeds (seed, seed+1, ...) for the law and "
                        "for ptos, in parallel, and print statistics")
            ->check(CLI::Range(std::size_t{1}, std::size_t{1000000})));
  noisy(cmd->add_option("--threads", a.threads, "threads for --runs (0: every core)")
            ->capture_default_str());
  cmd->add_option("--plot", a.plot,
                  "write the paper's Figs. 2-6 (PNG and SVG, via gnuplot) and their CSV into "
                  "this directory")
      ->excludes(cmd->get_option("--runs"));
  cmd->callback(
      [&run, &context, arguments] { run = [&context, arguments] { return run_reproduce(*arguments, context); }; });
}

}  // namespace mintime::cli
