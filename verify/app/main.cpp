// The `mintime` command line on a terminal: the commands, and their exceptions as exit statuses.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace mintime::cli;
  try {
    CommandContext context;
    return run_command_line(std::vector<std::string>(argv, argv + argc), context);
  } catch (...) {
    return report_exception(std::current_exception(), std::cerr);
  }
}
