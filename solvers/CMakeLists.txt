# solvers/: optimal-control problems, their transcriptions, and the Ipopt back end.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)

mintime_add_library(mintime_solvers solvers
  src/problem.cpp
  src/transcription.cpp
  src/double_integrator_problem.cpp
  src/arm_problems.cpp
  src/ipopt_solver.cpp
  src/switching_time_solver.cpp
  src/switch_aligned_mesh.cpp
  src/multifrontal_ldlt.cpp
  src/ma27_bridge.cpp)
target_link_libraries(mintime_solvers
  PUBLIC mintime::core
  PRIVATE PkgConfig::IPOPT NLopt::nlopt)
