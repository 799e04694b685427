cmake_minimum_required(VERSION 3.25)
project(mintime VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Numerical verification of minimum-time control laws")

option(MINTIME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MINTIME_BUILD_BENCHMARKS "Build the Google Benchmark suites" OFF)
option(MINTIME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MINTIME_BUILD_PYTHON "Build the Python package (pybind11, NumPy; python/)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings for the project's own targets only (system headers stay quiet).
add_library(mintime_warnings INTERFACE)
target_compile_options(mintime_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(MINTIME_BUILD_PYTHON)
  # The static libraries go into the Python extension, a shared object. No semantic
  # interposition: their calls to one another stay direct and inlinable, as in the executables.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()
if(MINTIME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# Before the subdirectories: their INSTALL_INTERFACE include directories use
# CMAKE_INSTALL_INCLUDEDIR, which is empty on a first configure until this runs.
include(GNUInstallDirs)
include(cmake/mintime_add_library.cmake)

add_subdirectory(lib)
add_subdirectory(solvers)
add_subdirectory(verify)
if(MINTIME_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(MINTIME_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(docs/examples)
if(MINTIME_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(CMakePackageConfigHelpers)
# One export set per component, so that find_package(mintime COMPONENTS core) needs only Eigen.
foreach(component core solvers verify)
  set(targets mintime_${component})
  if(component STREQUAL "verify")
    list(APPEND targets mintime)  # the executable
  endif()
  install(TARGETS ${targets} EXPORT mintime_${component}Targets
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT mintime_${component}Targets NAMESPACE mintime:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mintime)
endforeach()
install(DIRECTORY lib/include/ solvers/include/ verify/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
configure_package_config_file(cmake/mintimeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mintimeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mintime)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mintimeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mintimeConfig.cmake ${PROJECT_BINARY_DIR}/mintimeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mintime)
