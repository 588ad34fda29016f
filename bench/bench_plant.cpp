// Real-time factor of the captured quasi-1D plant (PHYSICS.md §8): the 17 → 19° ramp step (through the
// actuator's Eq 3.1 step response) from a settled state at P0 23.64 psia, T0 520 °R, 2 s of simulated time
// with a stop at every 1 ms sample, at the default grid N and at 2N. One core. Counters: rtf (simulated s
// per wall s), CVODE steps, Newton convergence failures, error-test failures, the LE's t63.
//   build/default/bench/stc_bench_plant --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>

#include "scenarios/flow_calibration.hpp"
#include "sim/flow/captured_flow.hpp"
#include "sim/flow/step_inputs.hpp"
#include "sim/flow/steady.hpp"

namespace {

using namespace stc::sim;

constexpr double kP0 = 23.64, kT0 = 520.0, kDuration = 2.0, kTick = 1e-3;

/// The calibrated plant (data/plant_calibration.yaml) at the given grid.
FlowConfig config_for(int cells) {
  FlowConfig c = stc::scenario::calibrated_flow_config();
  c.grid.cells = cells;
  return c;
}

/// The settled 17° state, computed once per grid (not timed).
const FlowSnapshot& settled(int cells) {
  static std::map<int, FlowSnapshot> cache;
  auto it = cache.find(cells);
  if (it != cache.end()) return it->second;
  CapturedFlow flow(config_for(cells));
  ConstantInputs in(17.0, kP0);
  static_map(flow, in, {kP0, kT0}, {17.0});
  return cache.emplace(cells, flow.snapshot()).first->second;
}

void BM_CapturedRampStep(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const FlowSnapshot& snap = settled(cells);
  double wall = 0, t63 = 0;
  IntegratorStats st{};
  for (auto _ : state) {
    CapturedFlow flow(config_for(cells));
    RampStepInputs in(17.0, 19.0, snap.t_s, kP0);
    flow.set_inputs(&in);
    flow.restore(snap);
    const double x0 = flow.truth().x_le_in;
    std::vector<double> x;
    const auto w0 = std::chrono::steady_clock::now();
    for (int k = 1; k <= static_cast<int>(kDuration / kTick); ++k) {
      flow.advance_to(snap.t_s + k * kTick);
      x.push_back(flow.truth().x_le_in);
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    st = flow.stats();
    for (std::size_t k = 0; k < x.size(); ++k)
      if (std::fabs(x[k] - x0) >= 0.632 * std::fabs(x.back() - x0)) {
        t63 = (static_cast<double>(k + 1) * kTick - RampStepInputs::kDelay_s) * 1e3;
        break;
      }
  }
  state.counters["rtf"] = kDuration * static_cast<double>(state.iterations()) / wall;
  state.counters["steps"] = static_cast<double>(st.steps);
  state.counters["newton_fail"] = static_cast<double>(st.newton_conv_fails);
  state.counters["err_fail"] = static_cast<double>(st.err_test_fails);
  state.counters["t63_ms"] = t63;
}
BENCHMARK(BM_CapturedRampStep)->Arg(200)->Arg(400)
    ->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
