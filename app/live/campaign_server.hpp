#pragma once
// The live view of a campaign (`stc sweep --live`; docs/cli/live.md): a read-only HTTP server on its own
// threads with one page (the progress, the results table as rows arrive, the summary at the end) and one
// Server-Sent Events stream — `campaign` (the name, the runs, the columns), a `row` per run already in the
// results file (marked `resumed`) and per finished run, `end` (the summary). Every event is kept: a client that
// connects late first gets all of them so far. Each client is sent from that history by its own position on its
// own connection's thread; a slow client only falls behind, and the sweep never waits for one (appending an
// event takes a lock, never a socket).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/live/live_server.hpp"
#include "app/report.hpp"
#include "runner/sweep.hpp"

namespace stc::app {

class CampaignServer {
 public:
  /// Binds and starts serving (nothing on the stream until start()); an InputError naming `live` when the
  /// address cannot be bound.
  explicit CampaignServer(const LiveAddress& at);
  ~CampaignServer();
  CampaignServer(const CampaignServer&) = delete;
  CampaignServer& operator=(const CampaignServer&) = delete;

  std::string url() const;
  /// The `campaign` event: name, campaign_runs, total (the runs this sweep does), skipped, columns; then a `row`
  /// event with `resumed: true` for each run already in the results file.
  void start(const runner::SweepStart& s);
  /// A `row` event: finished, total, index, label, wall_s, values (null where NaN).
  void row(const runner::SweepProgress& p);
  /// The `end` event, the stream's last; `summary` is what the command reports (the summary per column).
  void finish(const Report& summary);
  /// The events so far (for tests).
  std::size_t events() const;

 private:
  void post_row(const runner::SweepProgress& p, bool resumed);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs `sweep(o)`; with `address` non-null the campaign's live view serves there while it runs and `hold_s`
/// seconds after it, its `end` event being `end_report(result)`.
runner::SweepResult sweep_with_live(runner::SweepOptions o, const std::string* address, double hold_s,
                                    const std::function<runner::SweepResult(const runner::SweepOptions&)>& sweep,
                                    const std::function<Report(const runner::SweepResult&)>& end_report);

}  // namespace stc::app
