# Google Benchmark suites (MINTIME_BUILD_BENCHMARKS=ON); bench/run builds and records them.
find_package(benchmark REQUIRED)
# benchmark_getrusage.cpp: the executable's getrusage, counted (glibc's or the command line's answer).
add_executable(mintime_solve_benchmark solve_benchmark.cpp benchmark_getrusage.cpp)
target_link_libraries(mintime_solve_benchmark PRIVATE mintime::solvers mintime_cached_getrusage benchmark::benchmark
                                                      ${CMAKE_DL_LIBS} mintime_warnings)
target_include_directories(mintime_solve_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/solvers)  # problem_factory.hpp
add_executable(mintime_controller_benchmark controller_benchmark.cpp)
# SLEEF (libsleef-dev, found by pkg-config) is measured beside fast_sincos, not used by mintime.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
target_link_libraries(mintime_controller_benchmark PRIVATE mintime::solvers benchmark::benchmark PkgConfig::SLEEF
                                                           mintime_warnings)
add_executable(bench_report bench_report.cpp)
target_link_libraries(bench_report PRIVATE nlohmann_json::nlohmann_json mintime_warnings)
target_compile_definitions(bench_report PRIVATE
  MINTIME_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS_RELEASE}")
add_executable(mintime_verify_benchmark verify_benchmark.cpp benchmark_getrusage.cpp)
target_link_libraries(mintime_verify_benchmark PRIVATE mintime::verify mintime_cached_getrusage benchmark::benchmark
                                                       ${CMAKE_DL_LIBS} mintime_warnings)
# Law (22) in C, as a user compiles it (tests/verify/laws/), for the isolation benchmarks; the
# process pool's header (verify/'s private) runs it in a host process as `verify` does.
enable_language(C)
add_library(mintime_bench_law MODULE ${PROJECT_SOURCE_DIR}/tests/verify/laws/switching_curve_law.c)
target_include_directories(mintime_bench_law PRIVATE ${PROJECT_SOURCE_DIR}/verify/include)
target_link_libraries(mintime_bench_law PRIVATE m)
set_target_properties(mintime_bench_law PROPERTIES PREFIX "")
add_dependencies(mintime_verify_benchmark mintime_bench_law)
target_compile_definitions(mintime_verify_benchmark PRIVATE MINTIME_BENCH_LAW="$<TARGET_FILE:mintime_bench_law>")
target_include_directories(mintime_verify_benchmark PRIVATE ${MINTIME_VERIFY_PRIVATE_DIRS})
# A law in Python (MINTIME_BUILD_PYTHON): the interpreter embedded, the Python module's adapter.
if(MINTIME_BUILD_PYTHON)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Embed)
  find_package(pybind11 2.10 REQUIRED CONFIG)
  add_executable(mintime_python_benchmark python_law_benchmark.cpp ${PROJECT_SOURCE_DIR}/python/src/python_law.cpp)
  target_link_libraries(mintime_python_benchmark PRIVATE mintime::verify pybind11::embed benchmark::benchmark
                                                         mintime_warnings)
  target_include_directories(mintime_python_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/python/src)
  # pybind11's types are hidden, so the adapter holding them must be too (as in the module).
  set_target_properties(mintime_python_benchmark PROPERTIES CXX_VISIBILITY_PRESET hidden)
endif()
