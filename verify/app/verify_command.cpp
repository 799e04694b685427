// `mintime verify`: every optimality check on the paper's case (or another problem), with a
// verdict; the flags are verify_options() (verify_request.hpp).

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mintime/check_catalog.hpp"
#include "mintime/verify_request.hpp"
#include "progress_bar.hpp"
#include "request_options_cli.hpp"
#include "sweep_output.hpp"

namespace mintime::cli {
namespace {

// What `mintime verify` is given: the request's options as typed, and the command line's own.
struct VerifyArguments {
  GivenOptions given;
  bool json = false;
  bool list_checks = false;
};

// The names of the failed checks, as the stderr line lists them.
std::string failed_check_names(const VerifyOutcome& outcome) {
  std::string names;
  if (outcome.problem)
    for (const Check& c : outcome.problem->checks)
      if (c.status == CheckStatus::Fail) names += " " + c.name;
  if (!outcome.paper) return names;
  for (const auto& j : outcome.paper->joints)
    for (const std::vector<Check>* checks : {&j.checks, &j.general_checks})
      for (const Check& c : *checks)
        if (c.status == CheckStatus::Fail) names += " " + c.name + " (joint " + std::to_string(j.joint) + ")";
  for (const Check& c : outcome.paper->shared_checks)
    if (c.status == CheckStatus::Fail) names += " " + c.name;
  return names;
}

// The report printed, and its verdict as the exit status.
int report_verification(const VerifyOutcome& outcome, bool json, CommandContext& context) {
  if (json) {
    context.out() << context.json.dump(2) << "\n";
  } else if (outcome.paper) {
    context.out() << format_table(*outcome.paper);
  } else {
    if (!outcome.law_note.empty()) context.out() << "law: " << outcome.law_note << "\n";
    context.out() << format_table(*outcome.problem);
  }
  const CheckStatus status = verdict(outcome);
  if (status == CheckStatus::Fail) {
    context.err() << "mintime: verification failed:" << failed_check_names(outcome) << "\n";
    return exit_check_failed;
  }
  if (status == CheckStatus::Unverified) {
    context.err() << (outcome.paper ? "mintime: unverified: a solver did not converge or a check could not be made\n"
                                    : "mintime: unverified: the optimum was not found and certified by both methods, "
                                      "or a check could not be made\n");
    return exit_solver_failed;
  }
  return exit_ok;
}

int run_verify_command(const VerifyArguments& a, CommandContext& context) {
  if (a.list_checks) {
    context.out() << check_catalog_markdown();
    return exit_ok;
  }
  VerifyRequest request;
  for (const auto& [name, value] : a.given) under_flags([&] { set_verify_option(request, name, value); });
  const VerifyOutcome outcome = under_flags([&] { return run_verify(request, terminal_progress("sweep")); });
  const std::string csv = write_verify_files(outcome, request);
  if (!outcome.sweep) {
    context.json = to_json(outcome, csv);
    return report_verification(outcome, a.json, context);
  }
  const int status = report_sweep(*outcome.sweep, csv, outcome.heat_maps, a.json, "verify --sweep", context);
  if (!outcome.whole_sweep && !a.json)
    context.out() << "shard " << request.shard << ": join the shards' sweep.csv files with mintime merge\n";
  return status;
}

// --help's relations between options, which run_verify enforces as well: a sweep's options need
// --sweep (but --workers, which a problem's coverage sample uses too), which excludes --report;
// --law and --law-library exclude each other.
void declare_relations(CLI::App& cmd) {
  CLI::Option* sweep = cmd.get_option("--sweep");
  for (const RequestOption<VerifyRequest>& o : verify_options())
    if (o.group == sweep->get_group() && o.name != "sweep" && o.name != "workers")
      cmd.get_option(option_flag(o.name))->needs(sweep);
  sweep->excludes(cmd.get_option("--report"));
  cmd.get_option("--law")->excludes(cmd.get_option("--law-library"));
}

}  // namespace

void add_verify_command(CLI::App& app, std::function<int()>& run, CommandContext& context) {
  auto arguments = std::make_shared<VerifyArguments>();
  VerifyArguments& a = *arguments;
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Cross-check a joint law against the closed form, collocation optima, Pontryagin's and the HJB "
      "conditions, the closed-loop arm and its torque budget; a verdict per check. Exit status 0 all "
      "pass, 1 a check failed, 3 unverified.");
  add_request_options(*cmd, verify_options(), a.given);
  declare_relations(*cmd);
  cmd->add_flag("--json", a.json, "print verdict and checks as JSON");
  cmd->add_flag("--list-checks", a.list_checks,
                "print every check of both verifiers (name, scope, tolerance rule, what it measures) as a "
                "Markdown table, and exit");
  cmd->callback([&run, &context, arguments] {
    run = [&context, arguments] { return run_verify_command(*arguments, context); };
  });
}

}  // namespace mintime::cli
