// The run pipeline of runner/run_scenario.hpp: the scenario's controller, loop and sim-backend configurations and the
// log's attributes; run_with() runs the loop into a run log (with progress and stop signals) and adds the finishing
// attributes; run_sim() runs the sim backend on the virtual or the monotonic clock.
#include "runner/run_scenario.hpp"

#include "runner/run_metrics_sink.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "controller/measure/le_estimator.hpp"
#include "controller/stack/stack_controller.hpp"
#include "core/error.hpp"
#include "hal/clock.hpp"
#include "hal/realtime.hpp"
#include "hal/signals.hpp"
#include "stc_version.hpp"

namespace stc::runner {

std::unique_ptr<control::Controller> make_controller(const scenario::Scenario& s) {
  std::unique_ptr<control::LeEstimator> est;
  if (s.measurement != "none") est = control::make_estimator(s.measurement, s.measure, nullptr);
  if (s.controller == scenario::ControllerMode::stack)
    return std::make_unique<control::StackController>(s.open_loop(), s.stack, s.integral.start_s, s.tare_end_s,
                                                      s.open_s);
  if (s.controller == scenario::ControllerMode::integral)
    return std::make_unique<control::IntegralController>(s.open_loop(), s.integral, std::move(est));
  return std::make_unique<control::OpenLoopController>(s.open_loop(), std::move(est));
}

hal::LoopConfig loop_config(const scenario::Scenario& s) {
  hal::LoopConfig c;
  c.samples_per_set = s.samples_per_set;
  c.samples = s.samples();
  c.x_des = s.x_des;
  c.initial.phi_cmd_deg = s.ramp.front().second;
  c.overrun_policy = s.overrun_policy;
  c.overrun_limit = s.overrun_limit;
  c.watchdog_s = s.watchdog_s;
  c.record_truth = s.log_truth;
  return c;
}

hal::SimDaqConfig sim_daq_config(const scenario::Scenario& s) {
  hal::SimDaqConfig c;
  c.plant = s.plant;
  c.reduced = s.reduced;
  c.sequence = s.sequence;
  c.samples_per_set = s.samples_per_set;
  c.set_boundary_glitch = s.set_boundary_glitch;
  c.glitch_deg = s.glitch_deg;
  // Paced by the clock, the plant computes ahead on its own thread (the same run: hal/sim_daq.hpp); on the
  // virtual clock it steps in the loop's thread, which keeps campaigns to one thread per run.
  c.run_ahead = s.clock == scenario::ClockMode::realtime;
  return c;
}

hal::Attributes log_attributes(const scenario::Scenario& s, const std::string& backend) {
  hal::Attributes a;
  a.add("stc_version", std::string(stc::kVersion));
  a.add("git_revision", std::string(stc::kGitRevision));
  a.add("scenario", s.text);
  a.add("scenario_file", s.file);
  a.add("scenario_name", s.name);
  a.add("family", s.family);
  a.add("seed", static_cast<double>(s.seed));
  a.add("sample_rate_hz", s.sample_rate_hz);
  a.add("samples_per_set", static_cast<double>(s.samples_per_set));
  a.add("duration_s", s.duration_s);
  a.add("p0_psia", s.plant.op.p0_psia);
  a.add("t0_R", s.plant.op.t0_R);
  a.add("solver", s.solver);
  a.add("plant_model", s.plant_model);
  a.add("calibration", s.calibration);
  a.add("backend", backend);
  a.add("controller", std::string(scenario::to_string(s.controller)));
  a.add("measurement", s.measurement);
  a.add("safe_angle_deg", s.safe_angle_deg);
  // Where the loop closes: the first sample `stc summary` scores, as a campaign does.
  a.add("loop_closes_s", static_cast<double>(MetricsSink::loop_closes_k(s)) / s.sample_rate_hz);
  return a;
}

namespace {

/// Forwards rows to the log and keeps what the report needs.
class Tee final : public hal::TickSink {
 public:
  Tee(hal::RunLog& log, hal::TickSink* observer) : log_(log), observer_(observer) {}
  void append(const hal::TickRecord& r) noexcept override {
    log_.append(r);
    if (observer_) observer_->append(r);
    if (r.truth) last_x_ = r.truth->x_le_in;
  }
  double last_x() const { return last_x_; }

 private:
  hal::RunLog& log_;
  hal::TickSink* observer_;
  double last_x_ = 0.0;
};

class Progress {
 public:
  explicit Progress(bool on) : on_(on), t0_(std::chrono::steady_clock::now()) {}
  void operator()(std::uint64_t done, std::uint64_t total) {
    if (!on_ || total == 0) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (wall < 2.0) return;  // only runs longer than two seconds of wall time
    const int width = 30, filled = static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total));
    std::fprintf(stderr, "\r[%-*s] %3d%%  %.1f s wall", width, std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total)), wall);
    std::fflush(stderr);
    shown_ = true;
  }
  ~Progress() {
    if (shown_) std::fputs("\n", stderr);
  }

 private:
  bool on_, shown_ = false;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

RunResult run_with(const scenario::Scenario& s, hal::Daq& daq, hal::Clock& clock, const RunOptions& o) {
  auto controller = make_controller(s);
  hal::LoopConfig lc = loop_config(s);
  RunResult res;
  res.log_path = o.log_path.empty() ? s.log_path : o.log_path;
  const std::filesystem::path parent = std::filesystem::path(res.log_path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  hal::RunLogConfig rc;
  rc.path = res.log_path;
  rc.truth = s.log_truth && daq.has_truth();
  rc.chunk_rows = static_cast<std::size_t>(s.sample_rate_hz / 4.0);  // a flush every 0.25 s of samples
  rc.attributes = log_attributes(s, std::string(daq.name()));
  for (const auto& kv : o.extra.text) rc.attributes.add(kv.first, kv.second);
  for (const auto& kv : o.extra.number) rc.attributes.add(kv.first, kv.second);
  hal::keep_freed_memory();
  hal::RunLog log(rc);
  Tee tee(log, o.observer);
  Progress bar(o.progress);
  lc.progress = [&bar](std::uint64_t d, std::uint64_t t) { bar(d, t); };
  std::unique_ptr<hal::StopSignals> sig;
  if (o.signals) {
    sig = std::make_unique<hal::StopSignals>();
    lc.stop_signal = &sig->flag();
  }
  res.summary = hal::run_loop(daq, *controller, clock, lc, &tee);
  if (o.on_stop) o.on_stop(res.summary);
  sig.reset();
  const auto& st = res.summary.stats;
  hal::Attributes fin;
  fin.add("samples", static_cast<double>(res.summary.samples));
  fin.add("stop_reason", std::string(hal::to_string(res.summary.reason)));
  fin.add("stop_message", res.summary.message);
  fin.add("safe_state_confirmed", res.summary.safe_confirmed ? 1.0 : 0.0);
  fin.add("stop_signal", static_cast<double>(res.summary.signal));
  fin.add("exit_code", static_cast<double>(res.summary.exit_code()));
  fin.add("final_command_deg", res.summary.final_command.phi_cmd_deg);
  fin.add("overrun_policy", std::string(hal::to_string(s.overrun_policy)));
  fin.add("overruns", static_cast<double>(st.overruns));
  fin.add("skipped_sets", static_cast<double>(st.skipped_sets));
  fin.add("late_wakes", static_cast<double>(st.late_wakes));
  fin.add("io_errors", static_cast<double>(st.io_errors));
  fin.add("sets", static_cast<double>(st.sets));
  fin.add("clock", std::string(clock.is_virtual() ? "virtual" : "realtime"));
  if (st.sets) {
    fin.add("wake_latency_max_s", st.wake_latency_s.max);
    fin.add("wake_latency_mean_s", st.wake_latency_s.mean());
    fin.add("exec_max_s", st.exec_s.max);
    fin.add("exec_mean_s", st.exec_s.mean());
  }
  log.finish(fin);
  res.rows = log.rows();
  res.x_le_last_in = tee.last_x();
  return res;
}

std::string stop_line(const RunResult& r) {
  const hal::RunSummary& s = r.summary;
  std::string why = hal::to_string(s.reason);
  if (s.signal) why += s.signal == SIGINT ? " SIGINT" : s.signal == SIGTERM ? " SIGTERM" : "";
  else if (!s.message.empty()) why += ": " + s.message;
  char cmd[32];
  std::snprintf(cmd, sizeof cmd, "%g", s.final_command.phi_cmd_deg);
  return "stopped (" + why + ") after " + std::to_string(s.samples) + " samples; ramp commanded to " + cmd +
         " deg" + (s.safe_confirmed ? "" : " but NOT confirmed by the device: check the ramp") +
         "; log finalised: " + r.log_path;
}

RunResult run_sim(const scenario::Scenario& s, const RunOptions& o) {
  hal::SimDaq daq(sim_daq_config(s));
  if (s.clock == scenario::ClockMode::realtime) {
    hal::MonotonicClock clock;
    return run_with(s, daq, clock, o);
  }
  hal::VirtualClock clock;
  return run_with(s, daq, clock, o);
}

}  // namespace stc::runner
