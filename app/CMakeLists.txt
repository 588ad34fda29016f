# The `stc` command: thin, parses arguments and calls the libraries.
add_library(stc_app_commands STATIC report.cpp cmd_gas.cpp cmd_plant.cpp cmd_identify.cpp cmd_measure.cpp cmd_design.cpp)
target_link_libraries(stc_app_commands PUBLIC stc_sim stc_scenarios stc_hal stc_controller CLI11::CLI11 PRIVATE stc_version stc_warnings)

add_executable(stc main.cpp)
target_link_libraries(stc PRIVATE stc_app_commands stc_version stc_warnings)
