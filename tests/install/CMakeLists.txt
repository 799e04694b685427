# A project outside mintime that finds the installed package and links mintime::verify: checks
# that mintimeConfig.cmake brings every dependency the exported targets need, and C++20 with them
# (no CMAKE_CXX_STANDARD here).
cmake_minimum_required(VERSION 3.25)
project(mintime_consumer CXX)
find_package(mintime REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE mintime::verify)
