#pragma once
// The metrics of one run as a campaign row: collected from the loop's rows in memory, so a
// campaign writes no run logs (and so needs no HDF5 call inside its threads). They are hal::score_run's
// (hal/run_metrics.hpp), the same as `stc summary` gives on the run's log, scored from where the loop closes
// (controller.start_s):
//   e_rms_truth_in     RMS of truth x_LE − x_Des (Eq 4.2)  } both over the same samples: those of the window
//   e_rms_meas_in      RMS of x_Meas − x_Des               } where x_Des, x_Meas and the truth are finite
//   overshoot_max_pct  the largest overshoot of the window's steps (x_Meas when measured, else the truth), %
//   settling_max_s     the longest settling time; NaN when a step never settles
//   steady_error_in    the largest |mean(x − x_Des)| over the last 20 % of each set point's hold in the window
//   unstarts           rising edges of truth/unstarted (the whole run)
//   overruns           the loop's overruns
//   exit_code          the run's exit code (0 completed; 1 a safe stop or a failure)
//   x_le_final_in      the truth at the last sample;  phi_cmd_final_deg  the controller's last command
#include <string>
#include <vector>

#include "hal/run_loop.hpp"
#include "scenarios/scenario.hpp"

namespace stc::runner {

const std::vector<std::string>& metric_names();

class MetricsSink final : public hal::TickSink {
 public:
  explicit MetricsSink(std::size_t samples);
  void append(const hal::TickRecord& r) noexcept override;
  /// The metrics in metric_names() order.
  std::vector<double> metrics(const scenario::Scenario& s, const hal::RunSummary& summary) const;
  /// The first scored sample: where the loop closes (0 for an open-loop run).
  static std::size_t loop_closes_k(const scenario::Scenario& s);

 private:
  std::vector<double> x_des_, x_meas_, x_true_, unstarted_, phi_cmd_;
};

/// Runs a scenario on the sim backend's virtual clock and returns its metrics. `log_path` non-empty also writes
/// the run log there (single-threaded use only: the HDF5 library here is not thread-safe).
std::vector<double> run_metrics(const scenario::Scenario& s, const std::string& log_path = "");

}  // namespace stc::runner
