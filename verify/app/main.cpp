// The `mintime` command line: subcommands, parsing, and the mapping from errors to exit statuses.

#include <iostream>

#include "commands.hpp"
#include "mintime/error.hpp"
#include "mintime/version.hpp"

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
  } catch (const std::exception& error) {
    std::cerr << "mintime: error: " << error.what() << "\n";
    return exit_io_error;
  }
}
