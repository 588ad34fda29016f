#pragma once
// The rig file (stc-rig RIG.yaml): the comedi device, subdevices, the channel map and calibration of the 17
// analog inputs and the ramp command's analog output. Located errors as for scenarios. Keys:
//   device: /dev/comedi0            sample_rate_hz: 1000
//   analog_input:  {subdevice: -1, aref: ground|common|diff|other,
//                   channels: [{channel: 0, range: 0, slope: 4.7394, intercept: 0.0676}, ... 17 entries]}
//   analog_output: {subdevice: -1, channel: 0, range: 0, volts_per_deg: 0.4, volts_at_zero_deg: 0}
// channels is optional (board channels 0–16, range 0, Table G.1 and the T0/φ scalings); given, it has 17
// entries in the logical order stations 1–14, P0, T0, φ_meas.
#include <string>

#include "hal/comedi_config.hpp"

namespace stc::scenario {

hal::ComediConfig load_rig_file(const std::string& file);
hal::ComediConfig parse_rig_file(const std::string& text, const std::string& file);

}  // namespace stc::scenario
