# Numbered runnable examples; each is also run by CTest and checked against its known answer.
foreach(example 01_dubins_car 02_triple_integrator 04_minimum_energy 05_circle_target 06_actuator_gain
        07_two_phases)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE mintime::solvers mintime_warnings)
endforeach()
foreach(example 03_harmonic_oscillator 09_asymmetric_double_integrator)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE mintime::verify mintime_warnings)
endforeach()
if(MINTIME_BUILD_TESTS)
  # 2 + atan(4/3) = 2.927295; Hermite–Simpson at N = 40 is within 1e-5 of it; the straight
  # segment is singular, so the refinement declines.
  add_test(NAME example_01_dubins_car COMMAND example_01_dubins_car)
  set_tests_properties(example_01_dubins_car PROPERTIES PASS_REGULAR_EXPRESSION
                       "tf = 2\\.92729[0-9].*refinement not-applicable: an interior")
  # Exact up to the NLP tolerance: 4.000000 printed.
  add_test(NAME example_02_triple_integrator COMMAND example_02_triple_integrator)
  set_tests_properties(example_02_triple_integrator PROPERTIES PASS_REGULAR_EXPRESSION "tf = 4\\.000000")
  # The semicircle law is the optimal feedback: every check passes, the refined optimum is
  # π + atan(1/2) = 3.605240263 s to its 1e-10, and each of the five wrong laws fails (exit
  # status 0 only when all of that holds).
  add_test(NAME example_03_harmonic_oscillator COMMAND example_03_harmonic_oscillator)
  set_tests_properties(example_03_harmonic_oscillator PROPERTIES PASS_REGULAR_EXPRESSION
                       "verdict: pass.*T\\* = 3\\.605240263 s.*sound: the correct law passes and every wrong one fails")
  # The asymmetric double integrator's curve law passes, its optimum is √6 = 2.449489743 s to its
  # 1e-10, and each of the five wrong laws fails.
  add_test(NAME example_09_asymmetric_double_integrator COMMAND example_09_asymmetric_double_integrator)
  set_tests_properties(example_09_asymmetric_double_integrator PROPERTIES PASS_REGULAR_EXPRESSION
                       "verdict: pass.*T\\* = 2\\.449489743 s.*sound: the correct law passes and every wrong one fails")
  # The continuous optimum sampled (example's comment): J = 12, u(0) = 6, u(T) = -6 to 1e-6
  # either side (the NLP's tolerance is 1e-8).
  add_test(NAME example_04_minimum_energy COMMAND example_04_minimum_energy)
  set_tests_properties(example_04_minimum_energy PROPERTIES PASS_REGULAR_EXPRESSION
                       "J = (12\\.000000|11\\.999999).*tf = 1\\.000000000.*u\\(0\\) = (6\\.000000|5\\.999999)[0-9]*, u\\(T\\) = -(6\\.000000|5\\.999999)")
  # u = 1 throughout, integrated exactly: tf = sqrt(2(sqrt 2 - 1)) = 0.9101797211 to 1e-9, on the
  # circle to 1e-8 (the NLP's constraint tolerance).
  add_test(NAME example_05_circle_target COMMAND example_05_circle_target)
  set_tests_properties(example_05_circle_target PROPERTIES PASS_REGULAR_EXPRESSION
                       "tf = 0\\.91017972[01].*psi = (1\\.00000000|0\\.99999999).*u\\(0\\) = (1\\.000000|0\\.999999)")
  # The continuous optimum (example's comment): p = 2, J = 9, u(0) = 3, u(T) = -3 to 1e-6 either
  # side (the NLP's tolerance is 1e-8).
  add_test(NAME example_06_actuator_gain COMMAND example_06_actuator_gain)
  set_tests_properties(example_06_actuator_gain PROPERTIES PASS_REGULAR_EXPRESSION
                       "p = (2\\.000000|1\\.999999).*J = (9\\.000000|8\\.999999).*u\\(0\\) = (3\\.000000|2\\.999999)[0-9]*, u\\(T\\) = -(3\\.000000|2\\.999999)")
  # Exact at any N (example's comment): T1 = 1, T2 = 1/2, tf = 3/2, hand-over at 1/2 with speed
  # 1, to 1e-6 either side (the NLP's tolerance is 1e-8).
  add_test(NAME example_07_two_phases COMMAND example_07_two_phases)
  set_tests_properties(example_07_two_phases PROPERTIES PASS_REGULAR_EXPRESSION
                       "T1 = (1\\.000000|0\\.999999).*T2 = (0\\.500000|0\\.499999).*tf = (1\\.500000|1\\.499999).*x = (0\\.500000|0\\.499999)[0-9]* with speed (1\\.000000|0\\.999999)")
endif()
if(MINTIME_BUILD_TESTS AND MINTIME_BUILD_PYTHON)
  # The Python notebook (docs/examples/08_python_notebook.py) without a display: the refined tf is
  # 2√π = 3.544907701811 to 1e-12, the paper's law passes and its negation fails, the arm arrives
  # at the paper's 3.23 and 3.55 s (±0.01 s, as the paper prints them), and both figures are written.
  add_test(NAME example_08_python_notebook
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/08_python_notebook.py
                   ${CMAKE_CURRENT_BINARY_DIR}/python-notebook)
  set_tests_properties(example_08_python_notebook PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mpl"
    PASS_REGULAR_EXPRESSION
    "refined tf = 3\\.54490770181[0-9].*paper law: verdict: pass.*sign error: verdict: fail.*joint arrival 3\\.2[234] s.*joint arrival 3\\.5[456] s.*figures written: arm\\.png, double_integrator\\.png")
  # A problem written in Python (docs/examples/10_python_problem.py): the compiled
  # harmonic_oscillator_problem from the same start refines to tf = 4.747930311996 (arcs 0.5234,
  # pi, 1.0829), which the recorded one must match to 1e-11; the semicircle law passes, velocity
  # damping fails by the gap, and the figure is written.
  add_test(NAME example_10_python_problem
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/10_python_problem.py
                   ${CMAKE_CURRENT_BINARY_DIR}/python-problem)
  set_tests_properties(example_10_python_problem PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mpl"
    PASS_REGULAR_EXPRESSION
    "refined tf = 4\\.7479303119[0-9]* s.*certificate: passed.*semicircle law: verdict: pass.*damping law: verdict: fail, failed: [a-z_., ]*gap\\.arrival.*figures written: oscillator\\.png")
endif()
