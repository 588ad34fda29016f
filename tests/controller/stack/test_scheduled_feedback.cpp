// The scheduled delay-compensated controllers (controller/stack/scheduled_feedback.hpp) on a Hammerstein plant
// built from the same pieces the plant has (18-sample delay, Eq 3.2's servo, a cubic static map of negative
// slope, a first-order LE lag): the map's inverse, bumpless engagement and switching, integral action against a
// gain error, the step's overshoot, and the located errors of a bad schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "controller/stack/scheduled_feedback.hpp"
#include "tests/common/expect_input_error.hpp"

using stc::testing::expect_input_error;

namespace stc::control {
namespace {

// The plant's map at Re 7.0 (scenarios/library/controllers/beyond_lqg.yaml), monotone on [12.46, 20.35] deg.
const StaticPolynomial kMap7{{-42.05306198050065, 11.033441619815653, -0.5832776488368833, 0.007305342404543023}};
const StaticPolynomial kMap45{{-26.277118245962473, 8.569553978962052, -0.484665923809151, 0.006105485620727794}};

SchedulePoint point(double p0, const StaticPolynomial& map, double lo, double hi) {
  SchedulePoint p;
  p.p0_psia = p0;
  p.forward = map;
  p.phi_min_deg = lo;
  p.phi_max_deg = hi;
  p.le_x_in = {4.0, 16.0};
  p.le_tau_s = {0.062, 0.056};
  p.dist_sigma_u = 3.4;
  return p;
}

FeedbackConfig config(bool kalman) {
  FeedbackConfig c;
  c.kalman = kalman;
  c.weights = {1.0, 1e-4, 0.01};
  c.noise.slow_sigma_u = 1.0;
  c.observer_pole = 0.8;
  c.schedule = {point(14.8, kMap45, 11.4, 19.29), point(22.85, kMap7, 12.46, 20.35)};
  return c;
}

/// φ_cmd → 18 samples → Eq 3.2 → φ → x_ss = gain-scaled map → first-order lag τ.
struct HammersteinPlant {
  const StaticPolynomial* map;
  double gain = 1.0, tau_s = 0.058, phi_c = 16.4;
  std::deque<double> cmd;
  double phi1 = 0, phi2 = 0, u1 = 0, u2 = 0, x = 0;
  HammersteinPlant(const StaticPolynomial& m, double phi0, double g, double tau) : map(&m), gain(g), tau_s(tau) {
    cmd.assign(18, phi0);
    phi1 = phi2 = u1 = u2 = phi0;
    x = steady(phi0);
  }
  double steady(double phi) const { return (*map)(phi_c) + gain * ((*map)(phi) - (*map)(phi_c)); }
  double step(double phi_cmd) {  // returns φ for this sample; x advances
    const double u = cmd.front();
    cmd.pop_front();
    cmd.push_back(phi_cmd);
    const double phi = 1.6958 * phi1 - 0.7189 * phi2 + 0.012204 * u1 + 0.0109 * u2;
    phi2 = phi1;
    phi1 = phi;
    u2 = u1;
    u1 = u;
    const double a = std::exp(-1e-3 / tau_s);
    x = a * x + (1.0 - a) * steady(phi);
    return phi;
  }
};

TEST(ScheduledFeedback, EngagesBumplessly) {
  for (bool kalman : {true, false}) {
    ScheduledFeedback fb(config(kalman));
    const double phi0 = 17.0, x0 = kMap7(phi0);
    fb.engage(phi0, x0, 22.85);
    const double phi = fb.update(x0, true, phi0, 22.85, x0);  // at rest at the set point: nothing to do
    EXPECT_NEAR(phi, phi0, 1e-4);  // the servo's DC gain is 1 to 1e-4
    fb.commit(phi);
  }
}

TEST(ScheduledFeedback, TheCommandInvertsTheScheduledMap) {
  ScheduledFeedback fb(config(true));
  fb.engage(17.0, kMap7(17.0), 22.85);
  // A set point 0.5 in upstream: the wanted v stays inside what the branch reaches, and the command is its
  // inverse on the map. Then one far beyond the branch: the branch's end.
  const double phi = fb.update(kMap7(17.0), true, 17.0, 22.85, kMap7(17.0) - 0.5);
  ASSERT_GT(phi, fb.phi_min_deg());
  ASSERT_LT(phi, fb.phi_max_deg());
  EXPECT_NEAR(kMap7(phi), fb.v(), 1e-8);
  EXPECT_GT(phi, 17.0);  // a set point upstream raises the ramp: the map's slope is negative
  fb.commit(phi);
  const double far = fb.update(kMap7(17.0), true, 17.0, 22.85, -50.0);
  EXPECT_NEAR(far, fb.phi_max_deg(), 1e-12);  // beyond the branch: its end
}

TEST(ScheduledFeedback, ZeroSteadyErrorWithAGainErrorAndSmallOvershoot) {
  // The plant's gain 0.8, 1 and 1.25 times the model's (the campaigns' ±20 % error of the believed gain).
  for (bool kalman : {true, false})
    for (double gain : {0.8, 1.0, 1.25}) {
      ScheduledFeedback fb(config(kalman));
      HammersteinPlant plant(kMap7, 17.0, gain, 0.058);
      double phi_meas = 17.0;
      fb.engage(17.0, plant.x, 22.85);
      const double x_from = plant.x, x_to = 5.0;  // upstream, with the ramp at its upper limit for a while
      double peak = x_from, sum = 0;
      for (int k = 0; k < 3000; ++k) {
        const double x_des = k < 100 ? x_from : x_to;
        const double cmd = fb.update(plant.x, true, phi_meas, 22.85, x_des);
        fb.commit(cmd);
        phi_meas = plant.step(cmd);
        if (k >= 100) peak = std::min(peak, plant.x);
        if (k >= 2500) sum += plant.x;
      }
      EXPECT_NEAR(sum / 500.0, x_to, 0.01) << "kalman " << kalman << " gain " << gain;  // the integral's work
      // Overshoot: 3 % with the model exact; the overdrive that makes the step fast costs 12-17 % at +25 % gain.
      const double overshoot_pct = 100.0 * (peak - x_to) / (x_to - x_from);
      EXPECT_LT(overshoot_pct, gain == 1.0 ? 5.0 : 20.0) << "kalman " << kalman << " gain " << gain;
    }
}

TEST(ScheduledFeedback, SwitchingTheScheduleIsBumpless) {
  // P0 falls from one schedule point to the other within 0.2 s while the loop holds the LE: the command moves
  // smoothly (the maps, limits and gains are interpolated; the integral accumulates k_i·e).
  FeedbackConfig c = config(true);
  c.schedule_tau_s = 0.02;
  ScheduledFeedback fb(c);
  HammersteinPlant plant(kMap7, 17.0, 1.0, 0.058);
  double phi_meas = 17.0, prev = 17.0, worst = 0, dev = 0;
  fb.engage(17.0, plant.x, 22.85);
  const double x_des = plant.x;
  for (int k = 0; k < 1500; ++k) {
    const double p0 = k < 500 ? 22.85 : k < 700 ? 22.85 - (k - 500) * (22.85 - 14.8) / 200.0 : 14.8;
    const double cmd = fb.update(plant.x, true, phi_meas, p0, x_des);
    fb.commit(cmd);
    phi_meas = plant.step(cmd);
    if (k > 0) worst = std::max(worst, std::fabs(cmd - prev));
    dev = std::max(dev, std::fabs(plant.x - x_des));
    prev = cmd;
  }
  EXPECT_LT(worst, 0.05);  // deg per sample
  EXPECT_LT(dev, 1.0);  // in: the believed map moved 3.5 in in 0.2 s; the disturbance estimate took most of it
  // The controller now believes Re 4.5's map, 3.6 in away from the plant's at 17 deg; the integral absorbed it.
  EXPECT_GT(std::fabs(kMap45(17.0) - kMap7(17.0)), 3.0);
  EXPECT_NEAR(fb.v(), kMap45(prev), 1e-6);
}

/// A step from the plant's LE at 17 deg to `x_to` (after 100 samples); → the command of every sample.
std::vector<double> step_commands(ScheduledFeedback& fb, double x_to, int samples, double* x_end = nullptr) {
  HammersteinPlant plant(kMap7, 17.0, 1.0, 0.058);
  double phi_meas = 17.0;
  fb.engage(17.0, plant.x, 22.85);
  const double x_from = plant.x;
  std::vector<double> cmds;
  for (int k = 0; k < samples; ++k) {
    const double cmd = fb.update(plant.x, true, phi_meas, 22.85, k < 100 ? x_from : x_to);
    fb.commit(cmd);
    cmds.push_back(cmd);
    phi_meas = plant.step(cmd);
  }
  if (x_end) *x_end = plant.x;
  return cmds;
}

TEST(ScheduledFeedback, TheGovernorLeavesASafeSetPointAlone) {
  // x_Des 10 in, far downstream of the limit: the governed loop issues the ungoverned loop's commands, bit for bit.
  FeedbackConfig c = config(true);
  ScheduledFeedback plain(c);
  c.governor.enabled = true;
  ScheduledFeedback governed(c);
  EXPECT_EQ(step_commands(plain, 10.0, 2000), step_commands(governed, 10.0, 2000));
  EXPECT_FALSE(governed.governed());
  EXPECT_EQ(governed.x_ref_in(), 10.0);
}

TEST(ScheduledFeedback, TheGovernorHoldsTheNearestSafePoint) {
  // x_Des 2 in, upstream of the limit: the reference stops where the LE's predicted spread keeps it downstream of
  // x_min with the stated probability, x_min + z_ε s at the longest horizon (the loop settled), and stays there.
  FeedbackConfig c = config(true);
  c.governor.enabled = true;
  c.governor.x_min_in = 2.57;
  c.governor.probability = 0.01;
  ScheduledFeedback fb(c);
  double x_end = 0;
  step_commands(fb, 2.0, 4000, &x_end);
  EXPECT_TRUE(fb.governed());
  const GovernorDesign& d = fb.governor_design(1, 0);  // the Re 7.0 point at the 4 in knot: where the LE is
  const double floor = 2.57 + upper_normal_quantile(0.01) * d.s(d.s.size() - 1);
  EXPECT_GT(floor, 3.5);  // the spread is the filter's: about 0.6 in
  EXPECT_NEAR(fb.x_ref_in(), floor, 0.1);
  EXPECT_NEAR(x_end, fb.x_ref_in(), 0.02);  // the loop tracks the governed reference (the integral with it)
  // Refused without a filter to take the covariance from.
  c.kalman = false;
  expect_input_error([&] { ScheduledFeedback lqr(c); }, "governor.enabled");
}

TEST(ScheduledFeedback, AnEdgeValueBoundsTheEstimate) {
  // "No crossing": the LE is downstream of the last station. Where the estimate is upstream of it, the reading
  // moves the estimate toward the station; where the estimate agrees, the reading adds nothing.
  for (double x0 : {17.0, 18.6}) {
    ScheduledFeedback a(config(true)), b(config(true));
    const double phi0 = 16.0;
    a.engage(phi0, x0, 22.85);
    b.engage(phi0, x0, 22.85);
    a.update(19.0, false, phi0, 22.85, x0);
    b.update(19.0, false, phi0, 22.85, x0, EdgeInfo{1, 18.01});
    if (x0 < 18.01) {
      EXPECT_GT(b.x_hat_in(), a.x_hat_in() + 1e-3);
      EXPECT_LT(b.x_hat_in(), 18.01);
    } else {
      EXPECT_EQ(b.x_hat_in(), a.x_hat_in());
    }
  }
  {  // The integral takes the edge value as read (Table 6.3's e does): the reading 2 in past the LE at rest, x_Des
     // 1 in past it, the station between them.
    FeedbackConfig c = config(true);
    c.windup_in = 100.0;  // the step's overdrive clips the command: integrate through it here
    ScheduledFeedback a(c), b(c);
    const double phi0 = 16.0, x0 = kMap7(phi0);
    a.engage(phi0, x0, 22.85);
    b.engage(phi0, x0, 22.85);
    const double ui0 = a.u_i();
    a.commit(a.update(x0 + 2.0, false, phi0, 22.85, x0 + 1.0));
    b.commit(b.update(x0 + 2.0, false, phi0, 22.85, x0 + 1.0, EdgeInfo{1, x0 + 0.5}));
    EXPECT_GT(a.u_i(), ui0);  // without the edge: the estimate short of x_Des
    EXPECT_LT(b.u_i(), ui0);  // with it: the reading past x_Des
  }
  // Upstream of the first station, the same from the other side.
  ScheduledFeedback a(config(true)), b(config(true));
  a.engage(19.0, 3.0, 22.85);
  b.engage(19.0, 3.0, 22.85);
  a.update(1.5, false, 19.0, 22.85, 3.0);
  b.update(1.5, false, 19.0, 22.85, 3.0, EdgeInfo{-1, 2.566});
  EXPECT_LT(b.x_hat_in(), a.x_hat_in() - 1e-3);
}

TEST(ScheduledFeedback, RejectsABadSchedule) {
  FeedbackConfig c = config(true);
  c.schedule[1].phi_min_deg = 9.0;  // the Re 7.0 map turns at ≈ 11.8 deg
  expect_input_error([&] { ScheduledFeedback fb(c); }, "static_map");
  c = config(true);
  std::swap(c.schedule[0], c.schedule[1]);
  expect_input_error([&] { ScheduledFeedback fb(c); }, "schedule");
  c = config(true);
  c.schedule[0].le_tau_s = {0.05};
  expect_input_error([&] { ScheduledFeedback fb(c); }, "le_tau_s");
  c = config(true);
  c.error.gain_scale = 0.0;
  expect_input_error([&] { ScheduledFeedback fb(c); }, "gain_scale");
}

}  // namespace
}  // namespace stc::control
