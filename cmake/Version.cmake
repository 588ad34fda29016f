# The build's version and git revision, regenerated at every build (a header rewritten only when it changes,
# so nothing recompiles needlessly). `stc --version` and every run log carry them.
set(STC_VERSION_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(stc_version_header
  COMMAND ${CMAKE_COMMAND} -DOUT=${STC_VERSION_DIR}/stc_version.hpp -DVERSION=${PROJECT_VERSION}
          -DSRC=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${STC_VERSION_DIR}/stc_version.hpp
  COMMENT "stc version header")
add_library(stc_version INTERFACE)
add_dependencies(stc_version stc_version_header)
target_include_directories(stc_version INTERFACE ${STC_VERSION_DIR})
