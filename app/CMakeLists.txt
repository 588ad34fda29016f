# The `stc` command: thin, parses arguments and calls the libraries.
add_library(stc_app_commands STATIC report.cpp arg_checks.cpp cmd_gas.cpp cmd_plant.cpp cmd_identify.cpp cmd_measure.cpp cmd_design.cpp)
target_link_libraries(stc_app_commands PUBLIC stc_sim stc_scenarios stc_hal stc_controller CLI11::CLI11 PRIVATE stc_version stc_warnings)
# `stc run|replay|export|summary`, on the run pipeline of runner/.
target_sources(stc_app_commands PRIVATE cmd_run.cpp)
target_link_libraries(stc_app_commands PUBLIC stc_runner stc_hal stc_control)
# `stc sweep`, `stc regress`: campaigns of runner/.
target_sources(stc_app_commands PRIVATE cmd_sweep.cpp cmd_regress.cpp)

# `stc calibrate`: hands over to validation/calibrate/calibrate.py (the report's statistics), found in the sources.
target_sources(stc_app_commands PRIVATE cmd_calibrate.cpp)
target_compile_definitions(stc_app_commands PRIVATE STC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `stc schema`: the file formats' reference pages (docs/reference/) from the readers' declarations.
target_sources(stc_app_commands PRIVATE cmd_schema.cpp cli.cpp)
add_executable(stc main.cpp)
target_link_libraries(stc PRIVATE stc_app_commands stc_version stc_warnings)

# stc-rig: the same loop and control stack on the backend STC_DAQ chose at compile time (sim or comedi).
add_executable(stc-rig rig_main.cpp)
target_link_libraries(stc-rig PRIVATE stc_app_commands stc_version stc_warnings)

# stc-mpi (STC_MPI=ON): the same command line, `stc sweep` spread over MPI ranks (runner/sweep_mpi.hpp).
if(STC_MPI)
  add_executable(stc-mpi mpi_main.cpp ${PROJECT_SOURCE_DIR}/runner/sweep_mpi.cpp)
  target_link_libraries(stc-mpi PRIVATE stc_app_commands MPI::MPI_CXX stc_version stc_warnings)
endif()
