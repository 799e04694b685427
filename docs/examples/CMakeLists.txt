# Numbered runnable examples; each is also run by CTest and checked against its known answer.
foreach(example 01_dubins_car 02_triple_integrator)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE mintime::solvers mintime_warnings)
endforeach()
add_executable(example_03_harmonic_oscillator 03_harmonic_oscillator.cpp)
target_link_libraries(example_03_harmonic_oscillator PRIVATE mintime::verify mintime_warnings)
if(MINTIME_BUILD_TESTS)
  # 2 + atan(4/3) = 2.927295; Hermite–Simpson at N = 40 is within 1e-5 of it; the straight
  # segment is singular, so the refinement declines.
  add_test(NAME example_01_dubins_car COMMAND example_01_dubins_car)
  set_tests_properties(example_01_dubins_car PROPERTIES PASS_REGULAR_EXPRESSION
                       "tf = 2\\.92729[0-9].*refinement not-applicable: an interior")
  # Exact up to the NLP tolerance: 4.000000 printed.
  add_test(NAME example_02_triple_integrator COMMAND example_02_triple_integrator)
  set_tests_properties(example_02_triple_integrator PROPERTIES PASS_REGULAR_EXPRESSION "tf = 4\\.000000")
  # The semicircle law is the optimal feedback: every check passes (exit status 0), and the
  # refined optimum is π + atan(1/2) = 3.605240263 s to its 1e-10.
  add_test(NAME example_03_harmonic_oscillator COMMAND example_03_harmonic_oscillator)
  set_tests_properties(example_03_harmonic_oscillator PROPERTIES PASS_REGULAR_EXPRESSION
                       "verdict: pass.*T\\* = 3\\.605240263 s")
endif()
