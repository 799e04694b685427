#include "sweep_output.hpp"

#include <iostream>

#include "commands.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime::cli {

int report_sweep(const SweepTable& table, const std::string& path, bool plot, bool json, const std::string& command,
                 CommandContext& context) {
  const SweepSummary s = summarize(table);
  context.json = to_json(s, table.parameters, path, command);
  if (json) {
    context.out() << context.json.dump(2) << "\n";
  } else {
    context.out() << sweep_parameter_line(table.parameters) << "\n";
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
  constexpr std::size_t listed = 10;
  for (std::size_t k = 0; k < s.without_result.size() && k < listed; ++k)
    context.err() << "mintime: " << s.without_result[k] << "\n";
  if (s.without_result.size() > listed)
    context.err() << "mintime: and " << s.without_result.size() - listed << " more states without a result\n";
  if (s.verdict == CheckStatus::Fail) {
    context.err() << "mintime: verification failed at " << s.failed << " of " << s.states << " states\n";
    return exit_check_failed;
  }
  if (s.verdict == CheckStatus::Unverified) {
    if (s.passed + s.unverified == 0)
      context.err() << "mintime: unverified: no state was verified (a shard without states of its own?)\n";
    else
      context.err() << "mintime: unverified at " << s.unverified
                    << " states: a solver did not converge, a state ran out of its time (--state-timeout), or its "
                       "worker process died\n";
    return exit_solver_failed;
  }
  return exit_ok;
}

}  // namespace mintime::cli
