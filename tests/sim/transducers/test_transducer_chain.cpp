// The chain end to end: calibration and quantisation of the delivered samples, white noise, gain errors, the
// shock-foot jitter, P0/T0/φ channels, failures, reproducibility and parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "sim/transducers/transducer_chain.hpp"
#include "tests/sim/transducers/stats.hpp"

namespace stc::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TransducerChainParams quiet() {  // the deterministic part only
  TransducerChainParams p;
  p.jitter_sigma_in = 0.0;
  p.upstream_sigma_q = 0.0;
  p.downstream_sigma_q1 = 0.0;
  p.white_noise_psi = 0.0;
  p.gain_error_max = 0.0;
  p.t0_noise_R = 0.0;
  p.phi_noise_deg = 0.0;
  return p;
}

double profile_psia(double x_in) { return 4.2 + 0.35 * x_in; }  // 5.1 … 10.5 psia over the stations

const TransducerInputs kInputs{10.0, 9.6, 24.45, 520.0, 17.3};

TEST(TransducerChain, CalibrationInverseRecoversThePressureWithinTheQuantisationStep) {
  // Quiet chain: the analog value is p_q1d(x_i) exactly; the delivered volts are (p − intercept)/slope
  // quantised, so Table G.1 applied to them recovers p within half a step (20 V/65536/2 × slope).
  TransducerChain chain(quiet(), 1);
  const DaqFrame& f = chain.sample(profile_psia, kInputs);
  const double lsb = 20.0 / 65536.0;
  for (std::size_t i = 0; i < kStations; ++i) {
    const double p = profile_psia(kStationX_in[i]);
    EXPECT_EQ(f.analog[i], p);
    EXPECT_EQ(f.counts[i], chain.adc().counts(volts_from_psia(kTableG1[i], p)));
    EXPECT_EQ(f.volts[i], chain.adc().volts(f.counts[i]));
    EXPECT_NEAR(psia_from_volts(kTableG1[i], f.volts[i]), p, 0.5 * lsb * kTableG1[i].slope_psia_per_volt + 1e-12);
  }
  EXPECT_NEAR(psia_from_volts(kTableG1[14], f.volts[daq_channel::kP0]), 24.45, 0.5 * lsb * 5.6273 + 1e-12);
  EXPECT_NEAR(f.volts[daq_channel::kT0] * 100.0 + 459.67, 520.0, 0.5 * lsb * 100.0 + 1e-12);
  EXPECT_NEAR(f.volts[daq_channel::kPhi] * 3.0, 17.3, 0.5 * lsb * 3.0 + 1e-12);
}

TEST(TransducerChain, PressuresBeyondTheRangeClip) {
  // 100 psia on channel 7 (slope 3.5097): 28.6 V, railed at the top code; a vacuum reads below the intercept.
  TransducerChain chain(quiet(), 1);
  const DaqFrame& f = chain.sample([](double x) { return x > 10.0 && x < 11.0 ? 100.0 : -200.0; }, kInputs);
  EXPECT_EQ(f.counts[7], 32767);
  EXPECT_EQ(f.counts[0], -32768);
}

TEST(TransducerChain, WhiteNoiseHasItsSigma) {
  // σ of analog − p over N = 1e5 samples: SE(σ̂) = σ/√(2N) for white Gaussian noise; 5 SE = 1.1 % of σ.
  auto p = quiet();
  p.white_noise_psi = 0.005;
  TransducerChain chain(p, 2);
  const std::size_t n = 100000;
  std::vector<double> e3(n), e13(n), ep0(n);
  for (std::size_t k = 0; k < n; ++k) {
    const DaqFrame& f = chain.sample(profile_psia, kInputs);
    e3[k] = f.analog[3] - profile_psia(kStationX_in[3]);
    e13[k] = f.analog[13] - profile_psia(kStationX_in[13]);
    ep0[k] = f.analog[daq_channel::kP0] - 24.45;
  }
  const double se = 0.005 / std::sqrt(2.0 * static_cast<double>(n));
  for (const auto* e : {&e3, &e13, &ep0}) {
    EXPECT_NEAR(std::sqrt(test::variance(*e)), 0.005, 5 * se);
    EXPECT_NEAR(test::mean(*e), 0.0, 5 * 0.005 / std::sqrt(static_cast<double>(n)));
    EXPECT_NEAR(test::autocorrelation(*e, 1), 0.0, 5 / std::sqrt(static_cast<double>(n)));  // white
  }
  EXPECT_NEAR(test::correlation(e3, e13), 0.0, 5 / std::sqrt(static_cast<double>(n)));
}

TEST(TransducerChain, GainErrorsAreDrawnOncePerRunWithinHalfAPercent) {
  auto p = quiet();
  p.gain_error_max = 0.005;
  TransducerChain a(p, 3), b(p, 3), c(p, 4);
  double spread = 0;
  int differ = 0;
  for (std::size_t ch = 0; ch < kCalibratedChannels; ++ch) {
    EXPECT_LE(std::fabs(a.gain(ch) - 1.0), 0.005);
    EXPECT_EQ(a.gain(ch), b.gain(ch));
    differ += a.gain(ch) != c.gain(ch) ? 1 : 0;
    spread = std::max(spread, std::fabs(a.gain(ch) - 1.0));
  }
  EXPECT_EQ(differ, 15);
  EXPECT_GT(spread, 0.001);  // 15 uniform draws all within ±0.1 %: probability 0.2^15
  for (int k = 0; k < 3; ++k) {
    const DaqFrame& f = a.sample(profile_psia, kInputs);
    for (std::size_t i = 0; i < kStations; ++i) EXPECT_EQ(f.analog[i], a.gain(i) * profile_psia(kStationX_in[i]));
    EXPECT_EQ(f.analog[daq_channel::kP0], a.gain(daq_channel::kP0) * 24.45);
  }
}

TEST(TransducerChain, ShockFootJitterShiftsTheProfile) {
  // δx: σ 0.1875 in, τ 0.3 ms, exact AR(1) at 10 kHz (ρ = e^{−1/3} = 0.717): variance and lag-1 within 5 SE.
  // The profile is sampled at x_i − δx.
  auto p = quiet();
  p.jitter_sigma_in = 0.075 * 2.5;
  TransducerChain chain(p, 5);
  const std::size_t n = 100000;
  std::vector<double> dx(n);
  for (std::size_t k = 0; k < n; ++k) {
    const DaqFrame& f = chain.sample(profile_psia, kInputs);
    dx[k] = chain.jitter_in();
    ASSERT_EQ(f.analog[4], profile_psia(kStationX_in[4] - dx[k]));
  }
  const double rho = std::exp(-1e-4 / 0.3e-3), s2 = 0.1875 * 0.1875;
  auto ar = [=](int v) { return std::pow(rho, std::abs(v)); };
  EXPECT_NEAR(test::variance(dx), s2, 5 * test::se_variance(s2, ar, n));
  EXPECT_NEAR(test::autocorrelation(dx, 1), rho, 5 * test::se_autocorrelation(1, ar, n));
}

TEST(TransducerChain, JitterMakesTheSigmaSpikeWhereTheShockSits) {
  // A pressure step at 9.9 in (station 7 is at 9.694 in, 0.8 σ upstream of it): station 7 flickers between
  // the two levels, its neighbours do not.
  auto p = quiet();
  p.jitter_sigma_in = 0.1875;
  TransducerChain chain(p, 6);
  std::vector<double> s6, s7;
  for (int k = 0; k < 20000; ++k) {
    const DaqFrame& f = chain.sample([](double x) { return x < 9.9 ? 4.3 : 9.3; }, kInputs);
    s6.push_back(f.analog[5]);
    s7.push_back(f.analog[6]);
  }
  EXPECT_LT(test::variance(s6), 1e-20);  // constant but for rounding in the mean
  EXPECT_GT(std::sqrt(test::variance(s7)), 1.0);  // a two-level signal: σ = 5 √(p(1−p)), p ≈ 0.21 → 2 psi
}

TEST(TransducerChain, AuxiliaryChannelsScaleAndNoise) {
  auto p = quiet();
  p.t0_noise_R = 0.1;
  p.phi_noise_deg = 0.005;
  TransducerChain chain(p, 7);
  const std::size_t n = 50000;
  std::vector<double> t0(n), phi(n);
  for (std::size_t k = 0; k < n; ++k) {
    const DaqFrame& f = chain.sample(profile_psia, kInputs);
    t0[k] = f.analog[daq_channel::kT0] - 520.0;
    phi[k] = f.analog[daq_channel::kPhi] - 17.3;
    // the volts are the conditioner's scaling of the analog value, quantised
    ASSERT_NEAR(f.volts[daq_channel::kT0], (f.analog[daq_channel::kT0] - 459.67) / 100.0, 0.5 * 20.0 / 65536);
    ASSERT_NEAR(f.volts[daq_channel::kPhi], f.analog[daq_channel::kPhi] / 3.0, 0.5 * 20.0 / 65536);
  }
  const double se = 1.0 / std::sqrt(2.0 * static_cast<double>(n));  // relative SE of a white σ̂
  EXPECT_NEAR(std::sqrt(test::variance(t0)), 0.1, 5 * se * 0.1);
  EXPECT_NEAR(std::sqrt(test::variance(phi)), 0.005, 5 * se * 0.005);
}

TEST(TransducerChain, FailureModes) {
  TransducerChain chain(TransducerChainParams{}, 8), reference(TransducerChainParams{}, 8);
  chain.sample(profile_psia, kInputs);
  const DaqFrame held = chain.frame();
  reference.sample(profile_psia, kInputs);
  chain.set_fault(2, ChannelFault::stuck);
  chain.set_fault(5, ChannelFault::dropout);
  chain.set_fault(9, ChannelFault::out_of_range);
  chain.set_fault(daq_channel::kP0, ChannelFault::stuck);
  for (int k = 0; k < 50; ++k) {
    const DaqFrame& f = chain.sample(profile_psia, kInputs);
    const DaqFrame& g = reference.sample(profile_psia, kInputs);
    EXPECT_EQ(f.counts[2], held.counts[2]);
    EXPECT_EQ(f.volts[2], held.volts[2]);
    EXPECT_EQ(f.counts[daq_channel::kP0], held.counts[daq_channel::kP0]);
    EXPECT_EQ(f.counts[5], Adc::kNoCounts);
    EXPECT_TRUE(std::isnan(f.volts[5]));
    EXPECT_EQ(f.counts[9], 32767);
    EXPECT_DOUBLE_EQ(f.volts[9], 10.0 - 20.0 / 65536.0);
    for (std::size_t ch : {0u, 1u, 3u, 4u, 6u, 13u, 15u, 16u}) {  // the faults touch nothing else
      EXPECT_EQ(f.counts[ch], g.counts[ch]) << ch;
      EXPECT_EQ(f.analog[ch], g.analog[ch]) << ch;
    }
  }
  chain.set_fault(5, ChannelFault::none);  // a recovered channel delivers the live value again
  EXPECT_EQ(chain.sample(profile_psia, kInputs).counts[5], reference.sample(profile_psia, kInputs).counts[5]);
  EXPECT_THROW(chain.set_fault(kDaqChannels, ChannelFault::stuck), std::out_of_range);
}

TEST(TransducerChain, StuckBeforeTheFirstSampleHoldsTheFirst) {
  TransducerChain chain(TransducerChainParams{}, 9);
  chain.set_fault(0, ChannelFault::stuck);
  const std::int32_t first = chain.sample(profile_psia, kInputs).counts[0];
  for (int k = 0; k < 10; ++k) EXPECT_EQ(chain.sample(profile_psia, kInputs).counts[0], first);
}

TEST(TransducerChain, SameSeedBitIdenticalOtherSeedDifferent) {
  TransducerChain a(TransducerChainParams{}, 77), b(TransducerChainParams{}, 77), c(TransducerChainParams{}, 78);
  int differ = 0;
  for (int k = 0; k < 2000; ++k) {
    const TransducerInputs in{8.0 + 4.0 * std::sin(0.01 * k), 9.6, 24.45, 520.0, 17.3};
    const DaqFrame& fa = a.sample(profile_psia, in);
    const DaqFrame& fb = b.sample(profile_psia, in);
    const DaqFrame& fc = c.sample(profile_psia, in);
    for (std::size_t ch = 0; ch < kDaqChannels; ++ch) {
      ASSERT_EQ(fa.counts[ch], fb.counts[ch]);
      ASSERT_EQ(fa.analog[ch], fb.analog[ch]);  // bit for bit, not merely within a code
      differ += fa.analog[ch] != fc.analog[ch] ? 1 : 0;
    }
  }
  EXPECT_EQ(differ, 2000 * 17);
}

TEST(TransducerChain, HalvesMustPair) {
  TransducerChain chain(quiet(), 1);
  std::array<double, kStations> p{};
  EXPECT_THROW(chain.finish_sample(p, kInputs), std::logic_error);
  chain.begin_sample();
  EXPECT_THROW(chain.finish_sample(p, TransducerInputs{std::nan(""), 1, 1, 1, 1}), InputError);
}

std::string param_of(const TransducerChainParams& p) {
  try {
    TransducerChain chain(p, 1);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
    return e.param();
  }
  return "";
}

TEST(TransducerChain, BadParametersAreInputErrors) {
  const TransducerChainParams ok;
  EXPECT_EQ(param_of(ok), "");
  auto p = ok;
  p.sample_rate_hz = 0;
  EXPECT_EQ(param_of(p), "sample_rate_hz");
  p = ok;
  p.jitter_sigma_in = -0.1;
  EXPECT_EQ(param_of(p), "jitter_sigma_in");
  p = ok;
  p.jitter_tau_s = 0;
  EXPECT_EQ(param_of(p), "jitter_tau_s");
  p = ok;
  p.downstream_sigma_q1 = std::nan("");
  EXPECT_EQ(param_of(p), "downstream_sigma_q1");
  p = ok;
  p.high_band_corner_hz = -3000;
  EXPECT_EQ(param_of(p), "high_band_corner_hz");
  p = ok;
  p.low_band_variance_fraction = 1.5;
  EXPECT_EQ(param_of(p), "low_band_variance_fraction");
  p = ok;
  p.downstream_corr_length_in = -1;
  EXPECT_EQ(param_of(p), "downstream_corr_length_in");
  p = ok;
  p.gain_error_max = 0.5;
  EXPECT_EQ(param_of(p), "gain_error_max");
  p = ok;
  p.calibration[3].slope_psia_per_volt = 0;
  EXPECT_EQ(param_of(p), "slope_psia_per_volt");
  p = ok;
  p.adc.bits = 40;
  EXPECT_EQ(param_of(p), "bits");
  p = ok;
  p.phi_deg_per_volt = 0;
  EXPECT_EQ(param_of(p), "phi_deg_per_volt");
}

}  // namespace
}  // namespace stc::sim
