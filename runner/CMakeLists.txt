# stc_runner: a run and campaigns of runs — the one run pipeline (a scenario through the fixed-rate loop into the run
# log, on the sim backend or a given DAQ), the metrics of a run, campaign files, sweeps over threads and shards
# (OpenMP) and their results table. The command lines in app/ call it; it prints nothing of its own.
add_library(stc_runner STATIC run_scenario.cpp run_metrics_sink.cpp campaign.cpp campaign_results.cpp sweep.cpp
            sweep_executor.cpp)
target_link_libraries(stc_runner PUBLIC stc_sim stc_scenarios stc_hal stc_control stc_controller OpenMP::OpenMP_CXX
                      PRIVATE stc_version stc_warnings)
target_include_directories(stc_runner PUBLIC ${PROJECT_SOURCE_DIR})
