# solvers/: optimal-control problems, their transcriptions, and the Ipopt back end.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)

add_library(mintime_solvers
  src/problem.cpp
  src/transcription.cpp
  src/double_integrator_problem.cpp
  src/arm_problems.cpp
  src/ipopt_solver.cpp
  src/switching_time_solver.cpp
  src/switch_aligned_mesh.cpp)
add_library(mintime::solvers ALIAS mintime_solvers)
set_target_properties(mintime_solvers PROPERTIES EXPORT_NAME solvers)
target_include_directories(mintime_solvers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mintime_solvers
  PUBLIC mintime::core
  PRIVATE PkgConfig::IPOPT NLopt::nlopt $<BUILD_INTERFACE:mintime_warnings>)
