# Google Benchmark programs: the performance figures of BENCHMARKS.md come from here, never from unit tests.
add_executable(stc_bench_gas bench_gas.cpp)
target_link_libraries(stc_bench_gas PRIVATE stc_sim benchmark::benchmark_main stc_warnings)
