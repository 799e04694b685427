// `mintime merge`: joins the shard CSVs of one sweep into the sweep's CSV and heat maps.

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "mintime/error.hpp"
#include "mintime/sweep_table.hpp"
#include "sweep_output.hpp"

namespace mintime::cli {
namespace {

struct MergeArguments {
  std::vector<std::string> inputs;
  std::string output = "sweep";
  bool no_plot = false;
  bool json = false;
};

int run_merge(const MergeArguments& a, CommandContext& context) {
  std::vector<SweepTable> shards;
  for (std::size_t k = 0; k < a.inputs.size(); ++k) {
    std::ifstream in(a.inputs[k]);
    if (!in) throw InvalidInput("inputs", "'" + a.inputs[k] + "'", "cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    shards.push_back(parse_sweep_csv(text.str(), "input " + std::to_string(k + 1)));
  }
  const SweepTable merged = merge_sweep_tables(shards);
  const std::string path = write_sweep_files(merged, a.output, !a.no_plot);
  return report_sweep(merged, path, !a.no_plot, a.json, "merge", context);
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
  cmd->add_option("--output", a.output, "directory for the merged sweep.csv and heat maps")
      ->capture_default_str();
  cmd->add_flag("--no-plot", a.no_plot, "do not draw the heat maps");
  cmd->add_flag("--json", a.json, "print the summary as JSON");
  cmd->callback(
      [&run, &context, arguments] { run = [&context, arguments] { return run_merge(*arguments, context); }; });
}

}  // namespace mintime::cli
