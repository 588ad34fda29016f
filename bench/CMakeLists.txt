# Google Benchmark programs: the performance figures of BENCHMARKS.md come from here, never from unit tests.
add_executable(stc_bench_gas bench_gas.cpp)
target_link_libraries(stc_bench_gas PRIVATE stc_sim benchmark::benchmark_main stc_warnings)

# The CVODE wrapper (sim/integrator): one 1 ms control tick at the plant's size (N = 450, bandwidth 8).
add_executable(stc_bench_integrator bench_integrator.cpp)
target_link_libraries(stc_bench_integrator PRIVATE stc_sim benchmark::benchmark_main stc_warnings)

add_executable(stc_bench_plant bench_plant.cpp)
target_link_libraries(stc_bench_plant PRIVATE stc_sim stc_scenarios benchmark::benchmark_main stc_warnings)

# The transducer chain's per-sample cost (14 stations at 10 kHz).
add_executable(stc_bench_transducers bench_transducers.cpp)
target_link_libraries(stc_bench_transducers PRIVATE stc_sim benchmark::benchmark_main stc_warnings)

# System identification (controller/sysid): an ARX(2,2,1) fit on 10,000 samples, one-step prediction, the 25-order search.
add_executable(stc_bench_sysid bench_sysid.cpp)
target_link_libraries(stc_bench_sysid PRIVATE stc_sysid benchmark::benchmark_main stc_warnings)

# The leading-edge methods of Ch IV (controller/measure): ns per 1 kHz sample, 14 stations, each method.
add_executable(stc_bench_measure bench_measure.cpp)
target_link_libraries(stc_bench_measure PRIVATE stc_measure stc_scenarios benchmark::benchmark_main stc_warnings)
target_compile_definitions(stc_bench_measure PRIVATE STC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The control stack's per-sample step (controller/stack): the target is <= 1 us.
add_executable(stc_bench_stack bench_stack.cpp)
target_link_libraries(stc_bench_stack PRIVATE stc_stack stc_scenarios benchmark::benchmark_main stc_warnings)
target_compile_definitions(stc_bench_stack PRIVATE STC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The fixed-rate loop's own overhead per tick (hal/run_loop, the run log's row copy): the target is <= 5 us.
add_executable(stc_bench_loop bench_loop.cpp)
target_link_libraries(stc_bench_loop PRIVATE stc_hal benchmark::benchmark stc_warnings)

# The reduced-order plant (plant.model: reduced): real-time factor per 1 kHz sample (the target: >= 10,000).
add_executable(stc_bench_reduced_plant bench_reduced_plant.cpp)
target_link_libraries(stc_bench_reduced_plant PRIVATE stc_sim stc_scenarios benchmark::benchmark_main stc_warnings)
