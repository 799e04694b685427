// `mintime merge`: joins the shard CSVs of one sweep into the sweep's CSV and heat maps; the
// flags are merge_options() (merge_request.hpp), the shards its operands.

#include <memory>

#include "commands.hpp"
#include "mintime/merge_request.hpp"
#include "request_options_cli.hpp"
#include "sweep_output.hpp"

namespace mintime::cli {
namespace {

// What `mintime merge` is given: the shards, the request's options as typed, and --json.
struct MergeArguments {
  std::vector<std::string> inputs;
  GivenOptions given;
  bool json = false;
};

int run_merge_command(const MergeArguments& a, CommandContext& context) {
  MergeRequest request;
  request.inputs = a.inputs;
  for (const auto& [name, value] : a.given) under_flags([&] { set_merge_option(request, name, value); });
  const SweepTable merged = run_merge(request);  // its errors name the operands, `inputs`
  const std::string path = write_merge_files(merged, request);
  return report_sweep(merged, path, !request.no_plot, a.json, "merge", context);
}

}  // namespace

void add_merge_command(CLI::App& app, std::function<int()>& run, CommandContext& context) {
  auto arguments = std::make_shared<MergeArguments>();
  MergeArguments& a = *arguments;
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Join the sweep.csv files of `mintime verify --sweep --shard K/N` runs into the whole "
      "sweep: DIR/sweep.csv, its heat maps and its verdict (exit status as verify's).");
  cmd->add_option("inputs", a.inputs, "the shards' sweep.csv files, in any order")->required();
  add_request_options(*cmd, merge_options(), a.given);
  cmd->add_flag("--json", a.json, "print the summary as JSON");
  cmd->callback([&run, &context, arguments] {
    run = [&context, arguments] { return run_merge_command(*arguments, context); };
  });
}

}  // namespace mintime::cli
