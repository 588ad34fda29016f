// The windowed methods: standard deviation (sliding sums vs the direct formula, the App H.3 rules through the
// estimator) and PSD (the sliding Welch equals the batch Welch of the last 512 samples; the location on
// profiles whose Ψ is known in closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "controller/measure/le_estimator.hpp"
#include "synthetic.hpp"

namespace stc::control {
namespace {

using test::Lcg;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const auto& X = kRigStationX_in;

double direct_std(const std::vector<double>& v, std::size_t end, std::size_t w) {
  double m = 0;
  for (std::size_t k = end - w; k < end; ++k) m += v[k];
  m /= static_cast<double>(w);
  double s = 0;
  for (std::size_t k = end - w; k < end; ++k) s += (v[k] - m) * (v[k] - m);
  return std::sqrt(s / static_cast<double>(w - 1));
}

TEST(SigmaMethod, SlidingSumsEqualTheDirectFormula) {
  SigmaEstimator est(MeasureConfig{}, SigmaParams{});
  Lcg rng{11};
  std::vector<std::vector<double>> hist(kStations);
  for (std::size_t k = 0; k < 2000; ++k) {
    Sample s;
    for (std::size_t i = 0; i < kStations; ++i) {
      // Large means and small fluctuations: the case where naive sums of squares lose digits.
      s.p_psia[i] = 40.0 + static_cast<double>(i) + (0.01 + 0.01 * static_cast<double>(i)) * rng.next();
      hist[i].push_back(s.p_psia[i]);
    }
    est.update(s);
    if (k + 1 < 250) {
      EXPECT_TRUE(est.flags() & kLeWarmingUp) << k;
      continue;
    }
    for (std::size_t i = 0; i < kStations; ++i) {
      const double want = direct_std(hist[i], k + 1, 250);
      ASSERT_NEAR(est.sigma_psia()[i], want, 1e-9 * want) << "k " << k << " station " << i;
    }
  }
}

/// Station i alternates m ± a_i: over an even window the sample σ is a_i √(250/249), so the ratios are a_i/a_1.
Sample alternating(std::size_t k, const std::array<double, kStations>& a) {
  Sample s;
  const double sign = (k % 2 == 0) ? 1.0 : -1.0;
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = 6.0 + sign * a[i];
  return s;
}

TEST(SigmaMethod, ProjectionHoldAndExclusionThroughTheEstimator) {
  // σ ratios 1, 1.1, …, 1.5 upstream, 10 at station 7, 3.0 … 2.4 downstream.
  std::array<double, kStations> a{};
  for (std::size_t i = 0; i < 6; ++i) a[i] = 0.01 * (1.0 + 0.1 * static_cast<double>(i));
  a[6] = 0.1;
  for (std::size_t i = 7; i < kStations; ++i) a[i] = 0.01 * (3.0 - 0.1 * static_cast<double>(i - 7));
  // Eq 4.10–4.12: slope (10 − 1.5) / 1.188, x = 9.694 + 8 · 1.188 / 8.5 < x2 = 10.882.
  const double projected = X[6] + 8.0 * 1.188 / 8.5;
  SigmaEstimator est(MeasureConfig{}, SigmaParams{});
  for (std::size_t k = 0; k < 900; ++k) {
    Sample s = alternating(k, a);
    if (k == 300) s.p_psia[6] = kNaN;  // station 7 misses one sample
    const double x = est.update(s);
    if (k < 249) {  // the window is not full: no estimate yet (0, held)
      EXPECT_EQ(x, 0.0) << k;
      EXPECT_TRUE(est.flags() & kLeWarmingUp) << k;
    } else if (k < 300 || k >= 550) {
      EXPECT_NEAR(x, projected, 1e-9) << k;
      EXPECT_EQ(est.flags(), kLeProjected) << k;
    } else {
      // Station 7 is out for a whole window (300 … 549): its neighbours' ratios are < 5, so assumption 3
      // holds the midpoint of the last pair (x1, x2) = (9.694, 10.882).
      EXPECT_NEAR(x, 0.5 * (X[6] + X[7]), 1e-12) << k;
      EXPECT_EQ(est.flags(), kLeStationExcluded | kLeHeld) << k;
      EXPECT_EQ(est.excluded(), 1u << 6) << k;
    }
  }
}

TEST(SigmaMethod, NormalisedByTheFirstHealthyStation) {
  // Station 1 missing throughout: station 2 is the reference. With a_2 = 0.02 and a_7 = 0.4 the ratio is 20 ≥ 18.
  std::array<double, kStations> a{};
  a.fill(0.02);
  a[6] = 0.4;
  SigmaEstimator est(MeasureConfig{}, SigmaParams{});
  double x = 0;
  for (std::size_t k = 0; k < 260; ++k) {
    Sample s = alternating(k, a);
    s.p_psia[0] = kNaN;
    x = est.update(s);
  }
  EXPECT_NEAR(x, X[6], 1e-12);
  EXPECT_EQ(est.excluded(), 1u << 0);
}

TEST(PsdMethod, SlidingWelchEqualsBatchWelchOfTheLast512Samples) {
  MeasureConfig c;
  c.sample_rate_hz = 1000.0;
  PsdEstimator est(c, PsdParams{});
  Welch ref(512, 1000.0);
  std::vector<double> psd(ref.layout().bins);
  Lcg rng{5};
  std::vector<std::vector<double>> hist(kStations);
  for (std::size_t k = 0; k < 1700; ++k) {
    Sample s;
    for (std::size_t i = 0; i < kStations; ++i) {
      // A mean, a tone, and AR(1) noise of its own per station.
      const double e = rng.next();
      const double ar = hist[i].empty() ? 0.0 : 0.8 * (hist[i].back() - 4.0 - 0.5 * static_cast<double>(i)) + 0.2 * e;
      s.p_psia[i] = 4.0 + 0.5 * static_cast<double>(i) + ar + 0.1 * std::sin(0.3 * static_cast<double>(k + i));
      hist[i].push_back(s.p_psia[i]);
    }
    est.update(s);
    if (k < 511) {
      EXPECT_TRUE(est.flags() & kLeWarmingUp);
      continue;
    }
    if (!(k == 511 || k == 512 || k == 911 || k == 1234 || k == 1699)) continue;
    for (std::size_t i = 0; i < kStations; ++i) {
      ref.psd(std::span<const double>(hist[i]).subspan(k + 1 - 512, 512), psd);
      const double want = Welch::rms(psd);
      EXPECT_NEAR(est.psi_rms()[i], want, 1e-13 * want) << "k " << k << " station " << i;
    }
  }
}

TEST(PsdMethod, LocatesOnProfilesWithAClosedFormPsi) {
  // Constant pressures (stuck test off): pwelch removes no mean, so Ψ_i = c P_i², c = Ψ of a unit record.
  // Stations 1–6 at 4 psia (Ψ = 16c = 0.216 at 1 kHz), 7–14 at 14 psia (196c = 2.65), split 0.1 · 10 = 1:
  // the target mean(Ψ_up) + ξ (max Ψ_down − mean Ψ_up) = (16 + 180ξ) c lies between stations 6 and 7 at a
  // fraction ξ of the spacing, whatever c is.
  MeasureConfig c;
  c.screen.stuck_samples = 0;
  c.sample_rate_hz = 1000.0;
  for (double xi : {0.25, 0.5, 0.75}) {
    PsdParams p;
    p.xi = xi;
    PsdEstimator est(c, p);
    EXPECT_DOUBLE_EQ(est.split(), 1.0);
    Sample s;
    for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = i < 6 ? 4.0 : 14.0;
    for (std::size_t k = 0; k < 1300; ++k) {
      Sample sk = s;
      if (k == 600) sk.p_psia[2] = kNaN;  // station 3 misses a sample: out for 512 samples, upstream mean unchanged
      const double x = est.update(sk);
      if (k < 511) {
        EXPECT_EQ(x, 0.0);
        continue;
      }
      EXPECT_NEAR(x, X[5] + xi * 1.188, 1e-9) << "xi " << xi << " k " << k;
      const bool out = k >= 600 && k < 1112;
      EXPECT_EQ(est.excluded(), out ? (1u << 2) : 0u) << k;
    }
    EXPECT_NEAR(est.psi_rms()[0] / est.psi_rms()[13], 16.0 / 196.0, 1e-12);
  }
}

TEST(PsdMethod, TheSplitKeepsItsMeaningAcrossRates) {
  // The same constant profile at 10 kHz: Ψ is 10× smaller, the split 0.1 is 10× smaller too.
  MeasureConfig c;
  c.screen.stuck_samples = 0;
  c.sample_rate_hz = 10000.0;
  PsdEstimator est(c, PsdParams{});
  EXPECT_DOUBLE_EQ(est.split(), 0.1);
  Sample s;
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = i < 9 ? 4.0 : 14.0;
  double x = 0;
  for (int k = 0; k < 512; ++k) x = est.update(s);
  EXPECT_NEAR(x, X[8] + 0.25 * 1.188, 1e-9);
  // All stations at 4 psia (Ψ ≈ 0.0216 < 0.1): no shock → 0.
  PsdEstimator low(c, PsdParams{});
  s.p_psia.fill(4.0);
  for (int k = 0; k < 512; ++k) x = low.update(s);
  EXPECT_EQ(x, 0.0);
  EXPECT_EQ(low.flags(), kLeNoCrossing);
}

}  // namespace
}  // namespace stc::control
