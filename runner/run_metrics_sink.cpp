// A run's metrics as a campaign row (runner/run_metrics_sink.hpp defines them): the loop's rows kept in buffers
// reserved up front (append() never reallocates), the errors taken from where the loop closes, and run_metrics(): one
// run on the virtual clock with the truth recorded, with or without a run log.
#include "runner/run_metrics_sink.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runner/run_scenario.hpp"
#include "hal/clock.hpp"
#include "hal/run_metrics.hpp"

namespace stc::runner {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool any_finite(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// The largest |mean(x − x_des)| over the last 20 % of each constant stretch of x_des after `from_k`.
double steady_error(const std::vector<double>& x_des, const std::vector<double>& x, std::size_t from_k) {
  double worst = kNaN;
  std::size_t i = 0;
  while (i < x_des.size()) {
    std::size_t j = i;
    while (j < x_des.size() && (x_des[j] == x_des[i] || (std::isnan(x_des[j]) && std::isnan(x_des[i])))) ++j;
    const std::size_t len = j - i, a = j - len / 5;
    if (std::isfinite(x_des[i]) && len >= 5 && a >= from_k) {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t k = a; k < j; ++k)
        if (std::isfinite(x[k])) {
          sum += x[k] - x_des[k];
          ++n;
        }
      if (n) {
        const double e = std::fabs(sum / static_cast<double>(n));
        if (!(worst >= e)) worst = e;
      }
    }
    i = j;
  }
  return worst;
}
}  // namespace

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> n = {"e_rms_truth_in", "e_rms_meas_in", "overshoot_max_pct", "settling_max_s",
                                             "steady_error_in", "unstarts", "overruns", "exit_code",
                                             "x_le_final_in", "phi_cmd_final_deg"};
  return n;
}

MetricsSink::MetricsSink(std::size_t samples) {
  x_des_.reserve(samples);
  x_meas_.reserve(samples);
  x_true_.reserve(samples);
  unstarted_.reserve(samples);
}

void MetricsSink::append(const hal::TickRecord& r) noexcept {
  if (x_des_.size() == x_des_.capacity()) return;  // never reallocate here (append is noexcept)
  x_des_.push_back(r.x_des_in);
  x_meas_.push_back(r.estimates.x_meas_in);
  x_true_.push_back(r.truth ? r.truth->x_le_in : kNaN);
  unstarted_.push_back(r.truth && r.truth->unstarted ? 1.0 : 0.0);
  phi_cmd_last_ = r.command.phi_cmd_deg;
}

std::vector<double> MetricsSink::metrics(const scenario::Scenario& s, const hal::RunSummary& summary) const {
  const double period_s = 1.0 / s.sample_rate_hz;
  const bool has_meas = any_finite(x_meas_);
  const std::vector<double>& resp = has_meas ? x_meas_ : x_true_;
  const auto steps = hal::step_responses(x_des_, resp, period_s);
  double os = steps.empty() ? kNaN : 0.0, settle = steps.empty() ? kNaN : 0.0;
  for (const auto& st : steps) {
    os = std::max(os, 100.0 * st.overshoot);
    settle = std::isfinite(st.settling_s) && std::isfinite(settle) ? std::max(settle, st.settling_s) : kNaN;
  }
  const double closes_s = s.controller == scenario::ControllerMode::open_loop ? 0.0 : s.integral.start_s;
  const auto from_k = static_cast<std::size_t>(std::max(0.0, std::ceil(closes_s * s.sample_rate_hz)));
  // e_RMS from the moment the loop closes: before it the set point is not being followed.
  auto tail = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(std::min(from_k, v.size())), v.end());
  };
  return {hal::e_rms(tail(x_true_), tail(x_des_)),
          hal::e_rms(tail(x_meas_), tail(x_des_)),
          os,
          settle,
          steady_error(x_des_, resp, from_k),
          static_cast<double>(hal::rising_edges(unstarted_)),
          static_cast<double>(summary.stats.overruns),
          static_cast<double>(summary.exit_code()),
          x_true_.empty() ? kNaN : x_true_.back(),
          phi_cmd_last_};
}

std::vector<double> run_metrics(const scenario::Scenario& s_in, const std::string& log_path) {
  scenario::Scenario s = s_in;
  s.clock = scenario::ClockMode::virtual_clock;  // a campaign runs as fast as it can
  s.log_truth = true;                            // the metrics need the truth whether or not a log is kept
  MetricsSink sink(static_cast<std::size_t>(s.samples()) + 1);
  if (!log_path.empty()) {
    RunOptions o;
    o.log_path = log_path;
    o.signals = false;
    o.observer = &sink;
    const RunResult res = run_sim(s, o);
    return sink.metrics(s, res.summary);
  }
  hal::SimDaq daq(sim_daq_config(s));
  hal::VirtualClock clock;
  auto controller = make_controller(s);
  hal::LoopConfig lc = loop_config(s);
  lc.record_truth = true;
  const hal::RunSummary summary = hal::run_loop(daq, *controller, clock, lc, &sink);
  return sink.metrics(s, summary);
}

}  // namespace stc::runner
