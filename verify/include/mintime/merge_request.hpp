#pragma once
// `mintime merge` as a typed request: the sweep.csv files of one sweep's shards joined into the
// whole sweep's table, written with its heat maps. The command line and Python are front ends
// over merge_options() and run_merge().

#include <string>
#include <vector>

#include "mintime/request_options.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime {

/// Everything a merge is given; `inputs` are the command's operands, the rest the options of
/// their names (merge_options).
struct MergeRequest {
  std::vector<std::string> inputs;  ///< the shards' sweep.csv files, in any order
  std::string output = "sweep";     ///< the directory of the merged sweep.csv and its heat maps
  bool no_plot = false;
  std::vector<std::string> given;  ///< the options a front end set, in order (set_merge_option)
};

/// The options of a merge, in --help order.
const std::vector<RequestOption<MergeRequest>>& merge_options();

/// Sets option `name` of `request` to `value` and records it as given; InvalidInput naming it.
void set_merge_option(MergeRequest& request, const std::string& name, const OptionValue& value);

/// The shards read, parsed and joined (sweep_table.hpp): InvalidInput (field `inputs`) for none, a
/// file that cannot be read, or shards that are not one sweep's.
SweepTable run_merge(const MergeRequest& request);

/// Writes the merged table's sweep.csv and, unless no_plot, its heat maps; returns the CSV's path.
std::string write_merge_files(const SweepTable& merged, const MergeRequest& request);

}  // namespace mintime
