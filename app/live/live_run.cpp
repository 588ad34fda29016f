// run_with_live (app/live/live_run.hpp): the observer that feeds the live view, the stream's info and end events.
#include "app/live/live_run.hpp"

#include <chrono>
#include <iostream>
#include <thread>
#include <vector>

#include "app/live/live_server.hpp"
#include "controller/measure/sample.hpp"
#include "hal/live_feed.hpp"
#include "runner/run_metrics_sink.hpp"

namespace stc::app {
namespace {

/// Feeds every row to the live view and to the metrics it shows when the run ends.
class LiveObserver final : public hal::TickSink {
 public:
  explicit LiveObserver(const scenario::Scenario& s) : feed(s.sample_rate_hz), metrics(s.samples()) {}
  void append(const hal::TickRecord& r) noexcept override {
    feed.append(r);
    metrics.append(r);
  }
  hal::LiveFeed feed;
  runner::MetricsSink metrics;
};

}  // namespace

LiveRunInfo live_run_info(const scenario::Scenario& s) {
  LiveRunInfo i;
  i.name = s.name;
  i.family = s.family;
  i.controller = scenario::to_string(s.controller);
  i.sample_rate_hz = s.sample_rate_hz;
  i.duration_s = s.duration_s;
  i.loop_closes_s = static_cast<double>(runner::MetricsSink::loop_closes_k(s)) / s.sample_rate_hz;
  i.safe_angle_deg = s.safe_angle_deg;
  return i;
}

Report live_info(const LiveRunInfo& i) {
  Report r;
  r.add("name", i.name);
  r.add("family", i.family);
  r.add("sample_rate_hz", i.sample_rate_hz);
  r.add("duration_s", i.duration_s);
  r.add("controller", i.controller);
  r.add("loop_closes_s", i.loop_closes_s);
  r.add("safe_angle_deg", i.safe_angle_deg);
  r.add_numbers("stations_in", std::vector<double>(control::kRigStationX_in.begin(), control::kRigStationX_in.end()));
  if (i.view) r.add("view", true);
  return r;
}

Report live_stopped(const LiveStop& stop) {
  Report r;
  r.add("stop_reason", stop.reason);
  if (!stop.message.empty()) r.add("stop_message", stop.message);
  r.add("final_command_deg", stop.final_command_deg);
  r.add("safe_state_confirmed", stop.safe_confirmed);
  r.add("exit_code", stop.exit_code);
  return r;
}

runner::RunResult run_with_live(const scenario::Scenario& s, runner::RunOptions o, const std::string* address,
                                double hold_s, const std::function<runner::RunResult(const runner::RunOptions&)>& run,
                                const std::function<Report(const runner::RunResult&)>& report) {
  if (!address) return run(o);
  LiveObserver obs(s);
  LiveServer server(parse_live_address(*address), obs.feed, live_info(live_run_info(s)));
  std::cerr << "live view: " << server.url() << std::endl;
  o.observer = &obs;
  o.on_stop = [&server, &obs, outer = o.on_stop](const hal::RunSummary& sum) {
    if (outer) outer(sum);
    obs.feed.flush();  // the loop's thread, the loop done: the last partial 20 ms
    Report r = live_stopped({hal::to_string(sum.reason), sum.message, sum.final_command.phi_cmd_deg,
                             sum.safe_confirmed, static_cast<long long>(sum.exit_code())});
    r.add("samples", static_cast<long long>(sum.samples));
    // When the loop stopped, on this machine's clock: the page's display time is compared with it.
    r.add("t_stop_epoch_ms", std::chrono::duration<double, std::milli>(
                                 std::chrono::system_clock::now().time_since_epoch()).count());
    server.stopped(std::move(r));
  };
  const runner::RunResult res = run(o);
  Report end = report(res);
  end.add("safe_state_confirmed", res.summary.safe_confirmed);
  end.add("live_samples_dropped", static_cast<long long>(obs.feed.dropped()));
  const std::vector<double> m = obs.metrics.metrics(s, res.summary);
  for (std::size_t i = 0; i < m.size(); ++i) end.add_number_or_null(runner::metric_names()[i], m[i]);
  server.finish(std::move(end));
  if (hold_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(hold_s));
  return res;
}

}  // namespace stc::app
