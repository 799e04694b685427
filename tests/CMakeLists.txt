# GoogleTest suites, one executable per source folder, discovered by CTest.
include(GoogleTest)

add_executable(mintime_lib_tests
  lib/double_integrator_test.cpp
  lib/arm_dynamics_test.cpp
  lib/energy_check_test.cpp
  lib/arm_simulation_test.cpp
  lib/controller_kernels_test.cpp
  lib/joint_observer_test.cpp
  lib/measurement_noise_test.cpp
  lib/noisy_closed_loop_test.cpp
  lib/law_mutants_test.cpp)
target_link_libraries(mintime_lib_tests PRIVATE mintime::core GTest::gtest_main mintime_warnings)
gtest_discover_tests(mintime_lib_tests DISCOVERY_TIMEOUT 60)

add_executable(mintime_solvers_tests
  solvers/transcription_test.cpp
  solvers/enum_names_test.cpp
  solvers/double_integrator_solve_test.cpp
  solvers/warm_start_test.cpp
  solvers/arm_problems_test.cpp
  solvers/switching_time_solver_test.cpp
  solvers/switch_aligned_mesh_test.cpp
  solvers/second_order_dual_test.cpp
  solvers/taped_dual_test.cpp
  solvers/multifrontal_ldlt_test.cpp
  solvers/multifrontal_analysis_test.cpp
  solvers/collocation_trajectory_test.cpp
  solvers/arc_integrator_test.cpp
  solvers/arc_structure_test.cpp
  solvers/pontryagin_certificate_test.cpp
  solvers/switching_time_refinement_test.cpp
  solvers/parameters_and_time_test.cpp
  solvers/multiphase_problem_test.cpp
  solvers/refinement_sample_test.cpp
  solvers/expression_problem_test.cpp)
target_link_libraries(mintime_solvers_tests PRIVATE mintime::solvers GTest::gtest_main mintime_warnings)
gtest_discover_tests(mintime_solvers_tests DISCOVERY_TIMEOUT 60)

add_executable(mintime_verify_tests
  verify/angle_parse_test.cpp
  verify/monte_carlo_test.cpp
  verify/process_pool_test.cpp
  verify/call_control_test.cpp
  verify/atomic_file_test.cpp
  verify/output_transaction_test.cpp
  verify/reproduce_cli_test.cpp
  verify/reproduce_noise_cli_test.cpp
  verify/solve_cli_test.cpp
  verify/sweep_test.cpp
  verify/sweep_parameter_line_test.cpp
  verify/sweep_cli_test.cpp
  verify/verification_test.cpp
  verify/verify_cli_test.cpp
  verify/soundness_cli_test.cpp
  verify/law_library_cli_test.cpp
  verify/law_isolation_cli_test.cpp
  verify/full_disk_cli_test.cpp
  verify/problem_verification_test.cpp
  verify/verify_problem_cli_test.cpp
  verify/problem_sweep_test.cpp
  verify/check_catalog_test.cpp
  verify/exit_status_cli_test.cpp
  verify/bad_input_fuzz_test.cpp
  verify/cached_getrusage_test.cpp
  verify/report_exception_test.cpp
  verify/solve_request_test.cpp
  verify/reproduce_request_test.cpp
  verify/verify_request_test.cpp
  verify/sampled_optimal_law_test.cpp)
target_link_libraries(mintime_verify_tests PRIVATE mintime::verify mintime_command_line mintime_cached_getrusage
                                                   GTest::gtest_main mintime_warnings)
target_include_directories(mintime_verify_tests PRIVATE ${MINTIME_VERIFY_PRIVATE_DIRS})  # its private helpers
target_compile_definitions(mintime_verify_tests PRIVATE MINTIME_CLI="$<TARGET_FILE:mintime>"
                           MINTIME_TEST_LAWS="${PROJECT_BINARY_DIR}/test-laws"
                           MINTIME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(mintime_verify_tests mintime)

# Laws compiled elsewhere, as a user would: C against mintime/law_abi.h alone, each a shared
# library that `mintime verify --law-library` loads (tests/verify/law_library_cli_test.cpp).
enable_language(C)
foreach(law switching_curve_law sign_error_law remembering_law no_law_symbol nan_law arm_pd_law stopping_law
            hostile_law data_symbol_law)
  add_library(test_law_${law} MODULE verify/laws/${law}.c)
  target_include_directories(test_law_${law} PRIVATE ${PROJECT_SOURCE_DIR}/verify/include)
  target_compile_options(test_law_${law} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(test_law_${law} PRIVATE m)
  set_target_properties(test_law_${law} PROPERTIES PREFIX "" OUTPUT_NAME ${law}
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-laws)
  add_dependencies(mintime_verify_tests test_law_${law})
endforeach()
# A test that cannot run here (GTEST_SKIP: no tmpfs to mount) is reported skipped, never passed.
gtest_discover_tests(mintime_verify_tests DISCOVERY_TIMEOUT 60 PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The installed package works from another project (find_package(mintime), link, run).
add_test(NAME Install.ConsumerFindsLinksAndRuns
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-check
          "-DPYTHON=$<$<BOOL:${MINTIME_BUILD_PYTHON}>:${Python3_EXECUTABLE}>" -DPYTHON_SITE_DIR=${MINTIME_PYTHON_SITE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)

# `pip install .` into a fresh virtual environment, offline (tests/install/check_pip_install.cmake).
if(MINTIME_BUILD_PYTHON)
  add_test(NAME Install.PipInstallsIntoAFreshEnvironment
    COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pip-check -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_pip_install.cmake)
endif()

# The Python package (python/), by pytest through CTest: one test per file, the package from the
# build tree, the command line beside it to compare with (tests/python/conftest.py).
if(MINTIME_BUILD_PYTHON)
  foreach(suite solve verify reproduce problem phases typing progress)
    add_test(NAME Python.${suite}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(Python.${suite} PROPERTIES ENVIRONMENT
                         "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MINTIME_CLI=$<TARGET_FILE:mintime>")
  endforeach()
endif()
