# solvers/: optimal-control problems, their transcriptions, and the Ipopt back end.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)
# Boost.Odeint (header-only) integrates the arcs of the switching-time refinement; used only in
# sources, so the installed package does not need Boost.
find_package(Boost 1.74 REQUIRED)

mintime_add_library(mintime_solvers solvers
  src/problem.cpp
  src/expression_graph.cpp
  src/expression_problem.cpp
  src/transcription.cpp
  src/multiphase_problem.cpp
  src/double_integrator_problem.cpp
  src/harmonic_oscillator_problem.cpp
  src/arm_problems.cpp
  src/dubins_car_problem.cpp
  src/ipopt_solver.cpp
  src/ipopt_attempt.cpp
  src/ipopt_options.cpp
  src/transcription_nlp.cpp
  src/solve_result.cpp
  src/collocation_trajectory.cpp
  src/ipopt_application.cpp
  src/warm_start.cpp
  src/switching_time_solver.cpp
  src/switch_aligned_mesh.cpp
  src/multifrontal_ldlt.cpp
  src/multifrontal_analysis.cpp
  src/ma27_bridge.cpp
  src/ipopt_status.cpp
  src/arc_integrator.cpp
  src/arc_structure.cpp
  src/bang_bang_trajectory.cpp
  src/arc_nlp.cpp
  src/pontryagin_certificate.cpp
  src/switching_time_refinement.cpp)
target_link_libraries(mintime_solvers
  PUBLIC mintime::core
  PRIVATE PkgConfig::IPOPT NLopt::nlopt $<BUILD_INTERFACE:Boost::headers>)
