# GoogleTest suites, mirroring the source folders. Fast tests only; slow validation carries the label
# `validation` and is excluded from `make test`.
include(GoogleTest)

function(stc_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main stc_warnings)
  target_compile_definitions(${name} PRIVATE STC_TEST_VECTORS_DIR="${PROJECT_SOURCE_DIR}/tests/vectors"
                                              STC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(part gas integrator flow actuator forcing transducers plant)
  add_subdirectory(sim/${part})
endforeach()

foreach(part measure sysid design stack control)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/controller/${part}/CMakeLists.txt)
    add_subdirectory(controller/${part})
  endif()
endforeach()
add_subdirectory(hal)
add_subdirectory(scenarios)
add_subdirectory(app)
