# GoogleTest suites, mirroring the source folders. Fast tests only; slow validation carries the label
# `validation` and is excluded from `make test`.
include(GoogleTest)

# Each discovered test gets a time limit (TIMEOUT, default 300 s), so that a hang fails that one test at once
# instead of holding `make test` until CTest's 1500 s default.
function(stc_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main stc_warnings)
  target_compile_definitions(${name} PRIVATE STC_TEST_VECTORS_DIR="${PROJECT_SOURCE_DIR}/tests/vectors"
                                              STC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${T_TIMEOUT})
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
add_subdirectory(house)
