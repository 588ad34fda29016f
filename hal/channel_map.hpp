#pragma once
// Volts → engineering units for the rig's 17 channels (hal/ does the conversion, docs/design.md "The data flow").
// Channels 0–14: Table G.1, pressure = slope · volts + intercept (psia); 15: T0, 16: φ_meas, both linear
// signal conditioners (our scalings, sim/transducers/transducer_chain.hpp). The same table serves the sim
// backend (its transducer chain writes volts with Table G.1) and the comedi backend (the rig file may
// override it after a recalibration). A NaN voltage (a dropout) gives a NaN reading.
#include <array>
#include <cmath>
#include <cstddef>

#include "controller/measure/sample.hpp"
#include "hal/daq.hpp"

namespace stc::hal {

struct ChannelScale {
  double per_volt = 1.0;  ///< unit per volt
  double offset = 0.0;    ///< unit at 0 V
  double convert(double volts) const noexcept { return per_volt * volts + offset; }
};

struct ChannelMap {
  std::array<ChannelScale, kChannels> scale = rig_default();
  /// Table G.1 (rows 1–15 in printed order = channels 0–14), T0 0 V at 459.67 °R with 100 °R/V, φ 3 deg/V.
  static std::array<ChannelScale, kChannels> rig_default();

  void to_sample(double t_s, const std::array<double, kChannels>& volts, control::Sample& s) const noexcept {
    s.t_s = t_s;
    for (std::size_t i = 0; i < control::kStations; ++i) s.p_psia[i] = scale[i].convert(volts[i]);
    s.p0_psia = scale[channel::kP0].convert(volts[channel::kP0]);
    s.t0_R = scale[channel::kT0].convert(volts[channel::kT0]);
    s.phi_meas_deg = scale[channel::kPhi].convert(volts[channel::kPhi]);
  }
};

}  // namespace stc::hal
