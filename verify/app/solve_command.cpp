// `mintime solve`: a minimum-time problem transcribed by collocation and solved by Ipopt.

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "mintime/error.hpp"
#include "mintime/solve_report.hpp"
#include "mintime/solve_request.hpp"
#include "request_options_cli.hpp"

namespace mintime::cli {
namespace {

// What `mintime solve` is given: the request's options as typed, and the command line's outputs.
struct SolveArguments {
  GivenOptions given;
  bool json = false;
  std::string csv;
};

// The exit status of a finished solve, with its message.
int solve_status(const SolveReport& report, bool wrote_csv_asked, CommandContext& context) {
  if (report.run.best < 0) {
    const std::string& status = report.run.result().solver_status;
    context.err() << "mintime: error: the solver did not converge (" << status
                  << (status == wall_time_exceeded_status ? ": past --max-seconds" : "")
                  << "); the result is unverified" << (wrote_csv_asked ? " and no CSV was written" : "") << "\n";
    return exit_solver_failed;
  }
  if (report.refinement && report.refinement->status != RefinementStatus::Refined) {
    context.err() << "mintime: error: the refinement "
                  << (report.refinement->status == RefinementStatus::Failed ? "failed" : "does not apply") << ": "
                  << report.refinement->reason << "; the collocation result stands unrefined\n";
    return exit_solver_failed;
  }
  if (report.refinement && !report.refinement->certificate.passed()) {
    std::string failed;
    for (const CertificateCondition& c : report.refinement->certificate.conditions)
      if (!c.passed) failed += (failed.empty() ? "" : ", ") + c.name;
    context.err() << "mintime: the refined trajectory fails Pontryagin's conditions: " << failed << "\n";
    return exit_check_failed;
  }
  return exit_ok;
}

int run_solve_command(const SolveArguments& a, CommandContext& context) {
  SolveRequest request;
  for (const auto& [name, value] : a.given) under_flags([&] { set_solve_option(request, name, value); });
  // Kept in the context for a front end that reads reports.
  const SolveReport report = under_flags([&] { return run_solve(request); });
  if (!a.csv.empty() && report.run.best >= 0) write_file_atomically(a.csv, solution_csv(report));
  context.json = to_json(report);
  if (a.json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << format_table(report);
  }
  return solve_status(report, !a.csv.empty(), context);
}

}  // namespace

void add_solve_command(CLI::App& app, std::function<int()>& run, CommandContext& context) {
  auto arguments = std::make_shared<SolveArguments>();
  SolveArguments& a = *arguments;
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "Solve a minimum-time problem by direct collocation (free final time, exact derivatives) "
      "with Ipopt. Exit status 3 when the solver does not converge.");
  add_request_options(*cmd, solve_options(), a.given);
  cmd->add_flag("--json", a.json, "print the results as JSON instead of a table");
  cmd->add_option("--csv", a.csv, "write the solution and costates here (only when converged)");
  cmd->callback([&run, &context, arguments] {
    run = [&context, arguments] { return run_solve_command(*arguments, context); };
  });
}

}  // namespace mintime::cli
