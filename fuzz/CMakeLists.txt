# The readers' feeds (feed.hpp) and, with STC_BUILD_FUZZ (the preset `fuzz`, clang), one libFuzzer target per
# reader (docs/fuzzing.md). The feeds are built in every configuration: the regression test of the fuzzers'
# findings (tests/app/test_fuzz_regressions.cpp) replays them through the same code in the ordinary build.
add_library(stc_fuzz_feed STATIC EXCLUDE_FROM_ALL feed.cpp)
target_link_libraries(stc_fuzz_feed PUBLIC stc_core PRIVATE stc_app_commands stc_runner stc_scenarios stc_warnings)
target_include_directories(stc_fuzz_feed PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(stc_fuzz_feed PRIVATE STC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(STC_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STC_BUILD_FUZZ needs clang (the preset `fuzz`): libFuzzer is clang's")
  endif()
  # The preset instruments every library with -fsanitize=fuzzer-no-link; only the targets link libFuzzer's main.
  foreach(target scenario controller model le_template campaign run_log)
    add_executable(fuzz_${target} fuzz_target.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE STC_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE stc_fuzz_feed stc_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
