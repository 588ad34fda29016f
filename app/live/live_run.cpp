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

/// The stream's first event: what the page needs to draw the run.
Report live_info(const scenario::Scenario& s) {
  Report r;
  r.add("name", s.name);
  r.add("family", s.family);
  r.add("sample_rate_hz", s.sample_rate_hz);
  r.add("duration_s", s.duration_s);
  const char* mode = s.controller == scenario::ControllerMode::stack      ? "stack"
                     : s.controller == scenario::ControllerMode::integral ? "integral"
                                                                          : "open_loop";
  r.add("controller", std::string(mode));
  r.add("loop_closes_s", static_cast<double>(runner::MetricsSink::loop_closes_k(s)) / s.sample_rate_hz);
  r.add("safe_angle_deg", s.safe_angle_deg);
  r.add_numbers("stations_in", std::vector<double>(control::kRigStationX_in.begin(), control::kRigStationX_in.end()));
  return r;
}

}  // namespace

runner::RunResult run_with_live(const scenario::Scenario& s, runner::RunOptions o, const std::string* address,
                                double hold_s, const std::function<runner::RunResult(const runner::RunOptions&)>& run,
                                const std::function<Report(const runner::RunResult&)>& report) {
  if (!address) return run(o);
  LiveObserver obs(s);
  LiveServer server(parse_live_address(*address), obs.feed, live_info(s));
  std::cerr << "live view: " << server.url() << std::endl;
  o.observer = &obs;
  o.on_stop = [&server, &obs, outer = o.on_stop](const hal::RunSummary& sum) {
    if (outer) outer(sum);
    obs.feed.flush();  // the loop's thread, the loop done: the last partial 20 ms
    Report r;
    r.add("stop_reason", std::string(hal::to_string(sum.reason)));
    if (!sum.message.empty()) r.add("stop_message", sum.message);
    r.add("final_command_deg", sum.final_command.phi_cmd_deg);
    r.add("safe_state_confirmed", sum.safe_confirmed);
    r.add("exit_code", static_cast<long long>(sum.exit_code()));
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
