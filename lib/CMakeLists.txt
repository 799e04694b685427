# lib/: the model and the laws. Eigen only; no solver here.
mintime_add_library(mintime_core core
  src/error.cpp
  src/call_control.cpp
  src/printf_string.cpp
  src/arm_parameters.cpp
  src/double_integrator.cpp
  src/energy_check.cpp
  src/arm_simulation.cpp
  src/joint_laws.cpp
  src/control_law.cpp
  src/law_mutants.cpp
  src/feedback_linearized_law.cpp
  src/joint_observer.cpp
  src/measurement_noise.cpp
  src/fast_sincos.cpp
  src/batched_laws.cpp)
target_link_libraries(mintime_core PUBLIC Eigen3::Eigen)
