// System identification costs: an ARX(2,2,1) least-squares fit (column-pivoted QR with the parameter
// covariance) on 10,000 samples, the one-step prediction over them, and the 25-order ARX search.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "controller/sysid/aprbs.hpp"
#include "controller/sysid/metrics.hpp"
#include "controller/sysid/order_search.hpp"

namespace {

using namespace stc::control;

std::vector<IoRecord> data(std::size_t n) {
  const auto lv = Aprbs(AprbsParams{}).levels(n / 100 + 1);
  const NarxModel truth(arx_terms({2, 2, 1}), {0.6725, 0.3018, 0.2623, -0.2361});
  std::vector<double> u(n);
  double s = lv[0];
  for (std::size_t k = 0; k < n; ++k) u[k] = s = 0.85 * s + 0.15 * lv[k / 100];
  auto y = truth.simulate(u, std::vector<double>{10.0, 10.0});
  for (std::size_t k = 0; k < n; ++k) y[k] += 0.05 * std::sin(0.37 * static_cast<double>(k * k % 1013));
  return {{u, y}};
}

void BM_ArxFit10k(benchmark::State& st) {
  const auto d = data(10000);
  for (auto _ : st) benchmark::DoNotOptimize(fit_arx({2, 2, 1}, d).ls.theta(0));
  st.SetItemsProcessed(st.iterations() * 10000);
}
BENCHMARK(BM_ArxFit10k)->Unit(benchmark::kMicrosecond);

void BM_OneStep10k(benchmark::State& st) {
  const auto d = data(10000);
  const auto m = fit_arx({2, 2, 1}, d).model;
  for (auto _ : st) benchmark::DoNotOptimize(m.predict(d[0].y, d[0].u, 1).y.back());
  st.SetItemsProcessed(st.iterations() * 10000);
}
BENCHMARK(BM_OneStep10k)->Unit(benchmark::kMicrosecond);

void BM_ArxOrderSearch25(benchmark::State& st) {
  const auto d = data(10000);
  for (auto _ : st) benchmark::DoNotOptimize(arx_order_search(d, d).back().simulation.e_rms);
}
BENCHMARK(BM_ArxOrderSearch25)->Unit(benchmark::kMillisecond);

}  // namespace
