# `pip install .` into a fresh virtual environment, offline, as docs/python.md tells a user to: the
# environment sees Debian's NumPy and setuptools (--system-site-packages), pip builds the wheel
# from the source tree (pyproject.toml, setup.py) with the CMake build folder BUILD already
# configured for this interpreter (MINTIME_CMAKE_BUILD_DIR: nothing rebuilt when it is up to date),
# installs it, and from an empty folder the environment's mintime imports from its own
# site-packages, with its type stub, and solves a problem written in Python.
# Usage: cmake -DPYTHON=<python3> -DSOURCE=<source dir> -DBUILD=<build dir> -DWORK=<scratch dir> -P check_pip_install.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/empty")
set(pip "${WORK}/venv/bin/python;-m;pip;install;--no-build-isolation;--no-index;--no-cache-dir;--quiet;${SOURCE}")
set(check "import os, mintime, mintime.examples; r = mintime.solve(mintime.examples.oscillator(), intervals=30); \
print(mintime.__file__, mintime.__version__, r.status, os.path.isfile(os.path.join(os.path.dirname(mintime.__file__), '__init__.pyi')))")
foreach(step
    "${PYTHON};-m;venv;--system-site-packages;${WORK}/venv"
    "${CMAKE_COMMAND};-E;env;MINTIME_CMAKE_BUILD_DIR=${BUILD};${pip}")
  execute_process(COMMAND ${step} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed: ${step}\n${out}\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH ${WORK}/venv/bin/python -c "${check}"
                WORKING_DIRECTORY ${WORK}/empty RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "^${WORK}/venv/lib/python[0-9.]+/site-packages/mintime/__init__.py [0-9.]+ converged True")
  message(FATAL_ERROR "the package pip installed: ${status}\n${out}\n${err}")
endif()
message(STATUS "pip installed the package into a fresh environment, which imported it and solved: ${out}")
