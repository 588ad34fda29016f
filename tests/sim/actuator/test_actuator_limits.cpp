// Limits, the ODE right-hand side against the exact segments, the command delay, and parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "sim/actuator/command_delay.hpp"
#include "sim/actuator/delayed_ramp_actuator.hpp"

namespace stc::sim {
namespace {

// A reproducible command sequence without any RNG dependency: a linear congruential generator mapped to
// [lo, hi], held for `hold` samples.
struct Commands {
  unsigned state;
  double lo, hi;
  int hold;
  int left = 0;
  double value = 0.0;
  double next() {
    if (left-- <= 0) {
      state = state * 1664525u + 1013904223u;
      value = lo + (hi - lo) * static_cast<double>(state >> 8) / 16777216.0;
      left = hold - 1;
    }
    return value;
  }
};

void expect_within_stops(double rate_max_deg_per_s) {
  // Commands far beyond the travel, changing every 23 ms: φ and the lag never leave [0, 25] deg, and a
  // command past a stop parks the ramp exactly on it.
  RampActuatorParams p;
  p.rate_max_deg_per_s = rate_max_deg_per_s;
  DelayedRampActuator act(p);
  act.reset(0.0, 10.0);
  Commands cmd{7u, -40.0, 70.0, 23};
  for (int k = 0; k < 5000; ++k) {
    act.begin_sample(cmd.next());
    for (double f : {0.0, 0.37, 0.81, 1.0}) {
      const ActuatorState x = act.state(act.interval_begin_s() + f * 1e-3);
      ASSERT_GE(x.phi_deg, 0.0);
      ASSERT_LE(x.phi_deg, 25.0);
      ASSERT_GE(x.lag_deg, 0.0);
      ASSERT_LE(x.lag_deg, 25.0);
    }
  }
  for (int k = 0; k < 600; ++k) act.begin_sample(100.0);  // 25 deg at 120 deg/s: 0.21 s + delay + tail
  EXPECT_NEAR(act.phi_deg(act.interval_begin_s()), 25.0, 1e-9);
  for (int k = 0; k < 600; ++k) act.begin_sample(-100.0);
  EXPECT_NEAR(act.phi_deg(act.interval_begin_s()), 0.0, 1e-9);
}

TEST(ActuatorLimits, PositionStaysWithinTheStops) { expect_within_stops(std::numeric_limits<double>::infinity()); }
TEST(ActuatorLimits, PositionStaysWithinTheStopsWhileRateLimited) { expect_within_stops(120.0); }

TEST(ActuatorLimits, RateLimitBindsAndSlewsLinearly) {
  RampActuatorParams p;
  p.rate_max_deg_per_s = 200.0;
  DelayedRampActuator act(p);
  act.reset(0.0, 5.0);
  double max_rate = 0.0;
  std::size_t max_pieces = 1;
  for (int k = 0; k < 300; ++k) {
    act.begin_sample(k < 100 ? 20.0 : 6.0);  // 15 deg up: unlimited, the peak rate would be 910 deg/s
    max_pieces = std::max(max_pieces, act.segment().pieces());
    for (double f : {0.0, 0.5, 1.0}) {
      const double r = act.rate_deg_per_s(act.interval_begin_s() + f * 1e-3);
      max_rate = std::max(max_rate, std::fabs(r));
      ASSERT_LE(std::fabs(r), 200.0 * (1.0 + 1e-12));
    }
    if (k == 40) {  // mid-slew: φ grows by r T per sample exactly
      EXPECT_NEAR(act.phi_deg(act.interval_end_s()) - act.phi_deg(act.interval_begin_s()), 0.2, 1e-12);
    }
  }
  EXPECT_NEAR(max_rate, 200.0, 1e-9);  // the limit was reached
  EXPECT_GE(max_pieces, 2u);           // and switched inside an interval
  EXPECT_NEAR(act.phi_deg(act.interval_end_s()), 6.0 * act.model().dc_gain(), 1e-6);
}

// RK4 on the right-hand side (the CVODE path), h = 1e-7 s. Where the rate limit switches the right-hand side is
// only Lipschitz, so RK4 drops to first order there: a local error ≲ L h² per switch with L = a² · |Δφ'|/a ≈
// a r ≈ 3e4 deg/s², i.e. ~3e-10 deg per switch; with ≲ 200 switches the tolerance is 1e-7 deg (smooth stretches
// add ~ (a h)⁴ relative ≈ 1e-19 per step).
TEST(ActuatorLimits, RightHandSideAgreesWithTheExactSegments) {
  RampActuatorParams p;
  p.rate_max_deg_per_s = 150.0;
  const RampActuator model(p);
  DelayedRampActuator act(p);
  CommandDelay delay(model.delay_samples(), 8.0);
  act.reset(0.0, 8.0);
  double x[2] = {model.rest_state(8.0).phi_deg, model.rest_state(8.0).lag_deg};
  Commands cmd{99u, 0.0, 24.0, 13};
  const int sub = 10000;
  const double h = 1e-3 / sub;
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double c = cmd.next();
    act.begin_sample(c);
    delay.push(c);
    const double v = model.setpoint_deg(delay.delayed_deg());
    for (int i = 0; i < sub; ++i) {
      double k1[2], k2[2], k3[2], k4[2], y[2];
      model.rhs(x, v, k1);
      for (int j = 0; j < 2; ++j) y[j] = x[j] + 0.5 * h * k1[j];
      model.rhs(y, v, k2);
      for (int j = 0; j < 2; ++j) y[j] = x[j] + 0.5 * h * k2[j];
      model.rhs(y, v, k3);
      for (int j = 0; j < 2; ++j) y[j] = x[j] + h * k3[j];
      model.rhs(y, v, k4);
      for (int j = 0; j < 2; ++j) x[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    const ActuatorState e = act.state(act.interval_end_s());
    worst = std::max({worst, std::fabs(e.phi_deg - x[0]), std::fabs(e.lag_deg - x[1])});
  }
  EXPECT_LT(worst, 1e-7);
}

TEST(ActuatorLimits, RateIsTheDerivativeOfTheAngleAndContinuous) {
  // φ' from the segment against a central difference of φ (h = 1e-7 s; truncation |φ'''| h²/6 with
  // |φ'''| ≲ a³ · 25 deg ≈ 1e8 deg/s³: 2e-7 deg/s), and φ, φ' continuous across sample instants (the new
  // segment starts from the old one's end state).
  RampActuatorParams p;
  p.rate_max_deg_per_s = 300.0;
  DelayedRampActuator act(p);
  act.reset(0.0, 2.0);
  Commands cmd{3u, 0.0, 25.0, 11};
  for (int k = 0; k < 400; ++k) {
    const double end_phi = act.phi_deg(act.interval_end_s());
    const double end_rate = act.rate_deg_per_s(act.interval_end_s());
    act.begin_sample(cmd.next());
    const double t0 = act.interval_begin_s();
    ASSERT_NEAR(act.phi_deg(t0), end_phi, 1e-12);  // τ = (t0 + T) − t0 rounds a hair off T
    ASSERT_NEAR(act.rate_deg_per_s(t0), end_rate, 1e-12 * (1.0 + std::fabs(end_rate)));
    for (double f : {0.2, 0.5, 0.8}) {
      const double t = t0 + f * 1e-3, hh = 1e-7;
      const double fd = (act.phi_deg(t + hh) - act.phi_deg(t - hh)) / (2 * hh);
      // at a rate-limit switch inside ±h the difference quotient sees a kink: |Δφ''| h ≲ a r h = 5e-3 deg/s
      ASSERT_NEAR(act.rate_deg_per_s(t), fd, 1e-2) << k << " " << f;
    }
  }
}

TEST(CommandDelay, DelaysByWholeSamples) {
  CommandDelay d(3, 1.0);
  EXPECT_EQ(d.delay_samples(), 3u);
  const double in[6] = {10, 20, 30, 40, 50, 60};
  const double out[6] = {1, 1, 1, 10, 20, 30};
  for (int k = 0; k < 6; ++k) {
    d.push(in[k]);
    EXPECT_EQ(d.delayed_deg(), out[k]) << k;
  }
  CommandDelay none(0, 1.0);
  none.push(5.0);
  EXPECT_EQ(none.delayed_deg(), 5.0);
  d.reset(2.0);
  d.push(7.0);
  EXPECT_EQ(d.delayed_deg(), 2.0);
}

std::string param_of(const RampActuatorParams& p) {
  try {
    RampActuator m(p);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
    return e.param();
  }
  return "";
}

TEST(ActuatorErrors, BadParametersAreInputErrors) {
  const RampActuatorParams ok;
  EXPECT_EQ(param_of(ok), "");
  auto p = ok;
  p.gain_per_s2 = 0;
  EXPECT_EQ(param_of(p), "gain_per_s2");
  p = ok;
  p.pole_per_s = -1;
  EXPECT_EQ(param_of(p), "pole_per_s");
  p = ok;
  p.sample_period_s = std::nan("");
  EXPECT_EQ(param_of(p), "sample_period_s");
  p = ok;
  p.delay_s = 0.0185;  // 18.5 periods at 1 kHz
  EXPECT_EQ(param_of(p), "delay_s");
  p = ok;
  p.phi_max_deg = p.phi_min_deg;
  EXPECT_EQ(param_of(p), "phi_max_deg");
  p = ok;
  p.rate_max_deg_per_s = 0;
  EXPECT_EQ(param_of(p), "rate_max_deg_per_s");
  p = ok;
  p.meas_offset_deg = 7;
  EXPECT_EQ(param_of(p), "meas_offset_deg");
  p = ok;
  p.sample_period_s = 1e-4;  // 0.018 s is 180 periods at 10 kHz: fine
  EXPECT_EQ(param_of(p), "");
}

TEST(ActuatorErrors, BadCommandsAndTimes) {
  DelayedRampActuator act{RampActuatorParams{}};
  act.reset(1.0, 10.0);
  EXPECT_EQ(act.sample_index(), -1);
  EXPECT_NEAR(act.phi_deg(1.0), 10.0 * act.model().dc_gain(), 1e-12);  // before the first sample: at rest
  EXPECT_THROW(act.begin_sample(std::numeric_limits<double>::quiet_NaN()), InputError);
  act.begin_sample(10.0);
  EXPECT_DOUBLE_EQ(act.interval_begin_s(), 1.0);
  // The window is the current interval and the delay's 18 ahead: [t_0, t_19].
  EXPECT_DOUBLE_EQ(act.known_until_s(), 1.019);
  EXPECT_THROW((void)act.phi_deg(1.0191), std::out_of_range);
  EXPECT_THROW((void)act.phi_deg(0.9999), std::out_of_range);
  EXPECT_NO_THROW((void)act.phi_deg(1.001));
  EXPECT_NO_THROW((void)act.phi_deg(1.019));
}

// The look-ahead window answers what the actuator will do: φ at t_k + s (s up to the delay) after the command
// at t_k equals, to rounding, φ at that instant once the actuator has been stepped there, whatever commands
// are issued in between (they act only after the window). With and without the rate limit, at 1 and 10 kHz.
TEST(DelayedActuator, LookAheadWindowMatchesTheStepByStepAnswer) {
  for (double period : {1e-3, 1e-4})
    for (double rate : {std::numeric_limits<double>::infinity(), 300.0}) {
      RampActuatorParams p;
      p.sample_period_s = period;
      p.rate_max_deg_per_s = rate;
      DelayedRampActuator ahead{p};
      ahead.reset(0.0, 12.0);
      auto command = [period](long k) { return 12.0 + 6.0 * std::sin(7.0 * static_cast<double>(k) * period) +
                                               (k % 37 == 0 ? 3.0 : 0.0); };
      const long n = std::lround(0.2 / period), d = static_cast<long>(ahead.model().delay_samples());
      std::vector<double> predicted(static_cast<std::size_t>(n + d + 2), 0.0);
      double worst = 0.0;
      for (long k = 0; k < n; ++k) {
        ahead.begin_sample(command(k));
        if (k == n / 2)  // predict the whole window from here, at its interval ends and mid-points
          for (long j = k; j <= k + d; ++j) {
            predicted[static_cast<std::size_t>(j)] = ahead.phi_deg((static_cast<double>(j) + 0.5) * period);
          }
        if (k > n / 2 && k <= n / 2 + d)
          worst = std::max(worst, std::fabs(ahead.phi_deg((static_cast<double>(k) + 0.5) * period) -
                                            predicted[static_cast<std::size_t>(k)]));
      }
      EXPECT_LE(worst, 1e-12) << "period " << period << " rate " << rate;
      EXPECT_NEAR(ahead.known_until_s(), static_cast<double>(n + d) * period, 1e-12);
    }
}

}  // namespace
}  // namespace stc::sim

namespace stc::sim {
namespace {

// A plant that runs ahead of its commands (hal's sim backend) moves the actuator through its intervals with
// the pushes lagging by up to the delay: every angle it reads must be the same bits as with the commands in
// step (begin_sample), at the interval ends and inside them.
TEST(DelayedActuator, RunningAheadOfTheCommandsGivesTheSameAngles) {
  for (double period : {1e-3, 1e-4}) {
    RampActuatorParams p;
    p.sample_period_s = period;
    DelayedRampActuator step{p}, ahead{p};
    step.reset(0.0, 17.0);
    ahead.reset(0.0, 17.0);
    const long d = static_cast<long>(step.model().delay_samples()), n = 20 * d;
    auto command = [](long k) { return 17.0 + 3.0 * std::sin(0.37 * static_cast<double>(k)) + (k % 11 == 0 ? 1.0 : 0.0); };
    long pushed = 0, mismatches = 0;
    for (long k = 0; k < n; ++k) {
      step.begin_sample(command(k));
      // ahead: advance first as far as allowed, pushing only when the interval needs it (lagging by ~d)
      while (ahead.commands_pushed() < k + 1 - d + 1 && ahead.commands_pushed() <= ahead.sample_index() + 1)
        ahead.push_command(command(pushed++));
      ahead.next_interval();
      for (double f : {0.0, 0.3, 1.0}) {
        const double t = step.interval_begin_s() + f * period;
        if (step.phi_deg(t) != ahead.phi_deg(t) || step.measured_deg(t) != ahead.measured_deg(t)) ++mismatches;
      }
      if (step.phi_deg(step.interval_end_s()) != ahead.phi_deg(ahead.interval_end_s())) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0) << "period " << period;
  }
}

}  // namespace
}  // namespace stc::sim
