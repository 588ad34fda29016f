// The channel map's rig default (hal/channel_map.hpp): Table G.1's pressure channels and the transducer chain's T0 and
// φ scalings, checked at compile time against the sim's channel layout; and the IoStatus names.
#include "hal/channel_map.hpp"

#include "sim/transducers/transducer_chain.hpp"

namespace stc::hal {

static_assert(kChannels == sim::kDaqChannels, "the HAL's channel map is the transducer chain's");
static_assert(channel::kP0 == sim::daq_channel::kP0 && channel::kT0 == sim::daq_channel::kT0 &&
              channel::kPhi == sim::daq_channel::kPhi);

std::array<ChannelScale, kChannels> ChannelMap::rig_default() {
  std::array<ChannelScale, kChannels> s{};
  for (std::size_t i = 0; i < sim::kCalibratedChannels; ++i)
    s[i] = {sim::kTableG1[i].slope_psia_per_volt, sim::kTableG1[i].intercept_psia};
  const sim::TransducerChainParams p;
  s[channel::kT0] = {p.t0_R_per_volt, p.t0_R_at_zero_volts};
  s[channel::kPhi] = {p.phi_deg_per_volt, p.phi_deg_at_zero_volts};
  return s;
}

const char* to_string(IoStatus s) noexcept {
  switch (s) {
    case IoStatus::ok: return "ok";
    case IoStatus::late: return "late";
    case IoStatus::dropout: return "dropout";
    case IoStatus::end_of_data: return "end of data";
    case IoStatus::device_error: return "device error";
    case IoStatus::interrupted: return "interrupted";
  }
  return "?";
}

}  // namespace stc::hal
