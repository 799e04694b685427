# lib/: the model and the laws. Eigen only; no solver here.
add_library(mintime_core
  src/error.cpp
  src/arm_parameters.cpp
  src/coriolis_model.cpp
  src/double_integrator.cpp
  src/energy_check.cpp
  src/arm_simulation.cpp
  src/joint_laws.cpp
  src/joint_observer.cpp
  src/measurement_noise.cpp
  src/fast_sincos.cpp
  src/batched_laws.cpp)
add_library(mintime::core ALIAS mintime_core)
set_target_properties(mintime_core PROPERTIES EXPORT_NAME core)
target_include_directories(mintime_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mintime_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:mintime_warnings>)
