#pragma once
// Runs a Daq through the one run pipeline (runner::run_with: a scenario, its controller, the loop, the run log)
// and reads back what the log says about the stop: its finishing attributes and its rows. Shared by the fault
// tests of the sim build (a fake Daq) and of the comedi build (ComediDaq on a fake device).
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "hal/clock.hpp"
#include "hal/h5_reader.hpp"
#include "runner/run_scenario.hpp"
#include "scenarios/scenario.hpp"

namespace stc::test {

/// 0.1 s open loop at 17 deg in sets of 10 (10 sets), safe angle 0 deg: what the fault tests run.
inline const char* kFaultScenario =
    "name: fault\nduration_s: 0.1\nsamples_per_set: 10\nramp_program: {type: steps, steps: [[0, 17]]}\n";

struct LoggedStop {
  runner::RunResult result;
  std::string stop_reason, stop_message;
  double safe_state_confirmed = -1, exit_code = -1;
  std::vector<double> loop_flags, phi_cmd_deg;
};

inline LoggedStop run_logged(hal::Daq& daq, const std::string& tag) {
  const scenario::Scenario s = scenario::parse_scenario(kFaultScenario, "fault.yaml");
  runner::RunOptions o;
  o.log_path = (std::filesystem::temp_directory_path() / ("stc_fault_" + tag + "_" + std::to_string(getpid()) + ".h5")).string();
  o.signals = false;
  hal::VirtualClock clock;
  LoggedStop out;
  out.result = runner::run_with(s, daq, clock, o);
  {
    hal::H5Reader rd(o.log_path);
    out.stop_reason = rd.attribute_string("stop_reason");
    out.stop_message = rd.attribute_string("stop_message");
    out.safe_state_confirmed = rd.attribute_number("safe_state_confirmed");
    out.exit_code = rd.attribute_number("exit_code");
    out.loop_flags = rd.read_vector("loop/flags");
    out.phi_cmd_deg = rd.read_vector("actuator/phi_cmd_deg");
  }
  std::filesystem::remove(o.log_path);
  return out;
}

}  // namespace stc::test
