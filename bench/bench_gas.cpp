// Cost of the gas-dynamics relations the plant calls per cell or per boundary evaluation.
#include <benchmark/benchmark.h>

#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"

namespace {

using namespace stc::sim::gas;

void BM_a_astar(benchmark::State& s) {
  double m = 1.8;
  for (auto _ : s) benchmark::DoNotOptimize(a_astar(m));
}
BENCHMARK(BM_a_astar);

void BM_mach_from_a_astar_supersonic(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(mach_from_a_astar(1.43898, Branch::supersonic));
}
BENCHMARK(BM_mach_from_a_astar_supersonic);

void BM_mach_from_fanno(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(mach_from_fanno_4fl_d(0.2, Branch::supersonic));
}
BENCHMARK(BM_mach_from_fanno);

void BM_normal_shock(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(normal_shock(1.8));
}
BENCHMARK(BM_normal_shock);

}  // namespace
