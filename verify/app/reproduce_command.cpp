// `mintime reproduce`: the paper's case on the full nonlinear arm, with every parameter an option.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "mintime/error.hpp"
#include "mintime/monte_carlo.hpp"
#include "mintime/output_transaction.hpp"
#include "mintime/paper_figures.hpp"
#include "mintime/reproduce_request.hpp"
#include "mintime/reproduction.hpp"
#include "progress_bar.hpp"
#include "request_options_cli.hpp"

namespace mintime::cli {
namespace {

// What `mintime reproduce` is given: the request's options as typed, and the command line's outputs.
struct ReproduceArguments {
  GivenOptions given;
  bool json = false;
  std::string csv;
  std::string plot;
};

int run_monte_carlo_runs(const ReproduceRequest& request, bool json, CommandContext& context) {
  const MonteCarloRequest mc = under_flags([&] { return monte_carlo_request(request); });
  const MonteCarloReport report = run_monte_carlo(mc, terminal_progress("runs"));
  context.json = to_json(report);
  if (json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << format_table(report);
  }
  return exit_ok;
}

int run_reproduce(const ReproduceArguments& a, CommandContext& context) {
  ReproduceRequest request;
  for (const auto& [name, value] : a.given) under_flags([&] { set_reproduce_option(request, name, value); });
  if (is_monte_carlo(request)) return run_monte_carlo_runs(request, a.json, context);
  const ReproductionRequest run = under_flags([&] { return reproduction_request(request); });
  const ReproductionReport report = run_reproduction(run);
  const std::vector<std::filesystem::path> figures = write_reproduction_files(report, a.csv, a.plot);
  context.json = to_json(report);
  if (a.json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << format_table(report);
    if (!a.csv.empty()) context.out() << "trajectory written to " << a.csv << "\n";
    if (!figures.empty())
      context.out() << figures.size() << " files written to " << a.plot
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
  add_request_options(*cmd, reproduce_options(), a.given);
  // --help shows what the noise group needs (reproduction_request refuses it too, by name).
  CLI::Option* noise = cmd->get_option("--noise");
  for (const RequestOption<ReproduceRequest>& o : reproduce_options())
    if (!o.group.empty() && o.name != "noise") cmd->get_option(option_flag(o.name))->needs(noise);
  cmd->add_flag("--json", a.json, "print the results as JSON instead of a table");
  cmd->add_option("--csv", a.csv, "write the trajectory (true, measured and estimated state, v, tau) here");
  cmd->add_option("--plot", a.plot,
                  "write the paper's Figs. 2-6 (PNG and SVG, via gnuplot) and their CSV into this directory")
      ->excludes(cmd->get_option("--runs"));
  cmd->callback(
      [&run, &context, arguments] { run = [&context, arguments] { return run_reproduce(*arguments, context); }; });
}

}  // namespace mintime::cli
