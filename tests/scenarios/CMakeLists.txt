# Scenarios (issue 7): the schema and loader, the library, a closed-loop run replayed bit for bit; on the
# command line: every malformed scenario refused with exit 2, SIGINT mid-run, determinism and replay.
stc_gtest(test_scenarios SOURCES test_scenario.cpp LIBS stc_app_commands stc_scenarios stc_hal)
# The reader's checks of a whole input: documents, tags, quotes, size and node limits, directories, times.
stc_gtest(test_input_limits SOURCES test_input_limits.cpp LIBS stc_scenarios)
stc_gtest(test_parsed_file_cache SOURCES test_parsed_file_cache.cpp LIBS stc_scenarios)

add_test(NAME cli.bad_scenarios COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenarios.sh $<TARGET_FILE:stc>
         ${PROJECT_SOURCE_DIR}/tests/data/bad_scenarios)
add_test(NAME cli.run_sigint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigint_run.sh $<TARGET_FILE:stc>
         ${CMAKE_CURRENT_SOURCE_DIR}/data/long_run.yaml)
add_test(NAME cli.run_determinism_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:stc>
         ${CMAKE_CURRENT_SOURCE_DIR}/data/closed_sets.yaml)
set_tests_properties(cli.bad_scenarios cli.run_sigint cli.run_determinism_replay PROPERTIES LABELS cli)
set_tests_properties(cli.run_sigint PROPERTIES RUN_SERIAL TRUE)  # the 100 ms budget: no competing tests

set(stc_cli ${CMAKE_CURRENT_SOURCE_DIR}/../app/cli_expect.sh)
add_test(NAME cli.run_schema COMMAND ${stc_cli} 0 "" "`operating_point.re_per_ft`" -- $<TARGET_FILE:stc> run --schema)
add_test(NAME cli.run_check_default COMMAND ${stc_cli} 0 "" "\"valid\": true, \"samples\": 4000"
         -- $<TARGET_FILE:stc> run --check ${PROJECT_SOURCE_DIR}/scenarios/library/default.yaml --json)
add_test(NAME cli.run_missing_file COMMAND ${stc_cli} 2 "--scenario: cannot open '/nonexistent.yaml'" "^$"
         -- $<TARGET_FILE:stc> run /nonexistent.yaml)
add_test(NAME cli.summary_missing_log COMMAND ${stc_cli} 2 "--file: cannot open '/nonexistent.h5'" "^$"
         -- $<TARGET_FILE:stc> summary /nonexistent.h5)
set_tests_properties(cli.run_schema cli.run_check_default cli.run_missing_file cli.summary_missing_log PROPERTIES LABELS cli)

# Every committed scenario runs to completion (minutes: label validation, not part of `make test`).
add_test(NAME validation.run_library COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_library.sh $<TARGET_FILE:stc>
         ${PROJECT_SOURCE_DIR}/scenarios/library)
set_tests_properties(validation.run_library PROPERTIES LABELS validation TIMEOUT 1800)

# stc-rig: on the sim backend a short run paced by the real clock; on the comedi backend, with no board here,
# the missing device is a one-line error and exit 1.
if(STC_DAQ STREQUAL "comedi")
  add_test(NAME cli.rig_missing_device COMMAND ${stc_cli} 1 "cannot open the DAQ device '/dev/comedi0'" ""
           -- $<TARGET_FILE:stc-rig> ${CMAKE_CURRENT_SOURCE_DIR}/data/rig_short.yaml
           --rig ${PROJECT_SOURCE_DIR}/scenarios/rig/pxi6259.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/rig_missing.h5)
  set_tests_properties(cli.rig_missing_device PROPERTIES LABELS cli)
else()
  add_test(NAME cli.rig_sim_short COMMAND ${stc_cli} 0 "" "\"backend\": \"sim\".*\"samples\": 300, \"stop_reason\": \"completed\""
           -- $<TARGET_FILE:stc-rig> ${CMAKE_CURRENT_SOURCE_DIR}/data/rig_short.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/rig_short.h5 --json)
  set_tests_properties(cli.rig_sim_short PROPERTIES LABELS cli)
endif()
# The control stack in the loop: replaying reproduces its commands bit for bit; a CONTROLLER.yaml loads.
add_test(NAME cli.run_stack_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:stc>
         ${CMAKE_CURRENT_SOURCE_DIR}/data/stack_sets.yaml)
add_test(NAME cli.run_stack_file COMMAND ${stc_cli} 0 "" "stop_reason +completed"
         -- $<TARGET_FILE:stc> run ${CMAKE_CURRENT_SOURCE_DIR}/data/stack_file.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/stack_file.h5)
configure_file(data/lqg_step.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/lqg_step.yaml @ONLY)
add_test(NAME cli.run_lqg_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:stc>
         ${CMAKE_CURRENT_BINARY_DIR}/lqg_step.yaml)
set_tests_properties(cli.run_stack_replay cli.run_stack_file cli.run_lqg_replay PROPERTIES LABELS cli)
