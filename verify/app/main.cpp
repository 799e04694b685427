// The `mintime` command line: subcommands, parsing, and the mapping from errors to exit statuses.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "mintime/error.hpp"
#include "version.hpp"

int main(int argc, char** argv) {
  using namespace mintime::cli;
  CLI::App app{"mintime: numerical verification of minimum-time control laws.\n"
               "Exit status: 0 ok, 1 a check failed, 2 bad input, 3 a solver failed, "
               "4 output could not be written.",
               "mintime"};
  app.set_version_flag("--version", mintime::mintime_version());
  app.require_subcommand(1);
  std::function<int()> run;
  add_verify_command(app, run);
  add_reproduce_command(app, run);
  add_solve_command(app, run);
  add_merge_command(app, run);
  // An empty value is never meaningful, and CLI11 would read '' as 0 for a number.
  const CLI::Validator non_empty(
      [](std::string& value) { return value.empty() ? std::string("must not be empty") : std::string(); }, "");
  // NaN and infinities are no value for a number option (a range check lets NaN through).
  const CLI::Validator finite(
      [](std::string& value) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        return end != value.c_str() && *end == '\0' && !std::isfinite(v) ? std::string("must be finite") : std::string();
      },
      "");
  for (CLI::App* command : app.get_subcommands({}))
    for (CLI::Option* option : command->get_options()) {
      if (option->get_type_size_max() > 0) option->check(non_empty);
      if (option->get_type_name().rfind("FLOAT", 0) == 0) option->check(finite);
    }
  // `--name=` with nothing after it would make CLI11 take the next argument as the value (a
  // `--csv= --intervals=1.5` wrote a file named "--intervals=1.5"): refused by the option's name.
  for (int k = 1; k < argc; ++k) {
    const std::string argument = argv[k];
    if (argument.size() > 3 && argument.rfind("--", 0) == 0 && argument.back() == '=' &&
        argument.find('=') == argument.size() - 1) {
      std::cerr << argument.substr(0, argument.size() - 1) << ": must not be empty\nRun with --help for more information.\n";
      return exit_bad_input;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);  // prints help, version, or the error
    return status == 0 ? exit_ok : exit_bad_input;
  }
  try {
    return run();
  } catch (const mintime::InvalidInput& error) {
    std::cerr << "mintime: error: " << error.what() << "\n";
    return exit_bad_input;
  } catch (const mintime::OutputError& error) {
    std::cerr << "mintime: error: " << error.what() << "\n";
    return exit_io_error;
  } catch (const std::filesystem::filesystem_error& error) {  // a directory that cannot be made
    std::cerr << "mintime: error: " << error.what() << "\n";
    return exit_io_error;
  } catch (const std::exception& error) {
    // Everything else is a computation that could not be completed: a solver, a recursion that
    // did not converge, a law that returned NaN, a worker process that died.
    std::cerr << "mintime: failed: " << error.what() << "\n";
    return exit_solver_failed;
  }
}
