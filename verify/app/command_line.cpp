// The `mintime` command line as one call: its subcommands, the checks every option shares, parsing.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "request_options_cli.hpp"
#include "mintime/error.hpp"
#include "version.hpp"

namespace mintime::cli {
namespace {

// Checks every option of every subcommand shares.
void add_shared_checks(CLI::App& app) {
  // An empty value is never meaningful, and CLI11 would read '' as 0 for a number.
  const CLI::Validator non_empty(
      [](std::string& value) { return value.empty() ? std::string("must not be empty") : std::string(); }, "");
  // NaN and infinities are no value for a number option (a range check lets NaN through).
  const CLI::Validator finite(
      [](std::string& value) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        return end != value.c_str() && *end == '\0' && !std::isfinite(v) ? std::string("must be finite")
                                                                         : std::string();
      },
      "");
  for (CLI::App* command : app.get_subcommands({}))
    for (CLI::Option* option : command->get_options()) {
      if (option->get_type_size_max() > 0) option->check(non_empty);
      if (option->get_type_name().rfind("FLOAT", 0) == 0) option->check(finite);
    }
}

}  // namespace

std::ostream& CommandContext::out() { return std::cout; }

std::ostream& CommandContext::err() { return std::cerr; }

int run_command_line(const std::vector<std::string>& arguments, CommandContext& context) {
  CLI::App app{
      "mintime: numerical verification of minimum-time control laws.\n"
      "Exit status: 0 ok, 1 a check failed, 2 bad input, 3 a solver or computation failed (unverified), "
      "4 output could not be written, 70 an internal error (a bug in mintime).",
      "mintime"};
  app.set_version_flag("--version", mintime_version());
  app.require_subcommand(1);
  std::function<int()> run;
  add_verify_command(app, run, context);
  add_reproduce_command(app, run, context);
  add_solve_command(app, run, context);
  add_merge_command(app, run, context);
  add_shared_checks(app);
  // `--name=` with nothing after it would make CLI11 take the next argument as the value (a
  // `--csv= --intervals=1.5` wrote a file named "--intervals=1.5"): refused by the option's name.
  for (std::size_t k = 1; k < arguments.size(); ++k) {
    const std::string& argument = arguments[k];
    if (argument.size() > 3 && argument.rfind("--", 0) == 0 && argument.back() == '=' &&
        argument.find('=') == argument.size() - 1) {
      const std::string name = argument.substr(0, argument.size() - 1);
      std::cerr << name << ": must not be empty\nRun with --help for more information.\n";
      return exit_bad_input;
    }
  }
  std::vector<const char*> argv;
  for (const std::string& argument : arguments) argv.push_back(argument.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);  // prints help, version, or the error
    if (status == 0) return exit_ok;
    if (wants_json(arguments)) std::cout << error_json(nullptr, exit_bad_input, error.what()) << std::endl;
    return exit_bad_input;
  }
  return run();
}

void add_list_options_flag(CLI::App& command, std::function<std::string()> markdown) {
  command.add_flag_callback(
      "--list-options",
      [markdown = std::move(markdown)] {
        std::cout << markdown();
        throw CLI::Success();  // parsing ends here, exit status 0
      },
      "print this command's options (flag, Python keyword, kind, default, description) as a Markdown table, "
      "and exit");
}

const char* cli_type_name(OptionKind kind) {
  switch (kind) {
    case OptionKind::Number:
      return "FLOAT";
    case OptionKind::Integer:
      return "INT";
    default:
      return "TEXT";
  }
}

bool wants_json(const std::vector<std::string>& arguments) {
  return std::find(arguments.begin(), arguments.end(), "--json") != arguments.end();
}

namespace {

// The class of an exit status, as error_json names it.
const char* error_class(int exit_status) {
  switch (exit_status) {
    case exit_bad_input: return "bad_input";
    case exit_io_error: return "output";
    case exit_solver_failed: return "numerical_failure";
    default: return "internal";
  }
}

}  // namespace

std::string error_json(const std::exception_ptr& exception, int exit_status, const std::string& message) {
  nlohmann::json error = {{"class", error_class(exit_status)}, {"exit_status", exit_status}, {"message", message}};
  if (exception) {
    try {
      std::rethrow_exception(exception);
    } catch (const InvalidInput& e) {
      error["message"] = e.what();
      error["option"] = e.field();
      error["value"] = e.value();
      error["requirement"] = e.requirement();
    } catch (const std::exception& e) {
      error["message"] = e.what();
    } catch (...) {
      error["message"] = "an exception of unknown type";
    }
  }
  return nlohmann::json{{"status", "error"}, {"error", error}}.dump();
}

int report_exception(const std::exception_ptr& exception, std::ostream& err) {
  try {
    std::rethrow_exception(exception);
  } catch (const InvalidInput& error) {
    err << "mintime: error: " << error.what() << "\n";
    return exit_bad_input;
  } catch (const OutputError& error) {
    err << "mintime: error: " << error.what() << "\n";
    return exit_io_error;
  } catch (const std::filesystem::filesystem_error& error) {  // a directory that cannot be made
    err << "mintime: error: " << error.what() << "\n";
    return exit_io_error;
  } catch (const NumericalFailure& error) {
    // A computation that could not be completed: a recursion that did not converge, a law that
    // returned NaN, a worker process that died.
    err << "mintime: failed: " << error.what() << "\n";
    return exit_solver_failed;
  } catch (const std::exception& error) {
    // Everything else is a bug: a broken invariant (std::logic_error) or the unexpected.
    err << "mintime: internal error: " << error.what() << " (a bug in mintime " << mintime_version()
        << "; please report it with the command that led to it)\n";
  } catch (...) {
    err << "mintime: internal error: an exception of unknown type (a bug in mintime " << mintime_version() << ")\n";
  }
  return exit_internal_error;
}

}  // namespace mintime::cli
