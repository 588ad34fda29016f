#pragma once
// A campaign run: the runs not yet in the results file (of this shard, or the one --run names) are spread by
// an executor; each row is (seed, the dimensions' values, the metrics) of a run that is a pure function of
// (campaign, index). The results file is rewritten after every finished run (resumable).
#include <cstdint>
#include <string>

#include "runner/campaign.hpp"
#include "runner/campaign_results.hpp"
#include "runner/sweep_executor.hpp"

namespace stc::runner {

struct SweepOptions {
  std::string campaign;         ///< the campaign file
  std::string output;           ///< the results file; "" keeps the table in memory only (stc regress)
  std::uint64_t shard_index = 0, shard_count = 1;
  long long only = -1;          ///< >= 0: this run alone, recomputed; the output then holds that row only
  std::string log;              ///< with `only`: that run's HDF5 run log
  bool quiet = false;           ///< no line per finished run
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
