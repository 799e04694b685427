#pragma once
// What `verify --sweep` and `merge` both do with a finished sweep CSV: write it, draw the heat
// maps, print the summary, and turn the verdict into the exit status.

#include <string>

#include "commands.hpp"

namespace mintime::cli {

/// Writes `csv` to DIR/sweep.csv (atomically), the heat maps when `plot`, prints the summary
/// (table, or JSON when `json`) to the context, which keeps the JSON, and returns the exit
/// status of the sweep's verdict.
int finish_sweep(const std::string& csv, const std::string& directory, bool plot, bool json, const std::string& what,
                 CommandContext& context);

}  // namespace mintime::cli
