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

}  // namespace stc::hal
