#include "mintime/merge_request.hpp"

#include <fstream>
#include <sstream>

#include "mintime/error.hpp"

namespace mintime {
namespace {

using R = MergeRequest;
using Option = RequestOption<R>;

}  // namespace

const std::vector<RequestOption<MergeRequest>>& merge_options() {
  static const std::vector<Option> table = {
      options::text<R>("output", "directory for the merged sweep.csv and heat maps", "sweep",
                       [](auto& r) -> auto& { return r.output; }),
      options::flag<R>("no_plot", "do not draw the heat maps", [](auto& r) -> auto& { return r.no_plot; })};
  return table;
}

void set_merge_option(MergeRequest& request, const std::string& name, const OptionValue& value) {
  set_option(merge_options(), request, name, value, "merge");
}

SweepTable run_merge(const MergeRequest& request) {
  if (request.inputs.empty()) throw InvalidInput("inputs", "none", "needs the shards' sweep.csv files");
  std::vector<SweepTable> shards;
  for (std::size_t k = 0; k < request.inputs.size(); ++k) {
    std::ifstream in(request.inputs[k]);
    if (!in) throw InvalidInput("inputs", "'" + request.inputs[k] + "'", "cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    shards.push_back(parse_sweep_csv(text.str(), "input " + std::to_string(k + 1)));
  }
  return merge_sweep_tables(shards);
}

std::string write_merge_files(const SweepTable& merged, const MergeRequest& request) {
  return write_sweep_files(merged, request.output, !request.no_plot);
}

}  // namespace mintime
