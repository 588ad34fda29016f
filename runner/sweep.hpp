#pragma once
// A campaign run: the runs not yet in the results file (of this shard, or the one --run names) are spread by
// an executor; each row is (seed, the dimensions' values, the metrics) of a run that is a pure function of
// (campaign, index). The results file is rewritten after every finished run (resumable).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "runner/campaign.hpp"
#include "runner/campaign_results.hpp"
#include "runner/sweep_executor.hpp"

namespace stc::runner {

/// One finished run, in the order the runs finish.
struct SweepProgress {
  std::size_t finished = 0, total = 0;  ///< finished counts this row
  std::uint64_t index = 0;
  std::string label;                    ///< the campaign's label of the run (Campaign::label)
  const std::vector<double>* values = nullptr;  ///< the row, in SweepStart::columns' order
  double wall_s = 0.0;                  ///< since the first run started
};
/// What an observer of a sweep is told before the first run: the campaign, its columns, the runs to do now.
struct SweepStart {
  std::string campaign_name;
  std::vector<std::string> columns;
  std::uint64_t campaign_runs = 0;  ///< the campaign's size
  std::size_t total = 0;            ///< the runs this sweep does (the rest are present or another shard's)
  std::size_t skipped = 0;          ///< the runs already in the results file
  /// Those runs (this shard's), by index, finished = 0: a resumed campaign's view shows them beside the new ones.
  /// Their values point into the sweep's table, valid during the callback.
  std::vector<SweepProgress> present;
};

struct SweepOptions {
  std::string campaign;         ///< the campaign file
  std::string output;           ///< the results file; "" keeps the table in memory only (stc regress)
  std::uint64_t shard_index = 0, shard_count = 1;
  long long only = -1;          ///< >= 0: this run alone, recomputed; the output then holds that row only
  std::string log;              ///< with `only`: that run's HDF5 run log
  bool quiet = false;           ///< no line per finished run
  /// Observers (the live view): on_start on the coordinator before any run, on_row after each finished row,
  /// one call at a time, where the line per run is printed. An exception they throw is kept and rethrown by
  /// sweep() once the runs in flight are done (it never crosses the executor's threads).
  std::function<void(const SweepStart&)> on_start;
  std::function<void(const SweepProgress&)> on_row;
};

struct SweepResult {
  ResultTable table;
  std::size_t ran = 0, skipped = 0;
  double wall_s = 0.0, runs_per_s = 0.0;
};

/// The row of one run (seed, dimensions, metrics); a failed run has NaN metrics and exit_code 1.
std::vector<double> campaign_row(const Campaign& c, std::uint64_t index, const std::string& log_path = "");
std::vector<std::string> campaign_columns(const Campaign& c);

SweepResult sweep(const SweepOptions& o, SweepExecutor& ex);

}  // namespace stc::runner
