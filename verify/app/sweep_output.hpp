#pragma once
// What `verify --sweep` and `merge` both print of a finished sweep, and its verdict as the exit status.

#include <string>

#include "commands.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime::cli {

/// Prints the summary of a sweep whose files are written (`csv_path`; heat maps when `plot`) to
/// the context as text, or as JSON when `json`, and returns the exit status of its verdict.
int report_sweep(const SweepTable& table, const std::string& csv_path, bool plot, bool json,
                 const std::string& command, CommandContext& context);

}  // namespace mintime::cli
