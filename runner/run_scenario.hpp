#pragma once
// The one run pipeline, what `stc run`, `stc replay`, `stc sweep` and `stc-rig` share: a validated Scenario turned into a
// controller, a loop configuration and a run log, run through some Daq on some clock.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "controller/control/controller.hpp"
#include "hal/run_log.hpp"
#include "hal/run_loop.hpp"
#include "hal/sim_daq.hpp"
#include "scenarios/scenario.hpp"

namespace stc::runner {

std::unique_ptr<control::Controller> make_controller(const scenario::Scenario& s);
hal::LoopConfig loop_config(const scenario::Scenario& s);
hal::SimDaqConfig sim_daq_config(const scenario::Scenario& s);
/// The log's creation attributes: version, revision, scenario (text, file, name, family), seed, rates, the
/// backend, the calibration.
hal::Attributes log_attributes(const scenario::Scenario& s, const std::string& backend);

struct RunOptions {
  std::string log_path;          ///< "" : the scenario's output.log
  bool progress = false;         ///< a progress bar on stderr (the caller checks that it is a terminal)
  bool signals = true;           ///< SIGINT/SIGTERM stop the run (safe state, log finalised)
  hal::Attributes extra;         ///< more creation attributes
  hal::TickSink* observer = nullptr;  ///< also sees every row (a campaign's metrics)
  /// Called the moment the loop has stopped (the safe state written), before the log is finished.
  std::function<void(const hal::RunSummary&)> on_stop;
};

struct RunResult {
  hal::RunSummary summary;
  std::string log_path;
  std::uint64_t rows = 0;
  double x_le_last_in = 0.0;  ///< the truth at the last sample (simulated runs)
};

/// One line for stderr after a run that did not complete (exit_code() != 0): the stop reason and what failed,
/// the samples run, the ramp's command, whether the device confirmed it, and the log.
std::string stop_line(const RunResult& r);
/// Creates the log (its folder too), runs the loop, finishes the log with the loop's statistics.
RunResult run_with(const scenario::Scenario& s, hal::Daq& daq, hal::Clock& clock, const RunOptions& o);
/// The sim backend on the scenario's clock (virtual or realtime).
RunResult run_sim(const scenario::Scenario& s, const RunOptions& o);

}  // namespace stc::runner
