// A run's metrics as a campaign row (runner/run_metrics_sink.hpp defines them): the loop's rows kept in buffers
// reserved up front (append() never reallocates), scored by hal::score_run from where the loop closes, and
// run_metrics(): one run on the virtual clock with the truth recorded, with or without a run log.
#include "runner/run_metrics_sink.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runner/run_scenario.hpp"
#include "hal/clock.hpp"
#include "hal/run_metrics.hpp"

namespace stc::runner {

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
  phi_cmd_.reserve(samples);
}

void MetricsSink::append(const hal::TickRecord& r) noexcept {
  if (x_des_.size() == x_des_.capacity()) return;  // never reallocate here (append is noexcept)
  x_des_.push_back(r.x_des_in);
  x_meas_.push_back(r.estimates.x_meas_in);
  x_true_.push_back(r.truth ? r.truth->x_le_in : std::numeric_limits<double>::quiet_NaN());
  unstarted_.push_back(r.truth && r.truth->unstarted ? 1.0 : 0.0);
  phi_cmd_.push_back(r.command.phi_cmd_deg);
}

std::size_t MetricsSink::loop_closes_k(const scenario::Scenario& s) {
  const double closes_s = s.controller == scenario::ControllerMode::open_loop ? 0.0 : s.integral.start_s;
  return static_cast<std::size_t>(std::max(0.0, std::ceil(closes_s * s.sample_rate_hz)));
}

std::vector<double> MetricsSink::metrics(const scenario::Scenario& s, const hal::RunSummary& summary) const {
  const hal::RunScore m = hal::score_run({x_des_, x_meas_, x_true_, unstarted_, phi_cmd_}, loop_closes_k(s),
                                         1.0 / s.sample_rate_hz);
  return {m.e_rms_truth_vs_des_in,
          m.e_rms_meas_vs_des_in,
          m.overshoot_max_pct,
          m.settling_max_s,
          m.steady_error_in,
          static_cast<double>(m.unstarts),
          static_cast<double>(summary.stats.overruns),
          static_cast<double>(summary.exit_code()),
          m.x_le_final_in,
          m.phi_cmd_final_deg};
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
