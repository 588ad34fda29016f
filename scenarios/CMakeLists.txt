# stc_scenarios: the YAML input layer — located errors (yaml_input), the plant's calibration file, and (the
# HAL/loop issue) the scenario loader and its schema. It fills config structs; it runs nothing.
add_library(stc_scenarios yaml_input.cpp flow_calibration.cpp)
target_link_libraries(stc_scenarios PUBLIC stc_core stc_sim yaml-cpp::yaml-cpp PRIVATE stc_version stc_warnings)
target_include_directories(stc_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(stc_scenarios PRIVATE STC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# MODEL.yaml (system identification results, `stc identify`): reads and writes the controller's sysid types.
target_sources(stc_scenarios PRIVATE model_file.cpp controller_file.cpp)
target_link_libraries(stc_scenarios PUBLIC stc_controller)
# The scenario schema and loader (the HAL/loop issue): fills the config structs of sim/, controller/ and hal/.
target_sources(stc_scenarios PRIVATE scenario.cpp rig_file.cpp)
# The reduced-order plant's model file (plant.model: reduced).
target_sources(stc_scenarios PRIVATE reduced_model_file.cpp)
target_link_libraries(stc_scenarios PUBLIC stc_control stc_hal)
