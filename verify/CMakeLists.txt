# verify/: the checks, the reports and the `mintime` command line.
mintime_add_library(mintime_verify verify
  src/angle_parse.cpp
  src/atomic_file.cpp
  src/output_transaction.cpp
  src/gnuplot.cpp
  src/monte_carlo.cpp
  src/paper_figures.cpp
  src/parallel_for.cpp
  src/process_pool.cpp
  src/sweep.cpp
  src/sweep_budget.cpp
  src/sweep_parameter_line.cpp
  src/sweep_state_result.cpp
  src/sweep_table.cpp
  src/sweep_heat_maps.cpp
  src/flag_names.cpp
  src/request_options.cpp
  src/solve_request.cpp
  src/reproduce_request.cpp
  src/version.cpp
  src/reproduction.cpp
  src/solve_report.cpp
  src/law_library.cpp
  src/refinement_report.cpp
  src/check.cpp
  src/check_text.cpp
  src/check_catalog.cpp
  src/verification.cpp
  src/verification_report.cpp
  src/paper_closed_loop.cpp
  src/paper_collocation_checks.cpp
  src/paper_hjb_checks.cpp
  src/closed_loop.cpp
  src/optimum_search.cpp
  src/problem_verification.cpp
  src/closed_loop_checks.cpp
  src/optimum_checks.cpp
  src/claimed_value_checks.cpp
  src/coverage_checks.cpp
  src/torque_feasible_law.cpp
  src/problem_sweep.cpp)
target_link_libraries(mintime_verify
  PUBLIC mintime::core mintime::solvers nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(mintime_verify PRIVATE MINTIME_VERSION="${PROJECT_VERSION}")

# The command line's commands, a library of their own so that the terminal (app/main.cpp) and the
# Python module (python/) run the same parsing and the same commands. Not installed.
add_library(mintime_command_line STATIC app/command_line.cpp app/arm_options.cpp app/progress_bar.cpp
  app/sweep_output.cpp app/merge_command.cpp app/reproduce_command.cpp app/solve_command.cpp app/verify_command.cpp
  app/verification_laws.cpp app/verify_problem_command.cpp)
target_link_libraries(mintime_command_line PUBLIC mintime::verify CLI11::CLI11 PRIVATE mintime_warnings)
# The command line's helpers (angle parsing, files, worker processes, gnuplot, the version) are
# verify/'s private headers, in src/: not installed, not part of the API.
target_include_directories(mintime_command_line PUBLIC app src)

# The getrusage the `mintime` executable answers Ipopt's timers with (app/cached_getrusage.hpp):
# the executable's private business, linked by it, its test and the benchmarks that measure it;
# no library of mintime's uses it and it is not installed.
add_library(mintime_cached_getrusage STATIC app/cached_getrusage.cpp)
target_include_directories(mintime_cached_getrusage PUBLIC app)
target_link_libraries(mintime_cached_getrusage PRIVATE Threads::Threads mintime_warnings)

# app/getrusage_override.cpp: this executable's getrusage, the cached one.
add_executable(mintime app/main.cpp app/getrusage_override.cpp)
target_link_libraries(mintime PRIVATE mintime_command_line mintime_cached_getrusage mintime_warnings)
