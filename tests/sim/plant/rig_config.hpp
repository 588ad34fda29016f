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

/// The same at Ch IV's 10 kHz, sampled as asked.
inline PlantConfig rig_config_10khz(Sampling sampling) {
  PlantConfig cfg = rig_config();
  cfg.actuator.sample_period_s = 1e-4;
  cfg.transducers.sample_rate_hz = 1e4;
  cfg.sampling = sampling;
  return cfg;
}

}  // namespace stc::sim::testing
