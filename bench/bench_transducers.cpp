// Per-sample cost of the transducer chain: 14 stations + P0, T0, φ at 10 kHz with the default fluctuation,
// jitter, noise and gain models, a smooth shock-train-like profile evaluated at the jittered stations.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/transducers/transducer_chain.hpp"

namespace {

using namespace stc::sim;

// A pressure rise at the LE (10 in) spread over ~2 in, tare-like upstream: the kind of profile the flow
// solver hands over, cheap enough not to dominate.
double profile_psia(double x_in) { return 4.3 + 2.5 * (1.0 + std::tanh((x_in - 10.5) / 1.0)); }

void BM_TransducerChain_10kHz(benchmark::State& state) {
  TransducerChainParams p;
  p.sample_rate_hz = 10000.0;
  TransducerChain chain(p, 2024);
  const TransducerInputs in{10.0, 9.6, 24.45, 520.0, 17.3};
  for (auto _ : state) {
    const DaqFrame& f = chain.sample(profile_psia, in);
    benchmark::DoNotOptimize(f.counts.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TransducerChain_10kHz);

// The chain alone, with the 14 profile values given (finish_sample on precomputed pressures).
void BM_TransducerChain_10kHz_PrecomputedProfile(benchmark::State& state) {
  TransducerChain chain(TransducerChainParams{}, 2024);
  const TransducerInputs in{10.0, 9.6, 24.45, 520.0, 17.3};
  std::array<double, kStations> p{};
  for (std::size_t i = 0; i < kStations; ++i) p[i] = profile_psia(kStationX_in[i]);
  for (auto _ : state) {
    chain.begin_sample();
    const DaqFrame& f = chain.finish_sample(p, in);
    benchmark::DoNotOptimize(f.counts.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TransducerChain_10kHz_PrecomputedProfile);

}  // namespace
