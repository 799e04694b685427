# mintime_add_library(<target> <export name> <source>...): one of the project's libraries, with
# the alias mintime::<export name>, its include/ folder for the build and the install, and the
# project's warnings. Dependencies are added by the caller.
function(mintime_add_library target export_name)
  add_library(${target} ${ARGN})
  add_library(mintime::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:mintime_warnings>)
endfunction()
