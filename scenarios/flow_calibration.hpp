#pragma once
// The plant's calibration file (data/plant_calibration.yaml, written by validation/calibrate_static): the
// fitted and held parameters of the flow model, with the residual tables beside them (ignored here).
#include <array>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>

#include "sim/flow/flow_config.hpp"
#include "scenarios/schema.hpp"
#include "sim/plant/plant.hpp"

namespace stc::scenario {

/// The calibration file the build knows (the source tree's data/plant_calibration.yaml), or the file named
/// by the environment variable STC_PLANT_CALIBRATION.
std::string default_calibration_path();

/// The file's keys, each declared once (`stc schema calibration`); the flow parameters' defaults are FlowConfig's.
const Schema& calibration_schema();

/// The calibration's `transducers` keys, each bound to the TransducerChainParams member it sets (whose default
/// is the documented one): what the wall stations see and the chain's noise, which `stc calibrate --logs` fits.
struct TransducerKey {
  const char* key;
  double lo, hi;
  const char* expected;
  const char* help;
  double& (*field)(sim::TransducerChainParams&);
};
inline constexpr TransducerKey kTransducerKeys[] = {
    {"wall_interaction_length_in", 0.0, 2.5, "0 <= wall_interaction_length_in <= 2.5 in",
     "the length over which a station averages the wall pressure, in",
     [](sim::TransducerChainParams& t) -> double& { return t.wall_interaction_length_in; }},
    {"upstream_sigma_q", 0.0, 0.05, "0 <= upstream_sigma_q <= 0.05",
     "the wall-pressure fluctuation ahead of the LE, relative to the core's dynamic pressure q (below its corner)",
     [](sim::TransducerChainParams& t) -> double& { return t.upstream_sigma_q; }},
    {"downstream_sigma_q1", 0.0, 0.2, "0 <= downstream_sigma_q1 <= 0.2",
     "the fluctuation behind the LE, relative to q upstream of it (both bands together)",
     [](sim::TransducerChainParams& t) -> double& { return t.downstream_sigma_q1; }},
    {"white_noise_psi", 0.0, 1.0, "0 <= white_noise_psi <= 1 psi",
     "each channel's white noise per sample (the amplifier and the DAQ), psi",
     [](sim::TransducerChainParams& t) -> double& { return t.white_noise_psi; }},
};

/// Everything a calibration file says, read once: the flow (FlowConfig's defaults overlaid), the unsteadiness
/// (ForcingConfig's where absent; the seed stays 1, it comes from the run) and the `transducers` keys the file
/// gives (kTransducerKeys' order; absent ones keep the chain's values).
struct PlantCalibration {
  sim::FlowConfig flow;
  sim::ForcingConfig forcing;
  std::array<std::optional<double>, std::size(kTransducerKeys)> transducers{};
};
PlantCalibration load_plant_calibration(const std::string& path = default_calibration_path());

/// The default plant: FlowConfig's defaults overlaid with the calibration file.
sim::FlowConfig calibrated_flow_config(const std::string& path = default_calibration_path());

/// The plant's unsteadiness from the calibration file's `unsteadiness` section (the throat-area and P0
/// regulator forcing, docs/physics.md "Unsteadiness"); what the file leaves out keeps ForcingConfig's value
/// (off). The seed is not part of a calibration: it stays 1 here and comes from the run.
sim::ForcingConfig calibrated_forcing(const std::string& path = default_calibration_path());

/// The range each forcing parameter is accepted in, wherever it is read (the calibration's `unsteadiness`,
/// a scenario's `noise`): one place for the bounds and for what the error says.
struct ForcingRange {
  const char* key;
  double lo, hi;
  const char* expected;
  const char* help;
};
inline constexpr ForcingRange kForcingRanges[] = {
    {"throat_sigma", 0.0, 0.05, "0 <= throat_sigma <= 0.05", "relative throat-area forcing (0: off)"},
    {"throat_tau_s", 1e-3, 1.0, "0.001 <= throat_tau_s <= 1 s", "its correlation time, s"},
    {"p0_sigma", 0.0, 0.05, "0 <= p0_sigma <= 0.05", "relative P0 regulator noise (0: off)"},
    {"p0_tau_s", 1e-3, 1.0, "0.001 <= p0_tau_s <= 1 s", "its correlation time, s"},
};
/// The ForcingConfig field a range is for (kForcingRanges' order).
inline double& forcing_field(sim::ForcingConfig& f, std::size_t i) {
  double* fields[] = {&f.throat_sigma, &f.throat_tau_s, &f.p0_sigma, &f.p0_tau_s};
  return *fields[i];
}

/// The calibration file's `transducers` section (kTransducerKeys) applied to `params`; keys absent keep their
/// values.
void apply_transducer_calibration(const std::string& path, sim::TransducerChainParams& params);
void apply_transducer_calibration(const PlantCalibration& calibration, sim::TransducerChainParams& params);

}  // namespace stc::scenario
