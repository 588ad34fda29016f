target_sources(stc_sim PRIVATE plant.cpp ramp_step_bench.cpp run_sequence.cpp reduced_plant.cpp)
