// The control stack's step (the target: ≤ 1 µs): the 50 %-rise measurement on 14 stations, the two observers,
// the integral loop, the inverse map and the limits, per 1 kHz sample, both variants; and the scheduled
// controllers beyond the rig (scenarios/library/controllers/beyond_{lqr,lqg}.yaml: a 23-state model,
// the Kalman update, the gain blend over P0 and the LE, the map's inverse by Newton), and the lqg with its constraint
// layer (beyond_lqg_governed.yaml): at a safe x_Des (10 in) and binding (1 in: its rows blended and checked every
// sample).
//   build/default/bench/stc_bench_stack
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "controller/stack/control_stack.hpp"
#include "scenarios/controller_file.hpp"

namespace {

using namespace stc::control;

std::vector<Sample> samples() {
  std::vector<Sample> out;
  for (int k = 0; k < 4096; ++k) {
    const double x_le = 9.0 + 3.0 * std::sin(0.003 * k);
    Sample s;
    for (std::size_t i = 0; i < kStations; ++i) {
      const double z = std::clamp((kRigStationX_in[i] - x_le + 2.5) / 5.0, 0.0, 1.0);
      s.p_psia[i] = 4.0 + 10.0 * z + 1e-3 * std::sin(0.7 * k + static_cast<double>(i));
    }
    s.phi_meas_deg = 17.0 + 0.01 * std::sin(0.01 * k);
    s.p0_psia = 19.0 + 3.0 * std::sin(0.002 * k);  // across the schedule's points
    out.push_back(s);
  }
  return out;
}

/// Steps `c`'s stack over the samples, one per iteration.
void time_steps(benchmark::State& state, const StackConfig& c, const char* label, double x_des_in = 10.0) {
  ControlStack stack(c, nullptr);
  stack.engage(17.0);
  const auto in = samples();
  std::size_t k = 0;
  for (auto _ : state) {
    const StackOutput o = stack.step(in[k++ & 4095], x_des_in);
    benchmark::DoNotOptimize(o.phi_cmd_deg);
  }
  state.SetLabel(label);
}

void BM_StackStep(benchmark::State& state) {
  StackConfig c;
  c.variant = state.range(0) == 0 ? StackVariant::rig : StackVariant::literal;
  time_steps(state, c, state.range(0) == 0 ? "rig" : "literal");
}
BENCHMARK(BM_StackStep)->Arg(0)->Arg(1);

void BM_ScheduledStep(benchmark::State& state) {
  static const char* const kNames[] = {"lqr", "lqg", "lqg_governed"};
  const char* name = kNames[state.range(0)];
  time_steps(state,
             stc::scenario::read_controller_file(std::string(STC_SOURCE_DIR) + "/scenarios/library/controllers/beyond_" +
                                                 name + ".yaml"),
             name);
}
BENCHMARK(BM_ScheduledStep)->Arg(0)->Arg(1)->Arg(2);

/// The constraint layer binding every sample: x_Des 1 in, upstream of its limit, so the rows are blended and
/// checked at each step (a set point the governor lets through costs what `lqg` does).
void BM_GovernedStepBinding(benchmark::State& state) {
  time_steps(state,
             stc::scenario::read_controller_file(std::string(STC_SOURCE_DIR) +
                                                 "/scenarios/library/controllers/beyond_lqg_governed.yaml"),
             "lqg_governed, binding", 1.0);
}
BENCHMARK(BM_GovernedStepBinding);

}  // namespace
