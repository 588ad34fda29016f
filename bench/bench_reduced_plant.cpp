// Real-time factor of the reduced-order plant (plant.model: reduced; the target: rtf ≥ 10,000): the same
// 17 → 19° ramp step as stc_bench_plant, per 1 kHz sample through the actuator, the Hammerstein/ARX LE, the
// 14-station profile and the ADC, with its noise on (the default forcing's input disturbance and the transducer
// residuals) and off.
// rtf = simulated seconds per wall second; one core.
//   build/default/bench/stc_bench_reduced_plant --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "scenarios/reduced_model_file.hpp"
#include "sim/plant/reduced_plant.hpp"

namespace {

using namespace stc::sim;

void BM_ReducedPlantSample(benchmark::State& state) {
  PlantConfig cfg;
  const bool noise = state.range(0) == 1;
  if (!noise) {
    cfg.transducers.white_noise_psi = cfg.transducers.upstream_sigma_q = cfg.transducers.downstream_sigma_q1 = 0.0;
    cfg.transducers.t0_noise_R = cfg.transducers.phi_noise_deg = 0.0;
  }
  const auto model = stc::scenario::read_reduced_model(stc::scenario::default_reduced_model_path());
  cfg.forcing.throat_sigma = noise ? model->throat_sigma_ref : 0.0;  // the forcing its noise was identified at
  ReducedPlant plant(cfg, model);
  plant.reset(17.0);
  std::int64_t k = 0;
  double sink = 0.0;
  for (auto _ : state) {
    plant.step(k % 4000 < 2000 ? 17.0 : 19.0);  // the step and back, every 2 s of simulated time
    sink += plant.read().volts[13] + plant.truth().x_le_in;
    ++k;
  }
  benchmark::DoNotOptimize(sink);
  state.SetLabel(noise ? "noise" : "no-noise");
  state.counters["rtf"] = benchmark::Counter(1e-3 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReducedPlantSample)->Arg(0)->Arg(1);

}  // namespace
