#include "sweep_output.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mintime/output_transaction.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime::cli {

int finish_sweep(const SweepTable& table, const std::string& directory, bool plot, bool json, const std::string& what,
                 CommandContext& context) {
  std::filesystem::create_directories(directory);
  const std::string path = (std::filesystem::path(directory) / "sweep.csv").string();
  const std::string csv = write_sweep_csv(table);
  // The CSV and its heat maps appear together or not at all: a figure gnuplot cannot draw
  // leaves an earlier sweep's CSV and figures as they were.
  OutputTransaction outputs;
  const std::filesystem::path staged = outputs.stage(path, csv);
  if (plot) write_sweep_heat_maps(table, staged.string(), directory, outputs);
  outputs.commit();
  const SweepSummary s = summarize(table);
  context.json = nlohmann::json{{"command", what},
                                {"verdict", to_string(s.verdict)},
                                {"csv", path},
                                {"states", s.states},
                                {"passed", s.passed},
                                {"failed", s.failed},
                                {"unverified", s.unverified},
                                {"skipped", s.skipped},
                                {"failed_checks", s.failed_checks},
                                {"worst_collocation_relative_gap", s.worst_collocation_gap},
                                {"worst_closed_loop_relative_gap", s.worst_closed_loop_gap},
                                {"parameters", csv.substr(2, csv.find('\n') - 2)}};
  if (json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << csv.substr(0, csv.find('\n')) << "\n";
    std::string line;
    line = printf_string(
        "%zu states: %zu pass, %zu fail, %zu unverified, %zu skipped (the target)\n"
        "worst relative gap to the optimum: collocation %.3g, closed loop %.3g\n",
        s.states, s.passed, s.failed, s.unverified, s.skipped, s.worst_collocation_gap, s.worst_closed_loop_gap);
    context.out() << line;
    if (!s.failed_checks.empty()) {
      context.out() << "failed somewhere:";
      for (const std::string& name : s.failed_checks) context.out() << " " << name;
      context.out() << "\n";
    }
    context.out() << "written: " << path
                  << (plot ? " and the heat maps collocation_gap, closed_loop_gap (.png, .svg)" : "")
                  << "\nverdict: " << to_string(s.verdict) << "\n";
  }
  if (s.verdict == CheckStatus::Fail) {
    context.err() << "mintime: verification failed at " << s.failed << " of " << s.states << " states\n";
    return exit_check_failed;
  }
  if (s.verdict == CheckStatus::Unverified) {
    if (s.passed + s.unverified == 0)
      context.err() << "mintime: unverified: no state was verified (a shard without states of its own?)\n";
    else
      context.err() << "mintime: unverified at " << s.unverified
                    << " states: a solver did not converge, or a state ran out of its time (--state-timeout)\n";
    return exit_solver_failed;
  }
  return exit_ok;
}

}  // namespace mintime::cli
