# python/: the `mintime` Python package, the command line's commands in-process (pybind11).
# Built into ${PROJECT_BINARY_DIR}/python/mintime, importable with that folder on PYTHONPATH;
# installed under lib/pythonX.Y/site-packages of the prefix.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(MINTIME_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/mintime)
pybind11_add_module(mintime_python MODULE src/module.cpp src/python_law.cpp src/python_problem.cpp
                    src/call_runner.cpp)
target_link_libraries(mintime_python PRIVATE mintime::verify mintime_warnings)
# verify/'s private helpers (files written atomically, the version, option names), not its API.
target_include_directories(mintime_python PRIVATE src ${MINTIME_VERIFY_PRIVATE_DIRS})
set_target_properties(mintime_python PROPERTIES OUTPUT_NAME _mintime LIBRARY_OUTPUT_DIRECTORY ${MINTIME_PYTHON_DIR})
set(MINTIME_PYTHON_SOURCES __init__.py symbolic.py problem.py phases.py examples.py py.typed)
foreach(file ${MINTIME_PYTHON_SOURCES})
  configure_file(mintime/${file} ${MINTIME_PYTHON_DIR}/${file} COPYONLY)
endforeach()
# The type stub, generated from the built package (its signatures come from the option tables).
list(TRANSFORM MINTIME_PYTHON_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/mintime/ OUTPUT_VARIABLE stub_inputs)
add_custom_command(OUTPUT ${MINTIME_PYTHON_DIR}/__init__.pyi
                   COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/generate_stub.py
                           ${MINTIME_PYTHON_DIR}/__init__.pyi
                   DEPENDS mintime_python ${stub_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/generate_stub.py
                   COMMENT "Generating the mintime package's type stub")
add_custom_target(mintime_python_stub ALL DEPENDS ${MINTIME_PYTHON_DIR}/__init__.pyi)

# The site-packages folder of the prefix, for the install test too (tests/install/check_install.cmake).
set(MINTIME_PYTHON_SITE_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
set(MINTIME_PYTHON_SITE_DIR ${MINTIME_PYTHON_SITE_DIR} PARENT_SCOPE)
install(TARGETS mintime_python LIBRARY DESTINATION ${MINTIME_PYTHON_SITE_DIR}/mintime)
install(FILES mintime/__init__.py mintime/symbolic.py mintime/problem.py mintime/phases.py mintime/examples.py
              mintime/py.typed
              ${MINTIME_PYTHON_DIR}/__init__.pyi DESTINATION ${MINTIME_PYTHON_SITE_DIR}/mintime)
