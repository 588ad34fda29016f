// The prediction metrics of controller/sysid/metrics.hpp over the predicted samples only (from `first` on), the
// residual autocorrelation with its 99 % band, and evaluate(): a model's h-step predictions pooled over records.
#include "controller/sysid/metrics.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {

PredictionMetrics prediction_metrics(std::span<const double> measured, std::span<const double> predicted,
                                     std::size_t first, std::size_t horizon) {
  if (measured.size() != predicted.size())
    throw InputError("data", std::to_string(predicted.size()) + " predictions for " + std::to_string(measured.size()) +
                                 " measurements; expected equal lengths");
  if (first >= measured.size()) throw InputError("data", "no predicted samples; expected a longer record");
  PredictionMetrics m;
  m.horizon = horizon;
  m.samples = measured.size() - first;
  const double n = static_cast<double>(m.samples);
  double se = 0.0, sum = 0.0, mean_y = 0.0;
  for (std::size_t k = first; k < measured.size(); ++k) {
    const double e = measured[k] - predicted[k];
    se += e * e;
    sum += e;
    mean_y += measured[k];
  }
  mean_y /= n;
  double sd = 0.0;
  for (std::size_t k = first; k < measured.size(); ++k) sd += (measured[k] - mean_y) * (measured[k] - mean_y);
  m.e_rms = std::sqrt(se / n);
  m.bias = sum / n;
  m.fit_percent = sd > 0.0 ? 100.0 * (1.0 - std::sqrt(se) / std::sqrt(sd)) : 0.0;
  return m;
}

PredictionMetrics prediction_metrics(std::span<const double> measured, const Prediction& p) {
  return prediction_metrics(measured, p.y, p.first, p.horizon);
}

Autocorrelation residual_autocorrelation(std::span<const double> e, std::size_t max_lag) {
  if (e.size() < 2 || max_lag >= e.size())
    throw InputError("data", "too short for the autocorrelation: " + std::to_string(e.size()) +
                                 " residuals; expected more than max_lag = " + std::to_string(max_lag));
  double mean = 0.0;
  for (double v : e) mean += v;
  mean /= static_cast<double>(e.size());
  double r0 = 0.0;
  for (double v : e) r0 += (v - mean) * (v - mean);
  Autocorrelation a;
  a.band99 = 2.5758293035489 / std::sqrt(static_cast<double>(e.size()));
  a.r.assign(max_lag + 1, 0.0);
  for (std::size_t tau = 0; tau <= max_lag; ++tau) {
    double s = 0.0;
    for (std::size_t k = 0; k + tau < e.size(); ++k) s += (e[k] - mean) * (e[k + tau] - mean);
    a.r[tau] = r0 > 0.0 ? s / r0 : (tau == 0 ? 1.0 : 0.0);
    if (tau > 0 && std::fabs(a.r[tau]) > a.band99) ++a.outside;
  }
  return a;
}

}  // namespace stc::control

namespace stc::control {

PredictionMetrics evaluate(const NarxModel& model, std::span<const IoRecord> records, std::size_t horizon) {
  if (records.empty()) throw InputError("data", "no records; expected at least one");
  std::vector<double> meas, pred;
  for (const auto& r : records) {
    const Prediction p = model.predict(r.y, r.u, horizon);
    meas.insert(meas.end(), r.y.begin() + static_cast<std::ptrdiff_t>(p.first), r.y.end());
    pred.insert(pred.end(), p.y.begin() + static_cast<std::ptrdiff_t>(p.first), p.y.end());
  }
  return prediction_metrics(meas, pred, 0, horizon);
}

}  // namespace stc::control
