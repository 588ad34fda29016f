#pragma once
// The comedi backend's configuration (what a rig file says; scenarios/rig_file.hpp reads it). Plain data, no
// comedilib type, so the default (sim) build can read and check a rig file too.
#include <array>
#include <string>

#include "hal/channel_map.hpp"
#include "hal/daq.hpp"

namespace stc::hal {

enum class Aref : unsigned { ground = 0, common = 1, diff = 2, other = 3 };  ///< comedi's AREF_* values

struct ComediConfig {
  std::string device = "/dev/comedi0";
  double sample_rate_hz = 1000.0;
  int ai_subdevice = -1;  ///< -1: the first analog-input subdevice
  int ao_subdevice = -1;  ///< -1: the first analog-output subdevice
  Aref aref = Aref::diff;
  /// Logical channel c (stations 1–14, P0, T0, φ_meas) is board channel ai_channel[c], range ai_range[c].
  std::array<unsigned, kChannels> ai_channel = [] {
    std::array<unsigned, kChannels> a{};
    for (unsigned i = 0; i < kChannels; ++i) a[i] = i;
    return a;
  }();
  std::array<unsigned, kChannels> ai_range{};  ///< comedi range index (0: the widest, ±10 V on the 6259)
  ChannelMap channels{};                       ///< volts → psia / °R / deg (Table G.1 by default)
  unsigned ao_channel = 0;
  unsigned ao_range = 0;
  /// The ramp command: volts = volts_at_zero_deg + volts_per_deg · deg (the actuator computer's input).
  double ao_volts_per_deg = 0.4;
  double ao_volts_at_zero_deg = 0.0;
};

}  // namespace stc::hal
