# verify/: the checks, the reports and the `mintime` command line. Its sources are in folders by
# concern: src/checks (one kind of check per file, the catalog), src/general (the general
# verifier, its closed loop and optimum search), src/paper (the paper's case and its
# reproduction), src/sweeps (sweeps, their table and heat maps, a worker's record), src/processes
# (worker processes, threads), src/requests (the commands' typed requests and option tables),
# src/reports (reports, figures, files, the version).
set(MINTIME_VERIFY_PRIVATE_DIRS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/checks ${CMAKE_CURRENT_SOURCE_DIR}/src/general ${CMAKE_CURRENT_SOURCE_DIR}/src/paper
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sweeps ${CMAKE_CURRENT_SOURCE_DIR}/src/processes
  ${CMAKE_CURRENT_SOURCE_DIR}/src/requests ${CMAKE_CURRENT_SOURCE_DIR}/src/reports
  CACHE INTERNAL "verify/'s private headers")
mintime_add_library(mintime_verify verify
  src/requests/angle_parse.cpp
  src/reports/atomic_file.cpp
  src/reports/output_transaction.cpp
  src/reports/gnuplot.cpp
  src/paper/monte_carlo.cpp
  src/reports/paper_figures.cpp
  src/processes/parallel_for.cpp
  src/processes/call_note.cpp
  src/processes/process_pool.cpp
  src/sweeps/sweep.cpp
  src/sweeps/sweep_budget.cpp
  src/sweeps/sweep_parameter_line.cpp
  src/sweeps/sweep_state_result.cpp
  src/sweeps/sweep_table.cpp
  src/sweeps/sweep_heat_maps.cpp
  src/sweeps/sweep_files.cpp
  src/requests/flag_names.cpp
  src/requests/request_options.cpp
  src/requests/solve_request.cpp
  src/requests/front_end_problem.cpp
  src/requests/reproduce_request.cpp
  src/requests/verification_laws.cpp
  src/requests/verify_request.cpp
  src/requests/verify_outcome_wire.cpp
  src/requests/verify_run.cpp
  src/requests/merge_request.cpp
  src/reports/version.cpp
  src/paper/reproduction.cpp
  src/reports/solve_report.cpp
  src/general/law_file.cpp
  src/general/law_library.cpp
  src/reports/refinement_report.cpp
  src/checks/check.cpp
  src/checks/check_text.cpp
  src/checks/check_catalog.cpp
  src/paper/verification.cpp
  src/reports/verification_report.cpp
  src/paper/paper_closed_loop.cpp
  src/paper/paper_collocation_checks.cpp
  src/paper/paper_hjb_checks.cpp
  src/general/closed_loop.cpp
  src/general/optimum_search.cpp
  src/general/problem_verification.cpp
  src/general/soundness.cpp
  src/general/optimal_replay_law.cpp
  src/checks/closed_loop_checks.cpp
  src/checks/optimum_checks.cpp
  src/checks/claimed_value_checks.cpp
  src/checks/coverage_checks.cpp
  src/general/torque_feasible_law.cpp
  src/sweeps/problem_sweep.cpp)
target_link_libraries(mintime_verify
  PUBLIC mintime::core mintime::solvers nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(mintime_verify PRIVATE MINTIME_VERSION="${PROJECT_VERSION}")
target_include_directories(mintime_verify PRIVATE ${MINTIME_VERIFY_PRIVATE_DIRS})

# The command line's commands, a library of their own so that the terminal (app/main.cpp) and the
# Python module (python/) run the same parsing and the same commands. Not installed.
add_library(mintime_command_line STATIC app/command_line.cpp app/crash_report.cpp app/progress_bar.cpp app/sweep_output.cpp
  app/merge_command.cpp app/reproduce_command.cpp app/solve_command.cpp app/verify_command.cpp)
target_link_libraries(mintime_command_line PUBLIC mintime::verify CLI11::CLI11 PRIVATE mintime_warnings)
# The command line's helpers (angle parsing, files, worker processes, gnuplot, the version) are
# verify/'s private headers, in src/'s folders: not installed, not part of the API.
target_include_directories(mintime_command_line PUBLIC app ${MINTIME_VERIFY_PRIVATE_DIRS})

# The getrusage the `mintime` executable answers Ipopt's timers with (app/cached_getrusage.hpp):
# the executable's private business, linked by it, its test and the benchmarks that measure it;
# no library of mintime's uses it and it is not installed.
add_library(mintime_cached_getrusage STATIC app/cached_getrusage.cpp)
target_include_directories(mintime_cached_getrusage PUBLIC app)
target_link_libraries(mintime_cached_getrusage PRIVATE Threads::Threads mintime_warnings)

# app/getrusage_override.cpp: this executable's getrusage, the cached one.
add_executable(mintime app/main.cpp app/getrusage_override.cpp)
target_link_libraries(mintime PRIVATE mintime_command_line mintime_cached_getrusage mintime_warnings)
