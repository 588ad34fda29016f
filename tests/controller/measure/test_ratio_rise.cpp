// Pressure ratio and pressure rise on synthetic profiles with an exact leading edge (the target: within 0.01 in),
// their edge rules, and failed stations (skipped, not interpolated through).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller/measure/le_estimator.hpp"
#include "synthetic.hpp"

namespace stc::control {
namespace {

using test::Lcg;
using test::RampProfile;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const auto& X = kRigStationX_in;

Tare tare_of(const std::array<double, kStations>& p) {
  Tare t;
  t.p_psia = p;
  t.samples.fill(1);
  return t;
}

/// The ratio profile: tare_i · (1 + (R − 1) · ramp(x)), R = 2, so PR crosses 1 + ξ at x_le − a + 2aξ.
Sample ratio_sample(const std::array<double, kStations>& tare, double x_le, double a = 2.5) {
  Sample s;
  for (std::size_t i = 0; i < kStations; ++i)
    s.p_psia[i] = tare[i] * (1.0 + test::clamp01((X[i] - x_le + a) / (2 * a)));
  return s;
}

TEST(RiseMethod, LocatesAnExactLeadingEdge) {
  // x_le from 5.1 to 15.5 in: P_1 = p_up and P_max = p_dn (see RampProfile). Linear interpolation is then exact:
  // the tolerance is rounding, far inside the 0.01 in target. Noise-free profiles repeat readings exactly, so
  // the stuck test is off here (it has its own test below).
  MeasureConfig c;
  c.screen.stuck_samples = 0;
  for (double xi : {0.25, 0.5, 0.75}) {
    RiseEstimator est(c, RiseParams{xi});
    for (double x_le = 5.1; x_le <= 15.5; x_le += 0.0737) {
      const RampProfile prof{x_le};
      const double want = x_le - prof.half_width_in + 2 * prof.half_width_in * xi;
      EXPECT_NEAR(est.update(prof.sample()), want, 1e-9) << "xi " << xi << " x_le " << x_le;
      EXPECT_EQ(est.flags(), kLeOk);
    }
  }
}

TEST(RiseMethod, WithinAHundredthOfAnInchUnderTransducerNoise) {
  // ±0.005 psia (the rig's white noise, uniform here so the bound is hard): the level moves by at most
  // 0.005 psia and each station by 0.005 psia, against a slope of 10 psia / 5 in = 2 psia/in, so the crossing
  // moves by at most (0.005 + 0.005) / 2 = 0.005 in.
  RiseEstimator est(MeasureConfig{}, RiseParams{0.5});
  Lcg rng{42};
  double worst = 0.0;
  for (double x_le = 5.1; x_le <= 15.5; x_le += 0.0113) {
    Sample s = RampProfile{x_le}.sample();
    for (double& p : s.p_psia) p += 0.005 * rng.next();
    worst = std::max(worst, std::abs(est.update(s) - x_le));
  }
  EXPECT_LE(worst, 0.005 + 1e-12);
  EXPECT_GT(worst, 1e-4);  // the noise did reach the estimate
}

TEST(RatioMethod, LocatesAnExactLeadingEdgeOverANonUniformTare) {
  const auto tare = test::bumpy_tare();
  MeasureConfig c;
  c.screen.stuck_samples = 0;  // noise-free: readings repeat exactly
  for (double pr : {1.25, 1.5, 1.75}) {
    RatioEstimator est(c, RatioParams{pr}, tare_of(tare));
    for (double x_le = 5.1; x_le <= 16.7; x_le += 0.0737) {  // the 1.75 crossing x_le + 1.25 ≤ x_14
      const double want = x_le - 2.5 + 5.0 * (pr - 1.0);
      EXPECT_NEAR(est.update(ratio_sample(tare, x_le)), want, 1e-9) << "PR " << pr << " x_le " << x_le;
      EXPECT_EQ(est.flags(), kLeOk);
    }
  }
}

TEST(RatioMethod, TheRiseMethodIsFooledByTheTareBumpTheRatioIsNot) {
  // §4.1.2: the inlet's bump makes the rise method see a rise near 4 in; the ratio divides it out. A tare bump
  // of +60 % at station 1 and a weak shock (+30 % from 12 in): station 1 is the rise method's P_max.
  std::array<double, kStations> tare{};
  tare.fill(4.0);
  tare[0] = 6.4;
  Sample s;
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = tare[i] * (X[i] > 12.0 ? 1.3 : 1.0);
  RiseEstimator rise(MeasureConfig{}, RiseParams{0.5});
  RatioEstimator ratio(MeasureConfig{}, RatioParams{1.25}, tare_of(tare));
  EXPECT_EQ(rise.update(s), 24.0);  // station 1 is the maximum: the App H station-1 rule
  EXPECT_GT(ratio.update(s), X[7]);
  EXPECT_LE(ratio.update(s), X[8]);
}

TEST(EdgeRules, NoCrossingAndCrossingAtStationOne) {
  const auto tare = test::bumpy_tare();
  RatioEstimator ratio(MeasureConfig{}, RatioParams{1.5}, tare_of(tare));
  Sample s;
  s.p_psia = tare;  // the tare itself: PR = 1 everywhere
  EXPECT_EQ(ratio.update(s), 0.0);
  EXPECT_EQ(ratio.flags(), kLeNoCrossing);
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = 2.0 * tare[i];  // unstarted: PR = 2 everywhere
  EXPECT_EQ(ratio.update(s), 24.0);
  EXPECT_EQ(ratio.flags(), kLeFirstStation);

  // Rise: station 1 the highest (the duct unstarted, falling pressure downstream) → 24.
  RiseEstimator rise(MeasureConfig{}, RiseParams{0.5});
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = 15.0 - 0.1 * static_cast<double>(i);
  EXPECT_EQ(rise.update(s), 24.0);
  EXPECT_EQ(rise.flags(), kLeFirstStation);

  // min_rise_ratio: a Fanno-like rise of 30 % over the array (no shock in view). App H's rule (off) puts the
  // 50 % level between the stations where the linear rise passes 4.6 psia; with the ratio 1.6 it is "no shock
  // seen". A real shock (14/4 = 3.5) still locates as before.
  MeasureConfig cr;
  cr.edges.no_crossing_in = 19.0;
  cr.edges.min_rise_ratio = 1.6;
  RiseEstimator off(MeasureConfig{}, RiseParams{0.5}), on(cr, RiseParams{0.5});
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = 4.0 * (1.0 + 0.3 * (X[i] - X[0]) / (X[13] - X[0]));
  const double mid = X[0] + 0.5 * (X[13] - X[0]);  // where a linear rise reaches its 50 % level
  EXPECT_NEAR(off.update(s), mid, 1e-9);
  EXPECT_EQ(off.flags(), kLeOk);
  EXPECT_EQ(on.update(s), 19.0);
  EXPECT_EQ(on.flags(), kLeNoCrossing);
  // The same flat array at subsonic pressures (P_1 / P0 = 0.5 > 0.35): the LE is upstream of station 1.
  cr.edges.at_first_station_in = 1.5;
  RiseEstimator sub(cr, RiseParams{0.5});
  s.p0_psia = 8.0;
  EXPECT_EQ(sub.update(s), 1.5);
  EXPECT_EQ(sub.flags(), kLeFirstStation);
  s.p0_psia = 20.0;  // P_1 / P0 = 0.2: the supersonic core
  EXPECT_EQ(sub.update(s), 19.0);
  const RampProfile shock{10.0};
  EXPECT_NEAR(on.update(shock.sample()), 10.0, 1e-9);
  EXPECT_EQ(on.flags(), kLeOk);

  // Configured values replace App H's.
  MeasureConfig c;
  c.edges = {20.0, 1.0};
  RatioEstimator r2(c, RatioParams{1.5}, tare_of(tare));
  s.p_psia = tare;
  EXPECT_EQ(r2.update(s), 20.0);
}

TEST(FailedStations, ABracketingStationIsSkippedNotInterpolatedThrough) {
  // x_le = 10.3 on a ±1.2 in ramp (9.1–11.5 in): the 50 % crossing lies between station 7 (9.694) and 8
  // (10.882), both on the ramp. Station 8 fails: the crossing is taken between station 7 and station 9 (12.070,
  // past the ramp) from their own readings — 10.49 in, not a value made up for station 8.
  const RampProfile prof{10.3, 1.2};
  for (double bad : {kNaN, 150.0, -3.0}) {  // missing, above 100 psia, below 0
    RiseEstimator est(MeasureConfig{}, RiseParams{0.5});
    Sample s = prof.sample();
    s.p_psia[7] = bad;
    const double level = 4.0 + 0.5 * 10.0;  // P_1 + ξ (P_max − P_1): P_max from the healthy stations
    const double p7 = prof.at(X[6]), p9 = prof.at(X[8]);
    const double want = X[6] + (level - p7) / (p9 - p7) * (X[8] - X[6]);
    EXPECT_NEAR(est.update(s), want, 1e-12) << bad;
    EXPECT_GT(std::abs(want - 10.3), 0.05);  // it is a different answer from the healthy array's
    EXPECT_EQ(est.flags(), kLeStationExcluded);
    EXPECT_EQ(est.excluded(), 1u << 7);
  }
}

TEST(FailedStations, AnUpstreamSpikeWouldBeAFalseCrossing) {
  // Station 3 railed at 60 psia (p_max set at the ADC's top code, as stc measure does): used, it would be both
  // P_max and the first crossing; excluded, the estimate is the healthy one.
  MeasureConfig c;
  c.screen.p_max_psia[2] = 60.0;
  RiseEstimator est(c, RiseParams{0.5});
  Sample s = RampProfile{11.0}.sample();
  s.p_psia[2] = 60.0;
  EXPECT_NEAR(est.update(s), 11.0, 1e-9);
  EXPECT_EQ(est.excluded(), 1u << 2);
}

TEST(FailedStations, AStuckStationIsExcludedAfterKSamplesAndReturnsWhenItMoves) {
  MeasureConfig c;
  c.screen.stuck_samples = 20;
  RiseEstimator est(c, RiseParams{0.5});
  Lcg rng{7};
  const RampProfile prof{10.3};
  const double stuck = prof.at(X[7]) + 3.0;  // station 8 holds a wrong value
  for (int k = 0; k < 40; ++k) {
    Sample s = prof.sample();
    for (double& p : s.p_psia) p += 1e-4 * rng.next();
    if (k < 30) s.p_psia[7] = stuck;
    est.update(s);
    // The first 19 identical readings are believed, the 20th makes it stuck; from k = 30 it moves again.
    const bool excluded = k >= 19 && k < 30;
    EXPECT_EQ(est.excluded() == (1u << 7), excluded) << k;
  }
}

TEST(FailedStations, TheRatioMethodExcludesAStationWithoutTare) {
  auto tare = test::bumpy_tare();
  Tare t = tare_of(tare);
  t.p_psia[7] = kNaN;
  RatioEstimator est(MeasureConfig{}, RatioParams{1.5}, t);
  const Sample s = ratio_sample(tare, 10.3, 1.2);
  const double want = X[6] + (1.5 - s.p_psia[6] / tare[6]) / (s.p_psia[8] / tare[8] - s.p_psia[6] / tare[6]) *
                                 (X[8] - X[6]);
  EXPECT_NEAR(est.update(s), want, 1e-12);
  EXPECT_GT(std::abs(want - 10.3), 0.05);
  EXPECT_EQ(est.excluded(), 1u << 7);
}

TEST(FailedStations, FewerThanTwoStationsHoldsTheLastEstimate) {
  RiseEstimator est(MeasureConfig{}, RiseParams{0.5});
  EXPECT_NEAR(est.update(RampProfile{9.0}.sample()), 9.0, 1e-9);
  Sample s;  // all NaN
  s.p_psia[4] = 5.0;
  EXPECT_NEAR(est.update(s), 9.0, 1e-9);
  EXPECT_EQ(est.flags(), kLeStationExcluded | kLeTooFewStations | kLeHeld);
}

TEST(HalfArray, EveryOtherStationIgnoresTheOthers) {
  // §4.2: stations 1, 3, …, 13 (2.376 in apart). The profile's ±2.5 in ramp still spans both brackets, so the
  // estimate stays exact; garbage on the unused stations changes nothing.
  MeasureConfig c;
  c.stations.used = 0b01'0101'0101'0101;
  c.screen.stuck_samples = 0;
  RiseEstimator est(c, RiseParams{0.5});
  for (double x_le = 5.2; x_le <= 14.0; x_le += 0.31) {
    Sample s = RampProfile{x_le}.sample();
    for (std::size_t i = 1; i < kStations; i += 2) s.p_psia[i] = 99.0;
    EXPECT_NEAR(est.update(s), x_le, 1e-9) << x_le;
    EXPECT_EQ(est.excluded(), 0u);
  }
  // A profile that is not linear between stations: the half array errs more than the full one.
  auto tanh_sample = [](double x_le) {
    Sample s;
    for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = 4.0 + 5.0 * (1.0 + std::tanh((X[i] - x_le) / 0.6));
    return s;
  };
  RiseEstimator full(MeasureConfig{}, RiseParams{0.5});
  double e_full = 0, e_half = 0;
  int n = 0;
  for (double x_le = 5.0; x_le <= 14.0; x_le += 0.01, ++n) {
    e_full += std::pow(full.update(tanh_sample(x_le)) - x_le, 2);
    e_half += std::pow(est.update(tanh_sample(x_le)) - x_le, 2);
  }
  EXPECT_LT(std::sqrt(e_full / n), std::sqrt(e_half / n));
}

TEST(Determinism, ResetReproducesBitForBit) {
  auto run = [](LeEstimator& e) {
    std::vector<double> out;
    Lcg rng{3};
    for (int k = 0; k < 300; ++k) {
      Sample s = RampProfile{8.0 + 3.0 * std::sin(0.01 * k)}.sample();
      for (double& p : s.p_psia) p += 0.05 * rng.next();
      out.push_back(e.update(s));
    }
    return out;
  };
  RiseEstimator a(MeasureConfig{}, RiseParams{0.5});
  const auto first = run(a);
  a.reset();
  EXPECT_EQ(run(a), first);
  RiseEstimator b(MeasureConfig{}, RiseParams{0.5});
  EXPECT_EQ(run(b), first);
}

}  // namespace
}  // namespace stc::control
