// Per-sample cost of each leading-edge method (the targets: the PSD method for 14 stations ≤ 50 µs per sample, the
// template method with the shipped 10 kHz template, three profiles blended, ≤ 5 µs),
// fed a precomputed stream of 4096 noisy shock-train samples (the LE moving 7–11 in) so that windows hold
// realistic, changing data. Steady state: the windows are full before timing starts.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "controller/measure/le_estimator.hpp"
#include "scenarios/le_template_file.hpp"

namespace {

using namespace stc::control;

std::vector<Sample> stream() {
  std::vector<Sample> out(4096);
  std::uint64_t s = 12345;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double x_le = 9.0 + 2.0 * std::sin(2.0 * 3.141592653589793 * static_cast<double>(k) / 1000.0);
    for (std::size_t i = 0; i < kStations; ++i) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      const double noise = (static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5) * 0.1;
      out[k].p_psia[i] = 4.3 + 5.0 * (1.0 + std::tanh((kRigStationX_in[i] - x_le) / 0.8)) + noise;
    }
    out[k].p0_psia = 22.0;  // between two of the shipped template's profiles: the blended (dearer) path
    out[k].phi_meas_deg = 17.0;
    out[k].t_s = 1e-3 * static_cast<double>(k);
  }
  return out;
}

void BM_Method(benchmark::State& state, const std::string& name) {
  const auto samples = stream();
  Tare tare;
  tare.p_psia.fill(4.3);
  MeasureConfig c;
  c.sample_rate_hz = 1000.0;
  if (name == "template") c.le_template = stc::scenario::read_le_template(STC_SOURCE_DIR "/data/le_template.yaml");
  auto est = make_estimator(name, c, &tare);
  std::size_t k = 0;
  for (; k < 1024; ++k) est->update(samples[k]);  // fill the windows
  for (auto _ : state) {
    benchmark::DoNotOptimize(est->update(samples[k & 4095]));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}

const int kRegistered = [] {
  for (const auto& n : estimator_names())
    benchmark::RegisterBenchmark(("BM_Measure/" + n).c_str(), BM_Method, n);
  benchmark::RegisterBenchmark("BM_Measure/template", BM_Method, std::string("template"));
  return 0;
}();

// The batch Welch of one 512-sample record (one station): what a non-sliding PSD method would pay per station.
void BM_WelchBatch512(benchmark::State& state) {
  const auto samples = stream();
  std::vector<double> x(512), psd(129);
  for (std::size_t k = 0; k < 512; ++k) x[k] = samples[k].p_psia[7];
  Welch w(512, 1000.0);
  for (auto _ : state) {
    w.psd(x, psd);
    benchmark::DoNotOptimize(psd.data());
  }
}
BENCHMARK(BM_WelchBatch512);

}  // namespace
