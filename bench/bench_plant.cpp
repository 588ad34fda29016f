// Real-time factor of the whole plant (docs/physics.md §8, §8b): the 17 → 19° ramp step at
// P0 23.64 psia, T0 520 °R (Re ≈ 7.1e6/ft) through the actuator, the smooth forcing, the flow and the
// transducer chain at 1 kHz, from a state settled for 1.5 s at 17°; 2 s timed after the step. Both solvers,
// noise off and on (the calibration's unsteadiness), at their default grids and at 2× and 4×; and the fitted
// plant at 1 and 10 kHz, stopping at every sample or by dense output. One core.
//   build/default/bench/stc_bench_plant --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <string>

#include "scenarios/flow_calibration.hpp"
#include "sim/plant/ramp_step_bench.hpp"

namespace {

using namespace stc::sim;

/// Args: solver (0 fitted, 1 captured), noise (0/1), grid multiple (1, 2, 4).
void BM_PlantRampStep(benchmark::State& state) {
  PlantConfig cfg;
  cfg.flow = stc::scenario::calibrated_flow_config();
  stc::scenario::apply_transducer_calibration(stc::scenario::default_calibration_path(), cfg.transducers);
  const bool captured = state.range(0) == 1;
  cfg.flow.solver = captured ? SolverKind::captured : SolverKind::fitted;
  const int mult = static_cast<int>(state.range(2));
  if (captured) cfg.flow.grid.cells *= mult;
  else cfg.flow.fitted.cells *= mult;
  if (state.range(1) == 1) cfg.forcing = stc::scenario::calibrated_forcing();  // the calibration's unsteadiness
  RampStepBenchResult r;
  for (auto _ : state) r = run_ramp_step_bench(cfg);
  state.SetLabel(r.solver + (state.range(1) ? " noise" : " no-noise"));
  state.counters["cells"] = r.cells;
  state.counters["rtf"] = r.rtf;
  state.counters["rtf_cpu"] = r.rtf_cpu;
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["newton_fail"] = static_cast<double>(r.newton_failures);
  state.counters["err_fail"] = static_cast<double>(r.error_test_failures);
  state.counters["t63_ms"] = r.t63_ms;
  state.counters["x_le_rms_in"] = r.x_le_rms_in;
  state.counters["us_per_sample"] = 1e6 * r.wall_s / (2.0 * 1000.0);
}
BENCHMARK(BM_PlantRampStep)
    ->ArgsProduct({{0}, {0, 1}, {1, 2, 4}})
    ->ArgsProduct({{1}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

/// The fitted plant with the calibration's noise at the two DAQ rates, each way of sampling the flow
/// (docs/physics.md §8c). Args: rate (0: 1 kHz, 1: 10 kHz), sampling (0: stop at every sample, 1: dense output).
void BM_PlantSampling(benchmark::State& state) {
  PlantConfig cfg;
  cfg.flow = stc::scenario::calibrated_flow_config();
  stc::scenario::apply_transducer_calibration(stc::scenario::default_calibration_path(), cfg.transducers);
  cfg.forcing = stc::scenario::calibrated_forcing();
  const double rate = state.range(0) == 1 ? 1e4 : 1e3;
  cfg.actuator.sample_period_s = 1.0 / rate;
  cfg.transducers.sample_rate_hz = rate;
  cfg.sampling = state.range(1) == 1 ? Sampling::dense_output : Sampling::stop_at_samples;
  RampStepBenchResult r;
  for (auto _ : state) r = run_ramp_step_bench(cfg);
  state.SetLabel(std::string(rate > 5e3 ? "10 kHz " : "1 kHz ") + r.sampling);
  state.counters["rtf"] = r.rtf;
  state.counters["rtf_cpu"] = r.rtf_cpu;
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["us_per_sample"] = 1e6 * r.cpu_s / (2.0 * rate);
}
BENCHMARK(BM_PlantSampling)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
