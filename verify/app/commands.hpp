#pragma once
// Subcommands of the `mintime` command line. Each adds itself to the app and sets `run`, which
// main calls after parsing; run returns the exit status.

#include <CLI/CLI.hpp>
#include <functional>

namespace mintime::cli {

/// Exit statuses shared by every subcommand.
enum ExitStatus : int {
  exit_ok = 0,
  exit_check_failed = 1,
  exit_bad_input = 2,
  exit_solver_failed = 3,
  exit_io_error = 4,
};

/// Adds `mintime reproduce`; `run` is set when it is the chosen subcommand.
void add_reproduce_command(CLI::App& app, std::function<int()>& run);
/// Adds `mintime verify`.
void add_verify_command(CLI::App& app, std::function<int()>& run);
/// Adds `mintime merge`.
void add_merge_command(CLI::App& app, std::function<int()>& run);
/// Adds `mintime solve`.
void add_solve_command(CLI::App& app, std::function<int()>& run);

}  // namespace mintime::cli
