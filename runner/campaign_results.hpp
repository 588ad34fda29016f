#pragma once
// A campaign's results: one row per run, sorted by run index, in one HDF5 file —
//   runs/index [n]             the run indexes
//   runs/table [n × m]         the columns named by the attribute `columns` (comma-separated): seed, the
//                              campaign's dimensions (set.<key>), then the metrics (runner/run_metrics_sink.hpp)
//   summary/table [6 × m]      mean, p5, p50, p95, worst (the largest value) and the count of finite values of
//                              each column, over the finite values (attribute `summary_rows` names the rows)
// and root attributes `campaign` (the campaign file's text: merging refuses files of other campaigns),
// `campaign_file`, `campaign_name`, `campaign_runs` (the campaign's size), `stc_version`, `git_revision`.
// Rows are bit-exact doubles; the file is written whole to a temporary name and renamed, so an interrupted
// campaign leaves the rows it finished (resumable: `stc sweep` skips the indexes present). Each rewrite costs
// O(rows): for campaigns of tens of thousands of runs, shard them (--shard) and merge.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace stc::runner {

struct ResultTable {
  std::string campaign_text, campaign_file, campaign_name;
  std::uint64_t campaign_runs = 0;
  std::vector<std::string> columns;
  std::map<std::uint64_t, std::vector<double>> rows;  ///< index → the columns' values
};

struct ColumnSummary {
  double mean, p5, p50, p95, worst;
  std::size_t finite;
};
const std::vector<std::string>& summary_row_names();
/// Percentiles by linear interpolation between order statistics (numpy's default); NaNs are left out.
std::vector<ColumnSummary> summarize(const ResultTable& t);

void write_results(const std::string& path, const ResultTable& t);
ResultTable read_results(const std::string& path);
/// Rows of several files of the same campaign; the same index twice must carry the same row, bit for bit.
ResultTable merge_results(const std::vector<ResultTable>& parts);
/// The number of rows present in both whose values differ in any bit; `missing` counts the indexes of `a` not in `b`.
std::size_t differing_rows(const ResultTable& a, const ResultTable& b, std::size_t* missing);

}  // namespace stc::runner
