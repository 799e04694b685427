#pragma once
// Subcommands of the `mintime` command line. Each adds itself to the app and sets `run`, which
// is called after parsing; run returns the exit status. The terminal (main.cpp) and the Python
// module (python/) run the same commands: the context says where their output goes.

#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "mintime/control_law.hpp"
#include "mintime/reproduction.hpp"
#include "mintime/solve_report.hpp"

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

/// A law a front end hands to `verify` in place of --law (a Python callable): its name, and the
/// law made for the problem's n states and m controls, which the command knows.
struct FrontEndLaw {
  std::string name;
  std::function<LawUnderTest(int n, int m)> make;
};

/// Where a command's text goes and what a front end other than the terminal gets back from it:
/// the JSON that --json prints, whether or not --json was given, and the reports behind it.
class CommandContext {
 public:
  /// print = false: nothing on stdout or stderr (a front end that reads the reports instead).
  explicit CommandContext(bool print = true);
  /// std::cout, or a stream that drops everything.
  [[nodiscard]] std::ostream& out();
  /// std::cerr, or a stream that keeps the text for errors().
  [[nodiscard]] std::ostream& err();
  /// What went to err() when the context does not print.
  [[nodiscard]] std::string errors() const { return errors_.str(); }
  /// Whether out() and err() are the terminal's streams.
  [[nodiscard]] bool prints() const { return print_; }

  /// verify: the law under test in place of --law.
  std::optional<FrontEndLaw> law;
  nlohmann::json json;                             ///< what --json prints; null for --list-checks
  std::optional<SolveReport> solve;                ///< solve's report
  std::optional<ReproductionReport> reproduction;  ///< reproduce's report, without --runs

 private:
  bool print_;
  std::ostringstream errors_;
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
/// --version included) is printed and mapped to 0 or exit_bad_input when the context prints,
/// rethrown otherwise; every other exception (InvalidInput, OutputError, a failed computation)
/// propagates, for the front end to map.
int run_command_line(const std::vector<std::string>& arguments, CommandContext& context);

/// What an exception a command let through means, written to `err` as one line, and its exit
/// status: InvalidInput exit_bad_input, OutputError or a filesystem error exit_io_error,
/// NumericalFailure exit_solver_failed, anything else (a bug) exit_internal_error.
int report_exception(const std::exception_ptr& exception, std::ostream& err);

}  // namespace mintime::cli
