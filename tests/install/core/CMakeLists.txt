# A project that needs only mintime's model: find_package(mintime COMPONENTS ${MINTIME_COMPONENT})
# (core by default) without CMAKE_CXX_STANDARD, so C++20 must come from the imported target;
# check_install.cmake configures it where Ipopt and NLopt cannot be found.
cmake_minimum_required(VERSION 3.25)
project(mintime_core_consumer CXX)
set(MINTIME_COMPONENT core CACHE STRING "the component asked for")
find_package(mintime REQUIRED COMPONENTS ${MINTIME_COMPONENT})
add_executable(core_consumer core_consumer.cpp)
target_link_libraries(core_consumer PRIVATE mintime::core)
