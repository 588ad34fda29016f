# stc_scenarios: the YAML input layer. One reader with located errors (yaml_input) and the schemas that declare
# each format's keys once (schema); the readers and writers of the scenario, the plant calibration, MODEL.yaml,
# CONTROLLER.yaml, the rig file and the reduced plant's model. It fills the config structs of sim/, controller/
# and hal/; it runs nothing.
add_library(stc_scenarios
  yaml_input.cpp schema.cpp
  scenario.cpp flow_calibration.cpp model_file.cpp controller_file.cpp rig_file.cpp reduced_model_file.cpp
  le_template_file.cpp)
target_link_libraries(stc_scenarios PUBLIC stc_core stc_sim stc_controller stc_control stc_hal yaml-cpp::yaml-cpp
                      PRIVATE stc_version stc_warnings)
target_include_directories(stc_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(stc_scenarios PRIVATE STC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
