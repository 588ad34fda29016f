# GoogleTest suites, mirroring the source folders. Fast tests only; slow validation carries the label
# `validation` and is excluded from `make test`.
include(GoogleTest)

function(stc_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main stc_warnings)
  target_compile_definitions(${name} PRIVATE STC_TEST_VECTORS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/vectors")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

stc_gtest(test_sim_gas
  SOURCES sim/gas/test_published.cpp sim/gas/test_inverses.cpp sim/gas/test_vectors.cpp
          sim/gas/test_errors.cpp sim/gas/test_reynolds.cpp
  LIBS stc_sim)

add_subdirectory(app)
