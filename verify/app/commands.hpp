#pragma once
// Subcommands of the `mintime` command line. Each adds itself to the app and sets `run`, which
// is called after parsing; run returns the exit status. Each is a front end over a typed request
// of the library (the Python module is the other).

#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace mintime::cli {

/// Exit statuses shared by every subcommand: one per class of outcome.
enum ExitStatus : int {
  exit_ok = 0,
  exit_check_failed = 1,     ///< a check failed
  exit_bad_input = 2,        ///< InvalidInput, a parse error
  exit_solver_failed = 3,    ///< NumericalFailure, or a solve that did not converge: unverified
  exit_io_error = 4,         ///< OutputError
  exit_internal_error = 70,  ///< a bug in mintime (std::logic_error, anything unexpected): sysexits' EX_SOFTWARE
};

/// Where a command's text goes (the terminal's streams), and the JSON that --json prints.
class CommandContext {
 public:
  /// std::cout.
  [[nodiscard]] std::ostream& out();
  /// std::cerr.
  [[nodiscard]] std::ostream& err();

  nlohmann::json json;  ///< what --json prints; null for --list-checks
};

/// Adds `mintime reproduce`; `run` is set when it is the chosen subcommand.
void add_reproduce_command(CLI::App& app, std::function<int()>& run, CommandContext& context);
/// Adds `mintime verify`.
void add_verify_command(CLI::App& app, std::function<int()>& run, CommandContext& context);
/// Adds `mintime merge`.
void add_merge_command(CLI::App& app, std::function<int()>& run, CommandContext& context);
/// Adds `mintime solve`.
void add_solve_command(CLI::App& app, std::function<int()>& run, CommandContext& context);

/// The whole `mintime` command line: parses `arguments` (the program's name first) and runs the
/// chosen command under `context`, returning its exit status. A CLI11 parse error (help and
/// --version included) is printed and mapped to 0 or exit_bad_input; every other exception
/// (InvalidInput, OutputError, a failed computation) propagates, for main to map.
int run_command_line(const std::vector<std::string>& arguments, CommandContext& context);

/// What an exception a command let through means, written to `err` as one line, and its exit
/// status: InvalidInput exit_bad_input, OutputError or a filesystem error exit_io_error,
/// NumericalFailure exit_solver_failed, anything else (a bug) exit_internal_error.
int report_exception(const std::exception_ptr& exception, std::ostream& err);

/// True when `arguments` ask for --json: then stdout carries one JSON object, on failure too.
bool wants_json(const std::vector<std::string>& arguments);

/// A failure as the JSON object --json prints in place of a result: {"status": "error",
/// "error": {"class", "exit_status", "message", and for bad input "option", "value",
/// "requirement"}}; `exception` null for a parse error, whose `message` is CLI11's.
std::string error_json(const std::exception_ptr& exception, int exit_status, const std::string& message = "");

}  // namespace mintime::cli
