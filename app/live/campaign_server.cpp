// CampaignServer (app/live/campaign_server.hpp) over cpp-httplib: the kept events, each client's stream sent
// from them by position, and sweep_with_live, which feeds it from the sweep's observers.
#include "app/live/campaign_server.hpp"

#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <thread>

#include "app/live/campaign_page.hpp"
#include "app/live/live_http.hpp"
#include "runner/run_metrics_sink.hpp"

namespace stc::app {

struct CampaignServer::Impl {
  httplib::Server http;
  std::thread http_thread;
  std::string host;
  int port = 0;

  mutable std::mutex m;
  std::condition_variable cv;
  std::vector<std::string> history;  // every event, framed, in order
  bool ended = false, stopping = false;

  void post(std::string framed, bool last) {
    {
      const std::lock_guard<std::mutex> lock(m);
      history.push_back(std::move(framed));
      if (last) ended = true;
    }
    cv.notify_all();
  }

  /// The events from `cursor` on (waits up to 100 ms for one); false once the server stops.
  bool next_chunk(std::size_t& cursor, std::string& chunk, bool& done) {
    std::unique_lock<std::mutex> lock(m);
    cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return stopping || history.size() > cursor; });
    if (stopping) return false;
    for (; cursor < history.size(); ++cursor) chunk += history[cursor];
    done = ended;
    return true;
  }

  void serve_stream(httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    auto cursor = std::make_shared<std::size_t>(0);
    res.set_chunked_content_provider("text/event-stream", [this, cursor](std::size_t, httplib::DataSink& sink) {
      std::string chunk;
      bool done = false;
      if (!next_chunk(*cursor, chunk, done)) return false;
      if (!chunk.empty() && !sink.write(chunk.data(), chunk.size())) return false;  // the client went away
      if (done) sink.done();
      return true;
    });
  }
};

CampaignServer::CampaignServer(const LiveAddress& at) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.host = at.host;
  serve_read_only_page(d.http, kCampaignPage);
  d.http.Get("/stream", [&d](const httplib::Request&, httplib::Response& res) { d.serve_stream(res); });
  d.port = listen_in_background(d.http, at, d.http_thread, "campaign live view");
}

CampaignServer::~CampaignServer() {
  Impl& d = *impl_;
  {
    const std::lock_guard<std::mutex> lock(d.m);
    d.stopping = true;
  }
  d.cv.notify_all();
  d.http.stop();
  if (d.http_thread.joinable()) d.http_thread.join();
}

std::string CampaignServer::url() const { return live_url(impl_->host, impl_->port); }

void CampaignServer::start(const runner::SweepStart& s) {
  Report r;
  r.add("name", s.campaign_name);
  r.add("campaign_runs", static_cast<long long>(s.campaign_runs));
  r.add("total", static_cast<long long>(s.total));
  r.add("skipped", static_cast<long long>(s.skipped));
  // Where the metrics begin among the columns (after seed and the dimensions): the page marks a failed run.
  r.add("metrics_from", static_cast<long long>(s.columns.size() - runner::metric_names().size()));
  r.add_strings("columns", s.columns);
  impl_->post(sse_event("campaign", json_line(r)), false);
  for (const runner::SweepProgress& p : s.present) post_row(p, true);
}

void CampaignServer::row(const runner::SweepProgress& p) { post_row(p, false); }

void CampaignServer::post_row(const runner::SweepProgress& p, bool resumed) {
  Report r;
  if (resumed) r.add("resumed", true);
  r.add("finished", static_cast<long long>(p.finished));
  r.add("total", static_cast<long long>(p.total));
  r.add("index", static_cast<long long>(p.index));
  r.add("label", p.label);
  r.add("wall_s", p.wall_s);
  r.add_numbers("values", p.values ? *p.values : std::vector<double>{});
  impl_->post(sse_event("row", json_line(r)), false);
}

void CampaignServer::finish(const Report& summary) { impl_->post(sse_event("end", json_line(summary)), true); }

std::size_t CampaignServer::events() const {
  const std::lock_guard<std::mutex> lock(impl_->m);
  return impl_->history.size();
}

runner::SweepResult sweep_with_live(runner::SweepOptions o, const std::string* address, double hold_s,
                                    const std::function<runner::SweepResult(const runner::SweepOptions&)>& sweep,
                                    const std::function<Report(const runner::SweepResult&)>& end_report) {
  if (!address) return sweep(o);
  CampaignServer server(parse_live_address(*address));
  std::cerr << "live view: " << server.url() << std::endl;
  o.on_start = [&server, outer = o.on_start](const runner::SweepStart& s) {
    if (outer) outer(s);
    server.start(s);
  };
  o.on_row = [&server, outer = o.on_row](const runner::SweepProgress& p) {
    if (outer) outer(p);
    server.row(p);
  };
  const runner::SweepResult res = sweep(o);
  server.finish(end_report(res));
  if (hold_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(hold_s));
  return res;
}

}  // namespace stc::app
