// The transducer chain (sim/transducers/transducer_chain.hpp holds the model and the streams): its parameters checked
// at construction, the jittered station positions from begin_sample(), and finish_sample(), which advances every stream
// by the same draws each sample and then applies each channel's fault (stuck, dropout, out of range).
#include "sim/transducers/transducer_chain.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "sim/forcing/seed.hpp"

namespace stc::sim {
namespace {

// Sub-stream ids under the chain's seed. Never renumber: a seed must keep its meaning.
enum SubStream : std::uint64_t { kJitter, kUpstream, kLowBand, kHighBand, kWhite, kGains, kAux };

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

const TransducerChainParams& checked(const TransducerChainParams& p) {
  require_param(std::isfinite(p.sample_rate_hz) && p.sample_rate_hz >= 100.0 && p.sample_rate_hz <= 1e6,
          "sample_rate_hz", p.sample_rate_hz, "100 <= sample_rate_hz <= 1e6 (the rig: 1000 or 10000)");
  require_param(std::isfinite(p.wall_interaction_length_in) && p.wall_interaction_length_in >= 0.0 &&
                    p.wall_interaction_length_in <= kDuctHeight_in,
                "wall_interaction_length_in", p.wall_interaction_length_in, "0 <= wall_interaction_length_in <= 2.5 (one D)");
  require_param(std::isfinite(p.jitter_sigma_in) && p.jitter_sigma_in >= 0.0 && p.jitter_sigma_in <= kDuctHeight_in,
          "jitter_sigma_in", p.jitter_sigma_in, "0 <= jitter_sigma_in <= 2.5 (one D)");
  require_param(std::isfinite(p.jitter_tau_s) && p.jitter_tau_s > 0.0, "jitter_tau_s", p.jitter_tau_s,
          "a finite jitter_tau_s > 0");
  require_param(finite_nonneg(p.upstream_sigma_q) && p.upstream_sigma_q <= 1.0, "upstream_sigma_q",
          p.upstream_sigma_q, "0 <= upstream_sigma_q <= 1");
  require_param(finite_nonneg(p.downstream_sigma_q1) && p.downstream_sigma_q1 <= 1.0, "downstream_sigma_q1",
          p.downstream_sigma_q1, "0 <= downstream_sigma_q1 <= 1");
  constexpr double kCornerMax_hz = 1e7;  // corners above Nyquist are fine: the exact AR(1) is then nearly white
  auto corner_ok = [](double f) { return std::isfinite(f) && f > 0.0 && f < kCornerMax_hz; };
  require_param(corner_ok(p.upstream_corner_hz), "upstream_corner_hz", p.upstream_corner_hz,
          "0 < upstream_corner_hz < 1e7");
  require_param(corner_ok(p.low_band_corner_hz), "low_band_corner_hz", p.low_band_corner_hz,
          "0 < low_band_corner_hz < 1e7");
  require_param(corner_ok(p.high_band_corner_hz), "high_band_corner_hz", p.high_band_corner_hz,
          "0 < high_band_corner_hz < 1e7");
  require_param(finite_nonneg(p.low_band_variance_fraction) && p.low_band_variance_fraction <= 1.0,
          "low_band_variance_fraction", p.low_band_variance_fraction, "0 <= low_band_variance_fraction <= 1");
  require_param(finite_nonneg(p.upstream_corr_length_in) && p.upstream_corr_length_in <= 100.0,
          "upstream_corr_length_in", p.upstream_corr_length_in, "0 <= upstream_corr_length_in <= 100");
  require_param(finite_nonneg(p.downstream_corr_length_in) && p.downstream_corr_length_in <= 100.0,
          "downstream_corr_length_in", p.downstream_corr_length_in, "0 <= downstream_corr_length_in <= 100");
  require_param(finite_nonneg(p.white_noise_psi) && p.white_noise_psi <= 10.0, "white_noise_psi", p.white_noise_psi,
          "0 <= white_noise_psi <= 10");
  require_param(finite_nonneg(p.gain_error_max) && p.gain_error_max <= 0.1, "gain_error_max", p.gain_error_max,
          "0 <= gain_error_max <= 0.1");
  for (const auto& c : p.calibration)
    require_param(std::isfinite(c.slope_psia_per_volt) && c.slope_psia_per_volt > 0.0 && std::isfinite(c.intercept_psia),
            "slope_psia_per_volt", c.slope_psia_per_volt, "a finite slope > 0 and a finite intercept");
  require_param(std::isfinite(p.t0_R_at_zero_volts), "t0_R_at_zero_volts", p.t0_R_at_zero_volts, "a finite value");
  require_param(std::isfinite(p.t0_R_per_volt) && p.t0_R_per_volt != 0.0, "t0_R_per_volt", p.t0_R_per_volt,
          "a finite, non-zero scale");
  require_param(finite_nonneg(p.t0_noise_R), "t0_noise_R", p.t0_noise_R, "a finite t0_noise_R >= 0");
  require_param(std::isfinite(p.phi_deg_at_zero_volts), "phi_deg_at_zero_volts", p.phi_deg_at_zero_volts,
          "a finite value");
  require_param(std::isfinite(p.phi_deg_per_volt) && p.phi_deg_per_volt != 0.0, "phi_deg_per_volt",
          p.phi_deg_per_volt, "a finite, non-zero scale");
  require_param(finite_nonneg(p.phi_noise_deg), "phi_noise_deg", p.phi_noise_deg, "a finite phi_noise_deg >= 0");
  return p;
}

}  // namespace

TransducerChain::TransducerChain(const TransducerChainParams& params, std::uint64_t seed)
    : params_(checked(params)),
      adc_(params.adc),
      jitter_rng_(derive_seed(seed, kJitter)),
      up_rng_(derive_seed(seed, kUpstream)),
      low_rng_(derive_seed(seed, kLowBand)),
      high_rng_(derive_seed(seed, kHighBand)),
      white_rng_(derive_seed(seed, kWhite)),
      aux_rng_(derive_seed(seed, kAux)),
      jitter_ar1_(exact_ar1(params.jitter_sigma_in, params.jitter_tau_s, 1.0 / params.sample_rate_hz)),
      up_(params.upstream_sigma_q, params.upstream_corner_hz, params.upstream_corr_length_in,
          params.sample_rate_hz, up_rng_),
      low_(params.downstream_sigma_q1 * std::sqrt(params.low_band_variance_fraction), params.low_band_corner_hz,
           params.downstream_corr_length_in, params.sample_rate_hz, low_rng_),
      high_(params.downstream_sigma_q1 * std::sqrt(1.0 - params.low_band_variance_fraction),
            params.high_band_corner_hz, params.downstream_corr_length_in, params.sample_rate_hz, high_rng_) {
  RandomStream gains_rng(derive_seed(seed, kGains));
  for (double& g : gains_) g = 1.0 + params_.gain_error_max * (2.0 * gains_rng.uniform01() - 1.0);
  jitter_in_ = params_.jitter_sigma_in * jitter_rng_.normal();  // stationary start
  faults_.fill(ChannelFault::none);
}

void TransducerChain::set_fault(std::size_t channel, ChannelFault fault) {
  if (channel >= kDaqChannels) throw std::out_of_range("TransducerChain::set_fault: no such channel");
  faults_[channel] = fault;
}

std::span<const double, kStations> TransducerChain::begin_sample() {
  jitter_in_ = jitter_ar1_.step(jitter_in_, jitter_rng_.normal());
  for (std::size_t i = 0; i < kStations; ++i) x_eval_in_[i] = kStationX_in[i] - jitter_in_;
  begun_ = true;
  return x_eval_in_;
}

// Quantise and apply the channel's fault. A stuck channel keeps frame_'s entry (its last delivered value).
void TransducerChain::deliver(std::size_t ch, double analog, double volts) {
  switch (faults_[ch]) {
    case ChannelFault::stuck:
      if (delivered_) return;
      break;
    case ChannelFault::dropout:
      frame_.counts[ch] = Adc::kNoCounts;
      frame_.volts[ch] = std::numeric_limits<double>::quiet_NaN();
      frame_.analog[ch] = std::numeric_limits<double>::quiet_NaN();
      return;
    case ChannelFault::out_of_range:
      frame_.counts[ch] = adc_.max_counts();
      frame_.volts[ch] = adc_.volts(adc_.max_counts());
      frame_.analog[ch] = analog;  // what the transducer saw; the amplifier railed after it
      return;
    case ChannelFault::none:
      break;
  }
  frame_.counts[ch] = adc_.counts(volts);
  frame_.volts[ch] = adc_.volts(frame_.counts[ch]);
  frame_.analog[ch] = analog;
}

const DaqFrame& TransducerChain::finish_sample(std::span<const double, kStations> p_q1d_psia,
                                               const TransducerInputs& in) {
  if (!begun_) throw std::logic_error("TransducerChain::finish_sample without begin_sample");
  if (std::isnan(in.x_le_in)) throw InputError("x_le_in", "the leading edge is NaN; expected a position or ±inf");
  begun_ = false;
  // Every stream advances by the same number of draws each sample, whatever the LE, the faults or the inputs.
  up_.step(up_rng_);
  low_.step(low_rng_);
  high_.step(high_rng_);
  std::array<double, kStations + 1> white;  // the stations', then P0's
  white_rng_.fill_normal(white.data(), white.size());
  std::array<double, 2> aux;  // T0's, then φ's
  aux_rng_.fill_normal(aux.data(), aux.size());
  for (std::size_t i = 0; i < kStations; ++i) {
    const bool upstream = x_eval_in_[i] < in.x_le_in;
    const double rel = upstream ? up_.value(i) : low_.value(i) + high_.value(i);
    fluct_psi_[i] = rel * in.q1_psi;
    const double p = gains_[i] * (p_q1d_psia[i] + fluct_psi_[i]) + params_.white_noise_psi * white[i];
    deliver(i, p, volts_from_psia(params_.calibration[i], p));
  }
  const double p0 = gains_[daq_channel::kP0] * in.p0_psia + params_.white_noise_psi * white[kStations];
  deliver(daq_channel::kP0, p0, volts_from_psia(params_.calibration[kP0CalibrationRow], p0));
  const double t0 = in.t0_R + params_.t0_noise_R * aux[0];
  deliver(daq_channel::kT0, t0, (t0 - params_.t0_R_at_zero_volts) / params_.t0_R_per_volt);
  const double phi = in.phi_meas_deg + params_.phi_noise_deg * aux[1];
  deliver(daq_channel::kPhi, phi, (phi - params_.phi_deg_at_zero_volts) / params_.phi_deg_per_volt);
  delivered_ = true;
  return frame_;
}

}  // namespace stc::sim
