// The wall-pressure fluctuations p′ of the chain (docs/physics.md §6): levels, the split between the two downstream
// bands, their time and space correlation, and the spectra. Every tolerance is 5 standard errors of the
// estimator for the process as specified (stats.hpp), so a correct chain fails with probability ~1e-6 for any
// seed, and errors of a few per cent in a level, a corner or a correlation are caught.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "sim/transducers/transducer_chain.hpp"
#include "tests/sim/transducers/stats.hpp"

namespace stc::sim {
namespace {

using test::ar1_fraction_above;
using test::periodogram;
using test::se_autocorrelation;
using test::se_cross_correlation;
using test::se_variance;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kN = 200000;  // 20 s at 10 kHz

// Only p′: no jitter, white noise or gain error; q₁ = 1 psi so that p′ is in units of q₁.
TransducerChainParams fluctuations_only(double rate_hz = 10000.0) {
  TransducerChainParams p;
  p.sample_rate_hz = rate_hz;
  p.jitter_sigma_in = 0.0;
  p.white_noise_psi = 0.0;
  p.gain_error_max = 0.0;
  return p;
}

struct Record {
  std::vector<std::vector<double>> fluct, low, high, up;  // [station][sample]; empty for stations not kept
};

// n samples of p′ and of the three bands at the stations in `keep` (all when empty).
Record record(const TransducerChainParams& params, double x_le_in, std::size_t n, std::uint64_t seed,
              std::vector<std::size_t> keep = {}) {
  TransducerChain chain(params, seed);
  if (keep.empty())
    for (std::size_t i = 0; i < kStations; ++i) keep.push_back(i);
  Record r;
  for (auto* v : {&r.fluct, &r.low, &r.high, &r.up}) {
    v->assign(kStations, {});
    for (std::size_t i : keep) (*v)[i].resize(n);
  }
  const TransducerInputs in{x_le_in, 1.0, 24.0, 520.0, 17.0};
  for (std::size_t k = 0; k < n; ++k) {
    chain.sample([](double) { return 5.0; }, in);
    for (std::size_t i : keep) {
      r.fluct[i][k] = chain.fluctuation_psi(i);
      r.low[i][k] = chain.low_band().value(i);
      r.high[i][k] = chain.high_band().value(i);
      r.up[i][k] = chain.upstream_band().value(i);
    }
  }
  return r;
}

double rho_of(double corner_hz, double rate_hz) { return std::exp(-2 * std::numbers::pi * corner_hz / rate_hz); }

TEST(Fluctuations, DownstreamBandsSplitTheVariance60To40) {
  const auto p = fluctuations_only();
  const Record r = record(p, -kInf, kN, 21, {0, 6, 13});  // LE upstream of everything: all stations downstream
  const double rl = rho_of(300, 1e4), rh = rho_of(3000, 1e4);
  const double s2 = 0.02 * 0.02, s2l = 0.6 * s2, s2h = 0.4 * s2;
  auto ar = [](double rho) { return [rho](int v) { return std::pow(rho, std::abs(v)); }; };
  auto mix = [=](int v) { return 0.6 * std::pow(rl, std::abs(v)) + 0.4 * std::pow(rh, std::abs(v)); };
  for (std::size_t i : {0u, 6u, 13u}) {
    EXPECT_NEAR(test::variance(r.low[i]), s2l, 5 * se_variance(s2l, ar(rl), kN)) << i;
    EXPECT_NEAR(test::variance(r.high[i]), s2h, 5 * se_variance(s2h, ar(rh), kN)) << i;
    EXPECT_NEAR(test::variance(r.fluct[i]), s2, 5 * se_variance(s2, mix, kN)) << i;
    // The split shows in time too: lag-1 autocorrelation 0.6 ρ_300 + 0.4 ρ_3000 = 0.558.
    EXPECT_NEAR(test::autocorrelation(r.fluct[i], 1), mix(1), 5 * se_autocorrelation(1, mix, kN)) << i;
    EXPECT_NEAR(test::autocorrelation(r.low[i], 1), rl, 5 * se_autocorrelation(1, ar(rl), kN)) << i;
  }
  EXPECT_DOUBLE_EQ(TransducerChain(p, 1).low_band().ar1().phi, rl);  // coefficients from the rate
}

TEST(Fluctuations, AdjacentStationsCorrelateAsExpOfSpacingOverHalfD) {
  const Record r = record(fluctuations_only(), -kInf, kN, 22, {0, 1, 2, 4, 5, 6, 7, 11, 12, 13});
  const double rl = rho_of(300, 1e4), rh = rho_of(3000, 1e4);
  auto mix = [=](int v) { return 0.6 * std::pow(rl, std::abs(v)) + 0.4 * std::pow(rh, std::abs(v)); };
  const double c1 = std::exp(-1.188 / 1.25), c2 = std::exp(-2.376 / 1.25);  // 0.387, 0.150
  for (std::size_t i : {0u, 5u, 11u}) {
    EXPECT_NEAR(test::correlation(r.fluct[i], r.fluct[i + 1]), c1, 5 * se_cross_correlation(c1, mix, kN)) << i;
    EXPECT_NEAR(test::correlation(r.fluct[i], r.fluct[i + 2]), c2, 5 * se_cross_correlation(c2, mix, kN)) << i;
  }
  // The two downstream bands are independent of each other.
  EXPECT_NEAR(test::correlation(r.low[4], r.high[4]), 0.0, 5 * se_cross_correlation(0.0, mix, kN));
}

TEST(Fluctuations, UpstreamLevelCornerAndIndependence) {
  const Record r = record(fluctuations_only(), kInf, kN, 23, {0, 3, 4, 7, 13});  // no train: all stations upstream
  const double ru = rho_of(200, 1e4), s2 = 0.004 * 0.004;
  auto ar = [=](int v) { return std::pow(ru, std::abs(v)); };
  for (std::size_t i : {0u, 7u, 13u}) {
    EXPECT_NEAR(test::variance(r.fluct[i]), s2, 5 * se_variance(s2, ar, kN)) << i;
    EXPECT_NEAR(test::autocorrelation(r.fluct[i], 1), ru, 5 * se_autocorrelation(1, ar, kN)) << i;
  }
  EXPECT_NEAR(test::correlation(r.fluct[3], r.fluct[4]), 0.0, 5 * se_cross_correlation(0.0, ar, kN));
}

TEST(Fluctuations, StationsFollowTheLeadingEdge) {
  // LE at 10 in: stations 1–6 (x ≤ 8.5 in) upstream, 7–14 downstream; their p′ is the respective band's.
  const Record r = record(fluctuations_only(), 10.0, 2000, 24);
  for (std::size_t i = 0; i < kStations; ++i) {
    const auto& expect = kStationX_in[i] < 10.0 ? r.up[i] : r.low[i];
    for (std::size_t k = 0; k < 2000; ++k) {
      const double band = kStationX_in[i] < 10.0 ? expect[k] : expect[k] + r.high[i][k];
      ASSERT_EQ(r.fluct[i][k], band) << i << " " << k;
    }
  }
}

TEST(Fluctuations, DownstreamSpectrumReachesHigherAbove1kHz) {
  // Averaged Hann periodograms (256 samples, 39 Hz bins) of an upstream and a downstream station. The fraction
  // of each one's power above 1 kHz against the exact sampled-AR(1) spectra: upstream 0.121, downstream
  // 0.6·0.179 + 0.4·0.735 = 0.401. Tolerance 0.02: 5 SE of a band-power ratio over 781 segments × ~100 bins is
  // ≈ 0.005, and the Hann main lobe (±78 Hz) smears ≲ 0.005 across the 1 kHz edge.
  const Record r = record(fluctuations_only(), 10.0, kN, 25, {2, 10});
  const std::size_t seg = 256, k1 = 26;  // bin 26 = 1016 Hz: the edge lies between bins 25 and 26
  const double theta1 = 2 * std::numbers::pi * 25.5 / static_cast<double>(seg);
  auto above = [&](const std::vector<double>& x, double& total) {
    const auto p = periodogram(x, seg);
    double hi = 0;
    total = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      total += p[k];
      if (k >= k1) hi += p[k];
    }
    return hi;
  };
  double tot_up = 0, tot_down = 0;
  const double hi_up = above(r.fluct[2], tot_up), hi_down = above(r.fluct[10], tot_down);
  const double f_up = ar1_fraction_above(rho_of(200, 1e4), theta1);
  const double f_down = 0.6 * ar1_fraction_above(rho_of(300, 1e4), theta1) +
                        0.4 * ar1_fraction_above(rho_of(3000, 1e4), theta1);
  EXPECT_NEAR(hi_up / tot_up, f_up, 0.02);
  EXPECT_NEAR(hi_down / tot_down, f_down, 0.02);
  // In absolute terms (q₁ = 1 for both): (0.02/0.004)² · 0.401/0.121 ≈ 83× more power above 1 kHz downstream.
  EXPECT_GT(hi_down / hi_up, 40.0);
}

TEST(Fluctuations, AtOneKilohertzTheCoefficientsFollowTheRate) {
  // Same processes sampled at 1 kHz: the exact AR(1) keeps the variances, the coefficients change.
  const auto p = fluctuations_only(1000.0);
  const Record r = record(p, -kInf, kN / 4, 26, {5});
  const double rl = rho_of(300, 1e3), rh = rho_of(3000, 1e3);  // 0.152 and 6.5e-9
  TransducerChain chain(p, 1);
  EXPECT_DOUBLE_EQ(chain.low_band().ar1().phi, rl);
  EXPECT_DOUBLE_EQ(chain.high_band().ar1().phi, rh);
  EXPECT_DOUBLE_EQ(chain.jitter_ar1().phi, std::exp(-1e-3 / 0.3e-3));
  auto mix = [=](int v) { return 0.6 * std::pow(rl, std::abs(v)) + 0.4 * std::pow(rh, std::abs(v)); };
  EXPECT_NEAR(test::variance(r.fluct[5]), 4e-4, 5 * se_variance(4e-4, mix, kN / 4));
}

}  // namespace
}  // namespace stc::sim
