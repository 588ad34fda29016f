target_sources(stc_sim PRIVATE plant.cpp ramp_step_bench.cpp run_sequence.cpp reduced_plant.cpp)
# The reduced plant's per-sample loops over the 17 channels vectorise at -O3 (IEEE semantics unchanged: no
# -ffast-math, -ffp-contract=off stays), which its >= 10,000 x real-time budget needs.
set_source_files_properties(reduced_plant.cpp PROPERTIES COMPILE_OPTIONS "-O3")
