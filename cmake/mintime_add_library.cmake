# mintime_add_library(<target> <export name> <source>...): one of the project's libraries, with
# the alias mintime::<export name>, C++20 for itself and its users, its include/ folder for the build and the install, the
# project's warnings, and with MINTIME_SANITIZE the sanitizer flags for whoever builds against
# the installed library. Dependencies are added by the caller.
function(mintime_add_library target export_name)
  add_library(${target} ${ARGN})
  add_library(mintime::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  # The headers need C++20 (concepts): a consumer of the installed package gets it from the target.
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:mintime_warnings>)
  if(MINTIME_SANITIZE)
    # Code that links instrumented static libraries must be built and linked with the same
    # sanitizers, also outside this build (the installed package): unmatched, a consumer linked
    # but failed at run time with ASan's bad-free.
    target_compile_options(${target} INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
    target_link_options(${target} INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  endif()
endfunction()
