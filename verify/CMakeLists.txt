# verify/: the checks, the reports and the `mintime` command line.
add_library(mintime_verify
  src/angle_parse.cpp
  src/atomic_file.cpp
  src/gnuplot.cpp
  src/monte_carlo.cpp
  src/paper_figures.cpp
  src/parallel_for.cpp
  src/process_pool.cpp
  src/sweep.cpp
  src/version.cpp
  src/reproduction.cpp
  src/solve_report.cpp
  src/verification.cpp)
add_library(mintime::verify ALIAS mintime_verify)
set_target_properties(mintime_verify PROPERTIES EXPORT_NAME verify)
target_include_directories(mintime_verify PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mintime_verify
  PUBLIC mintime::core mintime::solvers nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads $<BUILD_INTERFACE:mintime_warnings>)
target_compile_definitions(mintime_verify PRIVATE MINTIME_VERSION="${PROJECT_VERSION}")

add_executable(mintime app/main.cpp app/arm_options.cpp app/progress_bar.cpp app/sweep_output.cpp app/merge_command.cpp app/reproduce_command.cpp app/solve_command.cpp app/verify_command.cpp)
target_link_libraries(mintime PRIVATE mintime::verify CLI11::CLI11 mintime_warnings)
