#pragma once
// The rig file (stc-rig RIG.yaml): the comedi device, subdevices, the channel map and calibration of the 17
// analog inputs and the ramp command's analog output. Located errors as for scenarios; the keys are declared in
// rig_schema() (`stc schema rig`, docs/reference/rig.md). channels is optional (board channels 0–16, range 0,
// Table G.1 and the T0/φ scalings); given, it has 17 entries in the logical order stations 1–14, P0, T0, φ_meas.
#include <string>

#include "hal/comedi_config.hpp"
#include "scenarios/schema.hpp"

namespace stc::scenario {

/// The rig file's keys, defaults from ComediConfig.
const Schema& rig_schema();
hal::ComediConfig load_rig_file(const std::string& file);
hal::ComediConfig parse_rig_file(const std::string& text, const std::string& file);

}  // namespace stc::scenario
