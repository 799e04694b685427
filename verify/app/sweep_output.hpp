#pragma once
// What `verify --sweep` and `merge` both do with a finished sweep: write its CSV, draw the heat
// maps, print the summary, and turn the verdict into the exit status.

#include <string>

#include "commands.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime::cli {

/// Writes the table's CSV to DIR/sweep.csv, the heat maps when `plot` (all or none, atomically),
/// prints the summary (table, or JSON when `json`) to the context, which keeps the JSON, and
/// returns the exit status of the sweep's verdict.
int finish_sweep(const SweepTable& table, const std::string& directory, bool plot, bool json, const std::string& what,
                 CommandContext& context);

}  // namespace mintime::cli
