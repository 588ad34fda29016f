#pragma once
// Metrics of a run (stc summary), on plain vectors so that they are tested on hand-made signals.
//   e_rms(a, b)    RMS of a − b over the samples where both are finite (Eq 4.2); NaN when there are none.
//   steps(x_des)   the set-point changes: index, from, to (a change of more than `min_step_in`).
//   overshoot      per step: the largest excursion of the response beyond the new set point, in the step's
//                  direction, before the next step, as a fraction of |to − from| (0 when it never passes).
//   settling       per step: the time from the step until the response's `smooth`-sample moving mean stays
//                  within `band_fraction`·|to − from| (at least `band_min_in`) of the set point up to the next
//                  step; NaN when it never settles.
//   rising_edges   how many times a 0/1 flag goes from 0 to 1 (unstarts).
//   score_run      every metric of one run (stc summary and a campaign's row), each over a stated set of samples.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace stc::hal {

double e_rms(const std::vector<double>& a, const std::vector<double>& b);

struct StepResponse {
  std::size_t index = 0;  ///< the first sample at the new set point
  double from_in = 0.0, to_in = 0.0;
  double overshoot = 0.0;  ///< fraction of the step
  double settling_s = 0.0;
};

struct StepOptions {
  double min_step_in = 0.5;
  double band_fraction = 0.1;
  double band_min_in = 0.25;
  std::size_t smooth = 10;
};

std::vector<StepResponse> step_responses(const std::vector<double>& x_des, const std::vector<double>& x,
                                         double period_s, const StepOptions& o = {});
std::size_t rising_edges(const std::vector<double>& flag);

/// The signals of one run, one value per sample (empty or all-NaN when the run has no such signal).
struct RunSignals {
  const std::vector<double>& x_des_in;
  const std::vector<double>& x_meas_in;  ///< the controller's estimate
  const std::vector<double>& x_true_in;  ///< the plant's truth (simulated runs)
  const std::vector<double>& unstarted;  ///< 0/1
  const std::vector<double>& phi_cmd_deg;
};

/// The metrics of one run and the samples each is taken over.
///   scored window    the samples from `from_k` (where the loop closes, controller.start_s; 0 open loop) to the end.
///   e_rms_*          over the scored samples where x_Des and every signal the run has (x_Meas when it measures,
///                    the truth when it is simulated) are finite: the three e_RMS use the same samples. The
///                    window's samples without an estimate are counted in samples_without_estimate.
///   overshoot, settling  every set-point step in the window (x_Meas when measured, else the truth).
///   steady_error_in  the largest |mean(x − x_Des)| over the last 20 % of each set-point hold in the window.
///   unstarts         rising edges of `unstarted` over the whole run (a tare unstart counts).
///   *_final          the last sample's value (the controller's last command, not the safe command written after).
struct RunScore {
  std::size_t from_k = 0;
  std::size_t samples_scored = 0;  ///< the samples behind the e_RMS
  std::size_t samples_without_estimate = 0;
  double e_rms_truth_vs_des_in = 0.0, e_rms_meas_vs_des_in = 0.0, e_rms_meas_vs_truth_in = 0.0;
  std::vector<StepResponse> steps;
  double overshoot_max_pct = 0.0, settling_max_s = 0.0;  ///< NaN without steps; settling NaN when one never settles
  double steady_error_in = 0.0;
  std::size_t unstarts = 0;
  double x_le_final_in = 0.0, phi_cmd_final_deg = 0.0;
};

RunScore score_run(const RunSignals& s, std::size_t from_k, double period_s, const StepOptions& o = {});

}  // namespace stc::hal
