#pragma once
// The transducer chain at the sampling rate (docs/physics.md §6), outside CVODE: from the quasi-1D wall pressure to
// what the DAQ reads.
//   p_i = G_i [p_q1d(x_i − δx) + p′_i] + n_i  →  volts = (p_i − intercept)/slope (Table G.1)  →  ADC counts
//  - δx: shock-foot jitter, one OU process for the whole profile (the train moves as a body), exact AR(1) at the
//    rate; it makes the thin σ spike where the LE crosses a station.
//  - p′_i: a station upstream of the LE (x_i − δx < x_LE) sees the upstream band, one downstream the sum of the
//    two downstream bands (StationBand); all bands advance every sample whatever the LE does, so the random
//    streams never depend on the flow.
//  - n_i: white, per sample; G_i: gain error, uniform on ±gain_error_max, drawn once at construction.
// Also P0 (Table G.1 row 15, same noise and gain model), T0 and the measured ramp angle (linear signal
// conditioners, our scaling — see TransducerChainParams) on the same ADC.
//
// DAQ channels (kDaqChannels = 17): 0–13 stations 1–14, 14 P0, 15 T0, 16 φ_meas.
// Random streams: sub-streams derive_seed(seed, 0…6) = jitter, upstream band, low band, high band, white
// noise, gains, T0/φ noise. Same seed → bit-identical frames; a fault on one channel changes no other.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "sim/forcing/ar1.hpp"
#include "sim/forcing/random_stream.hpp"
#include "sim/transducers/adc.hpp"
#include "sim/transducers/calibration.hpp"
#include "sim/transducers/channel_fault.hpp"
#include "sim/transducers/station_band.hpp"
#include "sim/transducers/stations.hpp"

namespace stc::sim {

inline constexpr std::size_t kDaqChannels = 17;
namespace daq_channel {
inline constexpr std::size_t kP0 = 14;
inline constexpr std::size_t kT0 = 15;
inline constexpr std::size_t kPhi = 16;
}  // namespace daq_channel

struct TransducerChainParams {
  double sample_rate_hz = 10000.0;  ///< 10 kHz (Ch IV) or 1 kHz (Ch V–VI); every filter follows it

  /// ℓ of the shock/boundary-layer interaction the wall sees (sim/transducers/wall_pressure.hpp): the core
  /// profile's jump at the LE reaches the wall spread over ≈ 4ℓ. 0: the core pressure. The calibration's.
  double wall_interaction_length_in = 0.0;

  double jitter_sigma_in = 0.075 * kDuctHeight_in;  ///< δx: 0.05–0.1 D
  double jitter_tau_s = 0.3e-3;

  double upstream_sigma_q = 0.004;      ///< of q₁ (the supersonic core's q upstream of the LE)
  double upstream_corner_hz = 200.0;    ///< "kept below 200 Hz"
  double upstream_corr_length_in = 0.0; ///< independent: the boundary layer (≲ 0.25 in) ≪ the 1.188 in spacing

  double downstream_sigma_q1 = 0.02;       ///< 1–3 % of q₁, both bands together
  double low_band_corner_hz = 300.0;
  double high_band_corner_hz = 3000.0;
  double low_band_variance_fraction = 0.6; ///< the rest (0.4) in the high band
  double downstream_corr_length_in = 0.5 * kDuctHeight_in;

  double white_noise_psi = 0.005;  ///< n_i, per sample, also on P0
  double gain_error_max = 0.005;   ///< G_i uniform on [1 − max, 1 + max], channels 0–14

  std::array<ChannelCalibration, kCalibratedChannels> calibration = kTableG1;
  AdcParams adc{};  ///< NI PXI-6259: 16 bit, ±10 V

  /// T0 conditioner (thermocouple, our choice): 0 V at 459.67 °R (0 °F), 100 °R/V, so 520 °R reads 0.60 V and
  /// one LSB is 0.03 °R; noise 0.1 °R.
  double t0_R_at_zero_volts = 459.67;
  double t0_R_per_volt = 100.0;
  double t0_noise_R = 0.1;
  /// Ramp-angle feedback (the MTS controller's extension voltage, linearised): 0 V at 0 deg, 3 deg/V, so the
  /// 25 deg stop reads 8.3 V and one LSB is 0.0009 deg; noise 0.005 deg, below the 0.006 deg ramp-observer
  /// residuals of Table 6.5, which include it.
  double phi_deg_at_zero_volts = 0.0;
  double phi_deg_per_volt = 3.0;
  double phi_noise_deg = 0.005;
};

/// What the flow gives the chain at a sample instant (rig units).
struct TransducerInputs {
  double x_le_in;       ///< leading edge; +∞ (or past station 14) with no train, < 0 after unstart
  double q1_psi;        ///< dynamic pressure upstream of the LE, ½ γ p₁ M₁²
  double p0_psia;       ///< stagnation pressure
  double t0_R;          ///< stagnation temperature
  double phi_meas_deg;  ///< the angle sensor's reading (RampActuator::measured_deg)
};

/// One sample as the DAQ delivers it.
struct DaqFrame {
  std::array<std::int32_t, kDaqChannels> counts;  ///< ADC codes (Adc::kNoCounts for a dropout)
  std::array<double, kDaqChannels> volts;         ///< the codes' voltages (quantised)
  /// The conditioned signal before the ADC, in the channel's unit (psia, °R, deg): truth for tests and logs.
  std::array<double, kDaqChannels> analog;
};

class TransducerChain {
 public:
  /// Throws InputError (param in snake_case) for any parameter out of range.
  TransducerChain(const TransducerChainParams& params, std::uint64_t seed);

  /// First half of a sample: advances the jitter and returns where to evaluate p_q1d, x_i − δx (in).
  std::span<const double, kStations> begin_sample();
  /// Second half: p_q1d_psia[i] at begin_sample()'s positions. Never allocates.
  const DaqFrame& finish_sample(std::span<const double, kStations> p_q1d_psia, const TransducerInputs& in);
  /// Both halves with a callable p_q1d_psia(x_in).
  template <class F>
  const DaqFrame& sample(F&& p_q1d_psia_at_x_in, const TransducerInputs& in) {
    const auto x = begin_sample();
    std::array<double, kStations> p;
    for (std::size_t i = 0; i < kStations; ++i) p[i] = p_q1d_psia_at_x_in(x[i]);
    return finish_sample(p, in);
  }

  void set_fault(std::size_t channel, ChannelFault fault);  ///< std::out_of_range for a bad channel
  ChannelFault fault(std::size_t channel) const { return faults_.at(channel); }

  const DaqFrame& frame() const { return frame_; }
  double gain(std::size_t channel) const { return gains_.at(channel); }  ///< G_i, channels 0–14
  double jitter_in() const { return jitter_in_; }                        ///< δx of the current sample
  double fluctuation_psi(std::size_t station) const { return fluct_psi_.at(station); }  ///< p′_i, last sample
  const StationBand& upstream_band() const { return up_; }
  const StationBand& low_band() const { return low_; }
  const StationBand& high_band() const { return high_; }
  const Ar1& jitter_ar1() const { return jitter_ar1_; }
  const Adc& adc() const { return adc_; }
  const TransducerChainParams& params() const { return params_; }

 private:
  void deliver(std::size_t channel, double analog, double volts);

  TransducerChainParams params_;
  Adc adc_;
  RandomStream jitter_rng_, up_rng_, low_rng_, high_rng_, white_rng_, aux_rng_;
  Ar1 jitter_ar1_;
  StationBand up_, low_, high_;
  std::array<double, kCalibratedChannels> gains_{};
  std::array<ChannelFault, kDaqChannels> faults_{};
  std::array<double, kStations> x_eval_in_{};
  std::array<double, kStations> fluct_psi_{};
  DaqFrame frame_{};
  double jitter_in_ = 0.0;
  bool begun_ = false;
  bool delivered_ = false;  // frame_ holds a sample (what a stuck channel holds)
};

}  // namespace stc::sim
