// The `mintime` command line on a terminal: the mapping from errors to exit statuses.

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mintime/error.hpp"

int main(int argc, char** argv) {
  using namespace mintime::cli;
  try {
    CommandContext context;
    return run_command_line(std::vector<std::string>(argv, argv + argc), context);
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
