# Installs the build into WORK/prefix, configures and builds tests/install against it, runs it;
# then the model-only consumer (tests/install/core) where pkg-config finds no Ipopt and NLopt may
# not be looked up: COMPONENTS core must configure, build and run, COMPONENTS solvers must fail
# naming Ipopt. With PYTHON (the interpreter the package was built for), the installed Python
# package is imported from the prefix's PYTHON_SITE_DIR, solves a built-in problem and one written
# in Python (mintime.examples), and has its type stub and py.typed.
# Usage: cmake -DBUILD=<build dir> -DSOURCE=<tests/install> -DWORK=<scratch dir>
#              [-DPYTHON=<python3> -DPYTHON_SITE_DIR=<lib/pythonX.Y/site-packages>] -P check_install.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/no-pkgconfig")
set(without_solver_dependencies
    "${CMAKE_COMMAND};-E;env;PKG_CONFIG_LIBDIR=${WORK}/no-pkgconfig;PKG_CONFIG_PATH=;${CMAKE_COMMAND}")
set(core_configure "-S;${SOURCE}/core;-DCMAKE_PREFIX_PATH=${WORK}/prefix;-DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON")
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD};--prefix;${WORK}/prefix"
    "${CMAKE_COMMAND};-S;${SOURCE};-B;${WORK}/consumer;-DCMAKE_PREFIX_PATH=${WORK}/prefix;-DCMAKE_BUILD_TYPE=Release"
    "${CMAKE_COMMAND};--build;${WORK}/consumer"
    "${WORK}/consumer/consumer"
    "${without_solver_dependencies};${core_configure};-B;${WORK}/core"
    "${CMAKE_COMMAND};--build;${WORK}/core"
    "${WORK}/core/core_consumer")
  execute_process(COMMAND ${step} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed: ${step}\n${out}\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${without_solver_dependencies} ${core_configure} -B ${WORK}/solvers -DMINTIME_COMPONENT=solvers
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "needs Ipopt")
  message(FATAL_ERROR "COMPONENTS solvers without Ipopt: expected a failure naming Ipopt, got ${status}\n${out}\n${err}")
endif()
foreach(header angle_parse process_pool atomic_file gnuplot version)  # the command line's, private
  if(EXISTS "${WORK}/prefix/include/mintime/${header}.hpp")
    message(FATAL_ERROR "the private header ${header}.hpp was installed")
  endif()
endforeach()
if(PYTHON)
  # From an empty working directory, so that nothing but the prefix can provide the package.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${WORK}/prefix/${PYTHON_SITE_DIR}" ${PYTHON} -c
                          "import os, mintime, mintime.examples; r = mintime.solve(intervals=20); q = mintime.solve(mintime.examples.oscillator(), intervals=20); typed = all(os.path.isfile(os.path.join(os.path.dirname(mintime.__file__), f)) for f in ('__init__.pyi', 'py.typed')); print(mintime.__file__, r.status, q.status, 'typed' if typed else 'untyped')"
                  WORKING_DIRECTORY ${WORK}/no-pkgconfig
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT out MATCHES "^${WORK}/prefix/.* converged converged typed")
    message(FATAL_ERROR "the installed Python package: ${status}\n${out}\n${err}")
  endif()
  message(STATUS "the installed Python package imported from the prefix and solved: ${out}")
endif()
message(STATUS "installed package found, linked and ran; COMPONENTS core needs neither Ipopt nor NLopt")
