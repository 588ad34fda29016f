#pragma once
// The plant the plant tests run: the calibrated flow at Table 5.1's high-Re APRBS runs (5.13–5.16:
// P0 23.41 psia, T0 512 °R, Re ≈ 7.1e6/ft), noise off unless a test turns it on.
#include "scenarios/flow_calibration.hpp"
#include "sim/plant/plant.hpp"

namespace stc::sim::testing {

inline PlantConfig rig_config() {
  PlantConfig cfg;
  cfg.flow = scenario::calibrated_flow_config();
  cfg.op = {23.41, 512.0};
  return cfg;
}

}  // namespace stc::sim::testing
