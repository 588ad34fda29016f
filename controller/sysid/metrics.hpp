#pragma once
// Goodness of a prediction, always with its horizon (docs/notes.md: MATLAB's `compare` defaults to an infinite
// horizon, estimation reports one-step fits):
//   e = y − ŷ over the predicted samples,  e_RMS = sqrt(mean e²) (Eq 4.2),  bias = mean e,
//   fit % = 100 (1 − ‖y − ŷ‖ / ‖y − mean y‖)  (MATLAB `compare`'s NRMSE fit),
// and the residuals' normalised autocorrelation r(τ) = Σ e'(k) e'(k+τ) / Σ e'², e' = e − mean e, with the
// 99 % band ±2.576/√N of white residuals.
#include <cstddef>
#include <span>
#include <vector>

#include "controller/sysid/narx.hpp"

namespace stc::control {

struct PredictionMetrics {
  std::size_t horizon = 1;  ///< 1 one-step, h k-step, 0 free run (infinite)
  std::size_t samples = 0;
  double e_rms = 0.0;
  double bias = 0.0;  ///< mean(y − ŷ)
  double fit_percent = 0.0;
};

/// Over samples [first, n). Throws InputError for unequal lengths or no samples.
PredictionMetrics prediction_metrics(std::span<const double> measured, std::span<const double> predicted,
                                     std::size_t first, std::size_t horizon);
PredictionMetrics prediction_metrics(std::span<const double> measured, const Prediction& p);

struct Autocorrelation {
  std::vector<double> r;  ///< r[0] = 1, …, r[max_lag]
  double band99 = 0.0;    ///< 2.576 / sqrt(N)
  std::size_t outside = 0;  ///< lags 1 … max_lag with |r| > band99
};
Autocorrelation residual_autocorrelation(std::span<const double> residuals, std::size_t max_lag);

}  // namespace stc::control

namespace stc::control {

/// The model's predictions over several records, pooled into one set of metrics (each record predicted on its
/// own; a free run is seeded with the record's first max_lag() measured outputs).
PredictionMetrics evaluate(const NarxModel& model, std::span<const IoRecord> records, std::size_t horizon);

}  // namespace stc::control
