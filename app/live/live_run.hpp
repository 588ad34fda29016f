#pragma once
// A run with the live view beside it (`stc run --live`, `stc-rig --live`): the server started before the loop,
// every row handed to it through the loop's observer (hal::LiveFeed's ring, plus the run's metrics), and when
// the loop has stopped the end event (the caller's report, the safe state, the metrics) sent at once.
#include <functional>
#include <string>

#include "app/report.hpp"
#include "runner/run_scenario.hpp"

namespace stc::app {

/// Runs `run(o)`; with `address` non-null the live view serves there while it runs and `hold_s` after it.
/// `report` gives the end event's first part (what the command prints).
runner::RunResult run_with_live(const scenario::Scenario& s, runner::RunOptions o, const std::string* address,
                                double hold_s, const std::function<runner::RunResult(const runner::RunOptions&)>& run,
                                const std::function<Report(const runner::RunResult&)>& report);

}  // namespace stc::app
