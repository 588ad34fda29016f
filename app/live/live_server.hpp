#pragma once
// The live view's server (`stc run --live`, `stc-rig --live`; docs/cli/live.md): a read-only HTTP server on its
// own threads that serves one page (the operator's front panel) and one Server-Sent Events stream. Nothing it
// receives can change the run: it has no route that takes input, and it reads the loop only through the
// LiveFeed's lock-free ring (hal/live_feed.hpp).
//
// A pump thread drains the ring every 20 ms and decimates the samples to frames, one per 20 ms of run time
// (the last sample of the bin, with the bin's flags OR-ed so that an overrun or an unstart is never lost); each
// client's stream sends the frames it has not seen at most every 20 ms (about 50 updates per second). A client
// that falls more than the kept history behind skips to the oldest kept frame: a slow browser loses frames, the
// run loses nothing.
#include <cstdint>
#include <memory>
#include <string>

#include "app/report.hpp"
#include "hal/live_feed.hpp"

namespace stc::app {

/// Where the server listens: 127.0.0.1 by default (the loop's machine only); "ADDR:PORT", ":PORT" or "PORT";
/// port 0 lets the system choose (the chosen one is in LiveServer::url()).
struct LiveAddress {
  std::string host = "127.0.0.1";
  int port = 8765;
};
/// Parses the --live value; an InputError naming `live` (printed `--live`) when it is not an address and a port 0-65535.
LiveAddress parse_live_address(const std::string& text);

class LiveServer {
 public:
  /// What the server keeps: a running loop's last 60 s (a new client first gets the last 10 s), or a finished
  /// log's every frame, all sent to each client (`stc view`, whose page has a time slider).
  enum class Keep { recent, all };
  /// Binds and starts serving; `run_info` (the scenario's name, rate, station positions, where the loop
  /// closes) is the stream's first event. An InputError naming `live` when the address cannot be bound.
  LiveServer(const LiveAddress& at, hal::LiveFeed& feed, Report run_info, Keep keep = Keep::recent);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  /// http://HOST:PORT/ (the port the system chose when 0 was asked).
  std::string url() const;
  /// The loop has stopped into its safe state: the rest of the feed, then `summary` as a `stopped` event, sent
  /// to every client at once (not at the next 20 ms tick).
  void stopped(Report summary);
  /// The run is over: `summary` (the command's report, the metrics) as the stream's last event, `end`.
  void finish(Report summary);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stc::app
