# stc_scenarios: the YAML scenario loader and its schema (the HAL/loop issue); the scenario files live here.
add_library(stc_scenarios INTERFACE)
target_link_libraries(stc_scenarios INTERFACE stc_core yaml-cpp::yaml-cpp)
