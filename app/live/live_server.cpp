// LiveServer (app/live/live_server.hpp) over cpp-httplib: the page, the event stream, the pump that turns the
// loop's samples into frames.
#include "app/live/live_server.hpp"

#include <httplib.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/live/live_http.hpp"
#include "app/live/live_page.hpp"
#include "core/error.hpp"

namespace stc::app {

LiveAddress parse_live_address(const std::string& text) {
  LiveAddress a;
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  if (!host.empty()) a.host = host;
  std::size_t used = 0;
  long p = -1;
  try {
    p = std::stol(port, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (port.empty() || used != port.size() || p < 0 || p > 65535)
    throw InputError("live", "'" + text + "': expected ADDR:PORT, :PORT or PORT with a port 0-65535 (0: any free one)");
  a.port = static_cast<int>(p);
  return a;
}

namespace {

constexpr double kFrame_s = 0.02;            // one frame per 20 ms of run time
constexpr auto kPumpPeriod = std::chrono::milliseconds(20);
constexpr std::size_t kHistoryFrames = 3000;  // 60 s of run time kept for late or slow clients
constexpr std::size_t kBacklogFrames = 500;   // what a new client gets first: the last 10 s

/// One frame: the bin's last sample, its flags OR-ed over the bin.
std::string frame_json(const hal::LiveSample& s, std::uint32_t loop_flags, std::uint32_t cmd_flags,
                       std::uint32_t stack_flags, bool unstarted, long long overruns) {
  Report r;
  r.add("k", static_cast<long long>(s.k));
  r.add("t", s.t_s);
  r.add_number_or_null("x", s.x_meas_in);
  r.add_number_or_null("xd", s.x_des_in);
  r.add_number_or_null("xt", s.x_truth_in);
  r.add_number_or_null("pc", s.phi_cmd_deg);
  r.add_number_or_null("pm", s.phi_meas_deg);
  r.add_numbers("p", std::vector<double>(s.p_psia.begin(), s.p_psia.end()));
  r.add("lf", static_cast<long long>(loop_flags));
  r.add("cf", static_cast<long long>(cmd_flags));
  r.add("sf", static_cast<long long>(stack_flags));
  r.add("u", unstarted);
  r.add("ov", overruns);
  return json_line(r);
}

}  // namespace

struct LiveServer::Impl {
  hal::LiveFeed& feed;
  std::string info;
  std::size_t history_frames = kHistoryFrames, backlog_frames = kBacklogFrames;
  httplib::Server http;
  int port = 0;
  std::string host;

  std::mutex m;
  std::condition_variable cv;
  /// What the stream sends, in order: frames ("" name, batched into `frames` events) and the run's own events
  /// (`stopped`, `end`). entries[i] has sequence number first_seq + i.
  struct Entry {
    const char* name;
    std::string json;
  };
  std::deque<Entry> frames;
  std::deque<Entry> pending;  // events given by the run, sent after the frames drained before them
  std::uint64_t first_seq = 0;
  bool finishing = false, ended = false, stopping = false;

  // The pump's bin (its thread only).
  bool have = false;
  long long bin = 0;
  hal::LiveSample last;
  std::uint32_t lf = 0, cf = 0, sf = 0;
  bool unstarted = false;
  long long overruns = 0;

  std::thread http_thread, pump_thread;

  Impl(hal::LiveFeed& f, std::string i) : feed(f), info(std::move(i)) {}

  std::uint64_t next_seq() const { return first_seq + frames.size(); }

  void emit_bin(std::deque<Entry>& out) {
    if (!have) return;
    out.push_back({"", frame_json(last, lf, cf, sf, unstarted, overruns)});
    overruns = 0;
    lf = cf = sf = 0;
    unstarted = false;
    have = false;
  }

  /// Drains the ring into frames; with `flush` the partial bin too.
  void drain(bool flush) {
    std::deque<Entry> made;
    hal::LiveSample s;
    while (feed.pop(s)) {
      const auto b = static_cast<long long>(std::floor(s.t_s / kFrame_s));
      if (have && b != bin) emit_bin(made);
      bin = b;
      last = s;
      lf |= s.loop_flags;
      cf |= s.cmd_flags;
      sf |= s.stack_flags;
      unstarted = unstarted || s.unstarted;
      overruns += s.overruns;
      have = true;
    }
    if (flush) emit_bin(made);
    const std::lock_guard<std::mutex> lock(m);
    for (auto& f : made) frames.push_back(std::move(f));
    if (flush) {
      for (auto& e : pending) frames.push_back(std::move(e));
      pending.clear();
      // Decided here, under the lock that post() holds: `end` is among the entries just moved exactly when
      // finishing is set (deciding it before the drain missed an `end` posted during it, and never ended).
      if (finishing) ended = true;
    }
    while (frames.size() > history_frames) {
      frames.pop_front();
      ++first_seq;
    }
  }

  void pump() {
    std::unique_lock<std::mutex> lock(m);
    while (!stopping && !ended) {
      // A run's event (stopped, end) wakes the pump at once: the page must show the safe state within 200 ms.
      cv.wait_for(lock, kPumpPeriod, [this] { return stopping || !pending.empty(); });
      const bool flush = !pending.empty();
      lock.unlock();
      drain(flush);
      lock.lock();
      cv.notify_all();
    }
  }

  void post(const char* name, std::string json, bool final_event) {
    const std::lock_guard<std::mutex> lock(m);
    pending.push_back({name, std::move(json)});
    if (final_event) finishing = true;
    cv.notify_all();
  }

  /// The next chunk of a client's stream (waits up to 100 ms for frames); false when the stream is over.
  bool next_chunk(std::uint64_t& cursor, std::string& chunk, bool& done) {
    std::unique_lock<std::mutex> lock(m);
    cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return stopping || ended || next_seq() > cursor; });
    if (stopping) return false;
    if (cursor < first_seq) cursor = first_seq;  // this client fell behind the kept history: skip ahead
    std::string batch;
    for (; cursor < next_seq(); ++cursor) {
      const Entry& e = frames[cursor - first_seq];
      if (*e.name == '\0') {
        batch += (batch.empty() ? "[" : ",") + e.json;
        continue;
      }
      if (!batch.empty()) chunk += sse_event("frames", batch + "]");
      batch.clear();
      chunk += sse_event(e.name, e.json);
    }
    if (!batch.empty()) chunk += sse_event("frames", batch + "]");
    done = ended && cursor == next_seq();
    return true;
  }

  void serve_stream(httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    std::uint64_t start;
    {
      const std::lock_guard<std::mutex> lock(m);
      start = next_seq() > backlog_frames ? std::max(first_seq, next_seq() - backlog_frames) : first_seq;
    }
    auto cursor = std::make_shared<std::uint64_t>(start);
    auto sent_info = std::make_shared<bool>(false);
    res.set_chunked_content_provider("text/event-stream", [this, cursor, sent_info](std::size_t, httplib::DataSink& sink) {
      std::string chunk;
      if (!*sent_info) {
        chunk = sse_event("info", info);
        *sent_info = true;
      }
      bool done = false;
      if (!next_chunk(*cursor, chunk, done)) return false;
      if (!chunk.empty() && !sink.write(chunk.data(), chunk.size())) return false;  // the client went away
      if (done) sink.done();
      return true;
    });
  }
};

LiveServer::LiveServer(const LiveAddress& at, hal::LiveFeed& feed, Report run_info, Keep keep)
    : impl_(std::make_unique<Impl>(feed, json_line(run_info))) {
  Impl& d = *impl_;
  if (keep == Keep::all) d.history_frames = d.backlog_frames = static_cast<std::size_t>(-1);
  d.host = at.host;
  serve_read_only_page(d.http, kLivePage);
  d.http.Get("/stream", [&d](const httplib::Request&, httplib::Response& res) { d.serve_stream(res); });
  d.port = listen_in_background(d.http, at, d.http_thread, "live view");
  d.pump_thread = std::thread([&d] { d.pump(); });
}

LiveServer::~LiveServer() {
  Impl& d = *impl_;
  {
    const std::lock_guard<std::mutex> lock(d.m);
    d.stopping = true;
  }
  d.cv.notify_all();
  d.http.stop();
  if (d.pump_thread.joinable()) d.pump_thread.join();
  if (d.http_thread.joinable()) d.http_thread.join();
}

std::string LiveServer::url() const { return live_url(impl_->host, impl_->port); }

void LiveServer::stopped(Report summary) { impl_->post("stopped", json_line(summary), false); }

void LiveServer::finish(Report summary) {
  Impl& d = *impl_;
  d.post("end", json_line(summary), true);
  // The pump sends the feed's rest and the end at once; wait for it (bounded: the run is over anyway).
  std::unique_lock<std::mutex> lock(d.m);
  d.cv.wait_for(lock, std::chrono::seconds(2), [&d] { return d.ended || d.stopping; });
}

}  // namespace stc::app
