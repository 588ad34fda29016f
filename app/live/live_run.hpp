#pragma once
// A run with the live view beside it (`stc run --live`, `stc-rig --live`): the server started before the loop,
// every row handed to it through the loop's observer (hal::LiveFeed's ring, plus the run's metrics), and when
// the loop has stopped the end event (the caller's report, the safe state, the metrics) sent at once.
#include <functional>
#include <string>

#include "app/report.hpp"
#include "runner/run_scenario.hpp"

namespace stc::app {

/// What the stream's `info` event says of a run: from its scenario (a live run) or a log's attributes (`stc view`).
struct LiveRunInfo {
  std::string name, family, controller = "open_loop";
  double sample_rate_hz = 1000.0, duration_s = 0.0, loop_closes_s = 0.0, safe_angle_deg = 0.0;
  bool view = false;  ///< a finished log: the page shows its time slider
};
LiveRunInfo live_run_info(const scenario::Scenario& s);
/// The `info` event (with the stations' positions).
Report live_info(const LiveRunInfo& info);

/// How the loop stopped, for the `stopped` event (from the run's summary, or a log's attributes).
struct LiveStop {
  std::string reason, message;
  double final_command_deg = 0.0;
  bool safe_confirmed = true;
  long long exit_code = 0;
};
Report live_stopped(const LiveStop& stop);

/// Runs `run(o)`; with `address` non-null the live view serves there while it runs and `hold_s` after it.
/// `report` gives the end event's first part (what the command prints).
runner::RunResult run_with_live(const scenario::Scenario& s, runner::RunOptions o, const std::string* address,
                                double hold_s, const std::function<runner::RunResult(const runner::RunOptions&)>& run,
                                const std::function<Report(const runner::RunResult&)>& report);

}  // namespace stc::app
