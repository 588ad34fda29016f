// The template method (controller/measure/template_estimator.hpp) on samples made from a known template: it
// returns the LE they were made with, says where the LE is when it is outside the array, survives a dead station
// and a missing tare, and its filter beats the single-sample fit on noisy samples; the verdicts beyond the last
// station are smoothed and a dead last station's blind stretch placed by the dynamics. Identification recovers the
// template, the formation angle and the LE's time constant from runs generated with them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "controller/measure/le_estimator.hpp"
#include "core/error.hpp"
#include "controller/measure/template_estimator.hpp"
#include "template_fixture.hpp"

namespace stc::control {
namespace {

MeasureConfig config_with(const LeTemplate& t, double rate_hz = 1000.0) {
  MeasureConfig c;
  c.sample_rate_hz = rate_hz;
  c.le_template = std::make_shared<const LeTemplate>(t);
  return c;
}

TEST(TemplateEstimator, FitReturnsTheLeTheSamplesWereMadeWith) {
  const MeasureConfig c = config_with(test::synthetic_template());
  const Tare tare = test::synthetic_tare();
  TemplateEstimator est(c, c.le_template, &tare);
  // Between stations, on a station and just past one: the least-squares LE of noise-free samples is the LE
  // itself to within the parabola's error on the fine scan (a fraction of its 0.04 in step).
  for (double x : {3.3, 5.3, 8.0, 9.87, 12.5, 14.2, 16.9}) {
    const TemplateFit f = est.fit(test::template_sample(x));
    ASSERT_TRUE(f.valid);
    EXPECT_NEAR(f.x_in, x, 0.02) << x;
    EXPECT_EQ(f.state, LeState::in_array) << x;
  }
}

TEST(TemplateEstimator, MakeEstimatorNeedsATemplate) {
  EXPECT_THROW(make_estimator("template", MeasureConfig{}, nullptr), stc::InputError);
  const MeasureConfig c = config_with(test::synthetic_template());
  EXPECT_EQ(make_estimator("template", c, nullptr)->name(), "template");
}

TEST(TemplateEstimator, EdgeStates) {
  const MeasureConfig c = config_with(test::synthetic_template());
  const Tare tare = test::synthetic_tare();
  TemplateEstimator est(c, c.le_template, &tare);
  // Upstream of station 1 (2.566 in): every station is behind the jump; the recovery's slope still places it.
  est.update(test::template_sample(1.5));
  EXPECT_EQ(est.state(), LeState::upstream);
  EXPECT_NEAR(est.last_in(), 1.5, 0.05);
  EXPECT_TRUE(est.flags() & kLeOutsideArray);
  // Beyond the last station (18.01 in): no station sees it.
  est.update(test::template_sample(20.5));
  EXPECT_EQ(est.state(), LeState::beyond);
  EXPECT_EQ(est.last_in(), kRigStationX_in.back());  // the nearest place the readings allow
  EXPECT_TRUE(est.flags() & kLeNoCrossing);
  // The ramp below the template's formation angle: no train, whatever the stations read.
  est.update(test::template_sample(10.0, 0.0));
  EXPECT_EQ(est.state(), LeState::no_train);
  EXPECT_TRUE(est.flags() & kLeNoTrain);
  // And back in view: the track starts afresh at the fit.
  est.update(test::template_sample(10.0));
  EXPECT_EQ(est.state(), LeState::in_array);
  EXPECT_NEAR(est.last_in(), 10.0, 0.02);
}

TEST(TemplateEstimator, BeyondVerdictsAreSmoothedAndTheTrackHeld) {
  // At 10 kHz with the verdicts smoothed over 1 ms (gain 1 - e^-0.1 = 0.095 per sample).
  LeTemplate t = test::synthetic_template();
  t.filter.beyond_smoothing_s = 1e-3;
  const MeasureConfig c = config_with(t, 10000.0);
  const Tare tare = test::synthetic_tare();
  TemplateEstimator est(c, c.le_template, &tare);
  const double last = kRigStationX_in.back();  // 18.01 in
  // A little noise: readings that repeat exactly would be screened out as stuck.
  std::uint64_t rng = 11;
  auto at = [&rng](double x) { return test::template_sample(x, 17.0, 0.002, &rng); };
  for (int k = 0; k < 100; ++k) est.update(at(17.5));
  ASSERT_EQ(est.state(), LeState::in_array);
  // The jump at station 14 flickering off one sample in three (the LE at the station, the foot's jitter): the
  // smoothed share of verdicts past it settles near 1/3 < 1/2, so the state stays in the array, where one fit
  // alone would call every third sample beyond; the track is held, not restarted, and stays by the station.
  for (int k = 0; k < 300; ++k) {
    est.update(at(k % 3 == 2 ? 18.3 : 17.9));
    EXPECT_EQ(est.state(), LeState::in_array) << k;
    EXPECT_NEAR(est.last_in(), 18.0, 0.15) << k;
  }
  // Past the station for good: beyond once the share passes 1/2, i.e. after ln(s / 0.5) / 0.1 samples from a share s
  // of about 1/3 (4 samples, within one for where in the cycle it starts); reported at the last station.
  int n = 0;
  while (est.state() != LeState::beyond && n < 50) est.update(at(20.5)), ++n;
  EXPECT_GE(n, 3);
  EXPECT_LE(n, 6);
  EXPECT_EQ(est.last_in(), last);
  for (int k = 0; k < 200; ++k) est.update(at(20.5));
  // The track is held at the station, the nearest place the readings allow (the synthetic template has no
  // dynamics to pull it).
  EXPECT_NEAR(est.filter_x_in(), last, 1e-3);
  // Back in view: in the array once the share falls below 1/2, ln 2 / 0.1 = 7 samples.
  n = 0;
  while (est.state() != LeState::in_array && n < 50) est.update(at(16.0)), ++n;
  EXPECT_EQ(n, 7);
}

/// The mean and variance of x ~ N(m, sigma^2) given x > c, by the trapezoidal rule over [c, m + 12 sigma] (an
/// independent check of the closed forms the estimator uses).
std::pair<double, double> cut_moments(double m, double sigma, double c) {
  const int n = 200000;
  const double hi = std::max(c, m) + 12.0 * sigma, h = (hi - c) / n;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = c + h * k, w = (k == 0 || k == n ? 0.5 : 1.0) * std::exp(-0.5 * std::pow((x - m) / sigma, 2));
    s0 += w;
    s1 += w * x;
    s2 += w * x * x;
  }
  const double mean = s1 / s0;
  return {mean, s2 / s0 - mean * mean};
}

TEST(TemplateEstimator, DeadLastStationLeavesABlindStretchPlacedByTheDynamics) {
  // Station 14 (18.01 in) dead: past station 13 (16.82 in) no station sees the LE. The dynamics pull it to the
  // static map's 17.0 (or 18.5) in with tau = 10 ms; the LE's spread about them is 0.5 in. Once the track has
  // relaxed there (300 ms = 30 tau), the estimate and its variance are those of N(map, 0.5^2) cut at 16.82, and
  // the state is beyond only when most of that cut distribution lies past 18.01: P(x > 18.01 | x > 16.82) = 0.034
  // at 17.0 in, 0.84 at 18.5.
  for (double map : {17.0, 18.5}) {
    LeTemplate t = test::synthetic_template();
    t.filter.tau_s = 0.01;
    t.filter.wander_sigma_in = 0.5;
    t.profiles[0].map = {map, 0.0, 0.0, 0.0};
    const MeasureConfig c = config_with(t);
    const Tare tare = test::synthetic_tare();
    TemplateEstimator est(c, c.le_template, &tare);
    std::uint64_t rng = 5;
    for (int k = 0; k < 20; ++k) est.update(test::template_sample(15.0, 17.0, 0.002, &rng));
    for (int k = 0; k < 300; ++k) {
      Sample s = test::template_sample(17.5, 17.0, 0.002, &rng);
      s.p_psia[13] = std::numeric_limits<double>::quiet_NaN();
      est.update(s);
    }
    const auto [mean, var] = cut_moments(map, 0.5, kRigStationX_in[12]);
    EXPECT_NEAR(est.filter_x_in(), mean, 1e-4) << map;
    EXPECT_NEAR(est.variance_in2(), var, 1e-4) << map;
    EXPECT_EQ(est.state(), map < 18.0 ? LeState::in_array : LeState::beyond) << map;
  }
}

TEST(TemplateEstimator, DeadStationAndNoTare) {
  const MeasureConfig c = config_with(test::synthetic_template());
  // No measured tare: the template's tare ratios times P0 are the denominators (here the same numbers).
  TemplateEstimator est(c, c.le_template, nullptr);
  Sample s = test::template_sample(9.87);
  est.update(s);
  EXPECT_NEAR(est.last_in(), 9.87, 0.02);
  // Station 7 (9.69 in), just behind the LE, dead: the neighbours and the recovery still place it.
  s.p_psia[6] = std::numeric_limits<double>::quiet_NaN();
  est.reset();
  est.update(s);
  EXPECT_NEAR(est.last_in(), 9.87, 0.2);
  EXPECT_TRUE(est.flags() & kLeStationExcluded);
  // Without P0 and without a tare there are no denominators: held, flagged.
  s.p0_psia = std::numeric_limits<double>::quiet_NaN();
  est.update(s);
  EXPECT_TRUE(est.flags() & kLeHeld);
}

TEST(TemplateEstimator, TheTareFollowsP0) {
  // The tare taken at P0 24 psia; then P0 falls by 30 % and every pressure with it, the LE where it was (the duct's
  // pressures scale with P0). Read against the tare as taken, the ratios would fall 30 % and the fit would move.
  const MeasureConfig c = config_with(test::synthetic_template());
  Tare tare = test::synthetic_tare();
  tare.p0_psia = test::kP0;
  TemplateEstimator est(c, c.le_template, &tare);
  Sample s = test::template_sample(9.87);
  for (double& p : s.p_psia) p *= 0.7;
  s.p0_psia *= 0.7;
  est.update(s);
  EXPECT_NEAR(est.last_in(), 9.87, 0.02);
  // A tare without its P0 (an older caller) is taken as it is.
  tare.p0_psia = std::numeric_limits<double>::quiet_NaN();
  TemplateEstimator unscaled(c, c.le_template, &tare);
  unscaled.update(s);
  EXPECT_GT(std::fabs(unscaled.last_in() - 9.87), 0.5);
}

TEST(TareEstimator, AveragesP0WithTheStations) {
  TareEstimator te(ScreenConfig{});
  for (int k = 0; k < 10; ++k) {
    Sample s = test::template_sample(9.87);
    s.p0_psia = 20.0 + 0.1 * k;
    te.add(s);
  }
  EXPECT_NEAR(te.result().p0_psia, 20.45, 1e-12);
}

TEST(TemplateEstimator, FilterBeatsTheSingleSampleFit) {
  const MeasureConfig c = config_with(test::synthetic_template());
  const Tare tare = test::synthetic_tare();
  TemplateEstimator est(c, c.le_template, &tare);
  std::uint64_t rng = 7;
  double raw2 = 0.0, filt2 = 0.0;
  const int n = 3000;
  for (int k = 0; k < n; ++k) {
    const double x = 9.0 + 2.0 * std::sin(2.0 * M_PI * 0.5 * k * 1e-3);  // 0.5 Hz, 2 in: a slow wander
    est.update(test::template_sample(x, 17.0, 0.1, &rng));
    if (k < 200) continue;
    raw2 += std::pow(est.last_fit().x_in - x, 2);
    filt2 += std::pow(est.last_in() - x, 2);
  }
  const double raw = std::sqrt(raw2 / (n - 200)), filt = std::sqrt(filt2 / (n - 200));
  EXPECT_GT(raw, 0.05);          // the noise matters
  // And the filter removes a good part of it. Not most: between two stations a single sample places the LE only by
  // the recovery's slope (0.1 per in here, σ 0.058 on 8 stations: ≈ 0.2 in), and the fit's variance, the sum of
  // squares' local curvature, is too small where a station sits on the jump's kink, so the filter trusts those.
  EXPECT_LT(filt, 0.85 * raw);
  EXPECT_GT(est.variance_in2(), 0.0);
}

TEST(TemplateIdentify, RecoversTheTemplateAndTheDynamics) {
  // A run made with the synthetic template: the LE follows dx/dt = (x_s(φ) − x)/τ, τ = 50 ms, x_s = 60 − 3 φ,
  // under a ramp stepping between 14 and 18 deg every 0.3 s, after a 1 s tare at 0 deg.
  const double rate = 1000.0, tau = 0.05;
  auto make_run = [&](std::uint64_t rng) {
    TemplateRun r;
    r.sample_rate_hz = rate;
    r.tare = test::synthetic_tare();
    r.tare_p0_psia = test::kP0;
    double x = 12.0;
    for (int k = 0; k < 7000; ++k) {
      const bool tare = k < 1000;
      const double phi = tare ? 0.0 : 14.0 + 1.0 * ((k / 300) % 5);
      Sample s = test::template_sample(tare ? 30.0 : x, phi, 0.01, &rng);
      if (tare) for (double& p : s.p_psia) p = test::kTareOverP0 * test::kP0;
      r.samples.push_back(s);
      r.x_true_in.push_back(tare ? std::numeric_limits<double>::quiet_NaN() : x);
      r.formed.push_back(tare ? 0 : 1);
      if (!tare) x += (60.0 - 3.0 * phi - x) / (tau * rate);
    }
    return r;
  };
  const TemplateRun r = make_run(3);
  TemplateIdentifyOptions o;
  o.measure.sample_rate_hz = rate;
  const LeTemplate t = identify_le_template({r}, o);
  ASSERT_EQ(t.profiles.size(), 1u);
  EXPECT_NEAR(t.profiles[0].p0_psia, test::kP0, 1e-9);
  // Away from the jump, where a 0.1 in bin is a straight piece of the shape, the bin mean is the shape, in
  // every row the run visited (the LE at 6-18 in: rows 3-9 of 2 in) and in the rows filled from the others.
  for (std::size_t j = 0; j < t.x_le_points; ++j)
    for (double xi : {-5.0, -1.0, 1.0, 4.0, 8.0}) {
      const auto k = static_cast<std::size_t>(std::lround((xi - t.xi_min_in) / t.xi_step_in));
      EXPECT_NEAR(t.profiles[0].ratio[j * t.xi_points + k], test::shape(xi), 0.01) << "row " << j << " xi " << xi;
    }
  EXPECT_NEAR(t.tare_p_over_p0[0], test::kTareOverP0, 1e-12);
  EXPECT_DOUBLE_EQ(t.no_train_below_deg, 14.0 - 0.5);
  EXPECT_NEAR(t.filter.tau_s, tau, 0.05 * tau);
  // The map where the run was (14–18 deg): within 0.1 in of 60 − 3 φ.
  for (double phi : {14.0, 16.0, 18.0}) {
    const double xs = t.static_x_in(phi, test::kP0);
    EXPECT_NEAR(xs, 60.0 - 3.0 * phi, 0.1) << phi;
  }
  // Outside the angles it was fitted over (14-18 deg) the map is held at the nearer end, never extrapolated.
  EXPECT_DOUBLE_EQ(t.profiles[0].map_phi_lo_deg, 14.0);
  EXPECT_DOUBLE_EQ(t.profiles[0].map_phi_hi_deg, 18.0);
  EXPECT_DOUBLE_EQ(t.static_x_in(2.0, test::kP0), t.static_x_in(14.0, test::kP0));
  EXPECT_DOUBLE_EQ(t.static_x_in(40.0, test::kP0), t.static_x_in(18.0, test::kP0));
  // wander_sigma_in: the truth follows the identified dynamics exactly here (it was made by them), so the free run
  // of the identified lag and map stays within the map's fit error of it: a few hundredths of an inch.
  EXPECT_GT(t.filter.wander_sigma_in, 0.0);
  EXPECT_LT(t.filter.wander_sigma_in, 0.1);
  // variance_scale: the reported variance is the error's, error^2 / variance averaging 1 over the in-array samples
  // of the identification run (by construction) and near 1 on a run with other noise (its draws are all that
  // differ), while the filter's own variance is a fusion weight far from it.
  EXPECT_GT(t.filter.variance_scale, 0.0);
  const MeasureConfig c = config_with(t);
  auto nees = [&](const TemplateRun& run) {
    TemplateEstimator e(c, c.le_template, &run.tare);
    double sum = 0.0;
    int m = 0;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      e.update(run.samples[k]);
      if (!run.formed[k] || !(e.variance_in2() > 0.0)) continue;
      sum += std::pow(e.filter_x_in() - run.x_true_in[k], 2) / e.variance_in2();
      ++m;
    }
    return sum / m;
  };
  EXPECT_NEAR(nees(r), 1.0, 1e-9);
  const double other = nees(make_run(17));
  EXPECT_GT(other, 0.7);
  EXPECT_LT(other, 1.4);
}

}  // namespace
}  // namespace stc::control
