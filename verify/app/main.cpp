// The `mintime` command line on a terminal: the commands, and their exceptions as exit statuses.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "crash_report.hpp"

int main(int argc, char** argv) {
  using namespace mintime::cli;
  const std::vector<std::string> arguments(argv, argv + argc);
  install_crash_report(wants_json(arguments));
  try {
    CommandContext context;
    return run_command_line(arguments, context);
  } catch (...) {
    const std::exception_ptr exception = std::current_exception();
    const int status = report_exception(exception, std::cerr);
    // Under --json stdout carries one JSON object, on failure too.
    if (wants_json(arguments)) std::cout << error_json(exception, status) << std::endl;
    return status;
  }
}
