#pragma once
// The metrics of one run as a campaign row: collected from the loop's rows in memory, so a
// campaign writes no run logs (and so needs no HDF5 call inside its threads). The numbers are those of
// `stc summary` on the same run's log (hal/run_metrics.hpp), plus the steady error:
//   e_rms_truth_in     RMS of truth x_LE − x_Des (Eq 4.2), where x_Des is defined
//   e_rms_meas_in      RMS of x_Meas − x_Des
//   overshoot_max_pct  the largest step overshoot (x_Meas when measured, else the truth), % of the step
//   settling_max_s     the longest settling time; NaN when a step never settles
//   steady_error_in    the largest |mean(x − x_Des)| over the last 20 % of each set point's hold that lies
//                      after the loop closes (controller.start_s), on the same signal as the overshoot
//   unstarts           rising edges of truth/unstarted
//   overruns           the loop's overruns
//   exit_code          the run's exit code (0 completed; 1 a safe stop or a failure)
//   x_le_final_in      the truth at the last sample;  phi_cmd_final_deg  the last command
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

 private:
  std::vector<double> x_des_, x_meas_, x_true_, unstarted_;
  double phi_cmd_last_ = 0.0;
};

/// Runs a scenario on the sim backend's virtual clock and returns its metrics. `log_path` non-empty also writes
/// the run log there (single-threaded use only: the HDF5 library here is not thread-safe).
std::vector<double> run_metrics(const scenario::Scenario& s, const std::string& log_path = "");

}  // namespace stc::runner
