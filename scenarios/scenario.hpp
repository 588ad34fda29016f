#pragma once
// A scenario (docs/design.md, "Scenarios, logs, reports"): one YAML file that says everything a run needs —
// operating point, run sequence, ramp program, x_Des schedule, controller, measurement, disturbances, noise
// and seeds, duration, rates, samples per set, loop policy and outputs. Its keys are declared once
// (scenario_schema(): every key with its type, default, range and meaning; `stc schema scenario` prints it as
// docs/reference/scenario.md); unknown keys, duplicate keys, wrong types, missing required keys and out-of-range values are
// YamlErrors "file:line:column: key.path: expected …" (exit 2) thrown before anything runs. The loader fills
// the config structs of sim/, controller/ and hal/; it runs nothing.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/control/controller.hpp"
#include "controller/stack/control_stack.hpp"
#include "hal/run_loop.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/reduced_plant.hpp"
#include "sim/plant/run_sequence.hpp"
#include "scenarios/schema.hpp"

namespace stc::scenario {

enum class ControllerMode { open_loop, integral, stack };
/// The mode as `controller.mode` spells it ("open_loop", "integral", "stack").
const char* to_string(ControllerMode m) noexcept;
enum class ClockMode { virtual_clock, realtime };

struct Scenario {
  std::string file;  ///< where it was read from ("" when built in code)
  std::string text;  ///< the YAML text itself (the run log carries it)
  std::string name, description, family;
  std::uint64_t seed = 1;
  double duration_s = 0.0;
  double sample_rate_hz = 1000.0;
  std::size_t samples_per_set = 1;
  bool set_boundary_glitch = false;
  double glitch_deg = 0.5;
  double re_per_ft = 0.0;  ///< when the operating point was given as a Reynolds number (else 0)

  sim::PlantConfig plant;   ///< flow (calibrated), actuator, transducers, forcing, hole, P0 profile, op
  std::string calibration;  ///< the calibration file used
  std::string solver;       ///< fitted | captured
  std::string plant_model = "quasi1d";  ///< plant.model: quasi1d | reduced
  std::string reduced_model_file;       ///< model reduced: the file read
  std::shared_ptr<const sim::ReducedModel> reduced;  ///< model reduced: the identified plant (else null)

  std::string ramp_kind;          ///< constant | steps | stairs | aprbs
  control::RampProgram ramp;      ///< the whole command program from t = 0 (tare included), deg
  control::RampProgram x_des;     ///< (t_s, in); empty when none
  ControllerMode controller = ControllerMode::open_loop;
  control::IntegralConfig integral;
  control::StackConfig stack;   ///< mode stack: from controller.file or inline controller.stack
  double tare_end_s = 0.0;      ///< the end of the run sequence's tare: the deployment, from which the program counts
  /// run_sequence with ambient or vacuum phases: the sim backend runs the rig's sequence (sim/plant/run_sequence.hpp).
  std::optional<sim::RunSequenceConfig> sequence;
  double open_s = std::numeric_limits<double>::infinity();  ///< stack: controller.open_s (the loop opens)
  std::string measurement = "rise_50";  ///< a controller/measure method name, or "none"
  /// The estimator's configuration, for the open-loop/integral estimator and the stack alike: the edge rules of
  /// measurement.{no_crossing_in, at_first_station_in, min_rise_ratio}, the stuck-station screen off with
  /// noise.transducers false, the sample rate.
  control::MeasureConfig measure;
  double safe_angle_deg = 0.0;

  ClockMode clock = ClockMode::virtual_clock;
  hal::OverrunPolicy overrun_policy = hal::OverrunPolicy::warn;
  unsigned overrun_limit = 10;
  double watchdog_s = 0.0;
  int fifo_priority = 0;
  bool lock_memory = false;

  std::string log_path;  ///< output.log (relative paths are relative to the working directory)
  bool log_truth = true;

  std::uint64_t samples() const;  ///< duration × rate
  control::OpenLoopConfig open_loop() const;
};

/// Reads and validates a scenario file.
Scenario load_scenario(const std::string& file);
/// The same from text; `file` names it in errors.
Scenario parse_scenario(const std::string& text, const std::string& file);

/// The scenario format's keys, each declared once (type, default, range, meaning): the loader reads by it and
/// `stc schema scenario` (or `stc run --schema`) prints it as docs/reference/scenario.md.
const Schema& scenario_schema();

/// The measurement methods a scenario may name (those that need no tare; "none" for no estimator).
std::vector<std::string> scenario_measurement_methods();

}  // namespace stc::scenario
