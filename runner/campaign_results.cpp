// A campaign's results file (runner/campaign_results.hpp holds the layout): the summary rows over each column's finite
// values (percentiles interpolated linearly), the file written as PATH.partial and renamed, and merges and comparisons
// that require bit-identical rows.
#include "runner/campaign_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "hal/h5_reader.hpp"
#include "hal/h5_writer.hpp"
#include "stc_version.hpp"

namespace stc::runner {

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');) out.push_back(x);
  return out;
}
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

const std::vector<std::string>& summary_row_names() {
  static const std::vector<std::string> n = {"mean", "p5", "p50", "p95", "worst", "finite"};
  return n;
}

std::vector<ColumnSummary> summarize(const ResultTable& t) {
  std::vector<ColumnSummary> out;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    std::vector<double> v;
    for (const auto& [i, row] : t.rows)
      if (std::isfinite(row[c])) v.push_back(row[c]);
    std::sort(v.begin(), v.end());
    double sum = 0.0;
    for (double x : v) sum += x;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.push_back({v.empty() ? nan : sum / static_cast<double>(v.size()), percentile(v, 0.05), percentile(v, 0.5),
                   percentile(v, 0.95), v.empty() ? nan : v.back(), v.size()});
  }
  return out;
}

void write_results(const std::string& path, const ResultTable& t) {
  const std::string tmp = path + ".partial";
  // Whole or not at all: a failed write (a full disk, a read-only folder) leaves neither a partial file nor a
  // damaged results file, whose runs a resumed sweep would otherwise trust.
  struct RemoveUnlessDone {
    const std::string& file;
    bool done = false;
    ~RemoveUnlessDone() {
      std::error_code ec;
      if (!done) std::filesystem::remove(file, ec);
    }
  } cleanup{tmp};
  {
    hal::H5Writer w(tmp);
    std::vector<double> index, table;
    for (const auto& [i, row] : t.rows) {
      index.push_back(static_cast<double>(i));
      table.insert(table.end(), row.begin(), row.end());
    }
    if (!index.empty()) {  // an empty table (a shard with no runs left) keeps only its attributes
      w.write("runs/index", index);
      w.write("runs/table", table, t.columns.size());
    }
    std::vector<double> summary;
    const auto s = summarize(t);
    for (std::size_t r = 0; r < summary_row_names().size(); ++r)
      for (const auto& c : s) {
        const double v[] = {c.mean, c.p5, c.p50, c.p95, c.worst, static_cast<double>(c.finite)};
        summary.push_back(v[r]);
      }
    if (!index.empty()) w.write("summary/table", summary, t.columns.size());
    w.attribute("columns", join(t.columns));
    w.attribute("summary_rows", join(summary_row_names()));
    w.attribute("campaign", t.campaign_text);
    w.attribute("campaign_file", t.campaign_file);
    w.attribute("campaign_name", t.campaign_name);
    w.attribute("campaign_runs", static_cast<double>(t.campaign_runs));
    w.attribute("stc_version", std::string(stc::kVersion));
    w.attribute("git_revision", std::string(stc::kGitRevision));
    w.close();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot move '" + tmp + "' to '" + path + "': " + ec.message());
  cleanup.done = true;
}

ResultTable read_results(const std::string& path) {
  hal::H5Reader rd(path);
  ResultTable t;
  if (!rd.has_attribute("campaign") || !rd.has_attribute("columns"))
    throw InputError("results", "'" + path + "' is not a campaign results file");
  t.campaign_text = rd.attribute_string("campaign");
  t.campaign_file = rd.attribute_string("campaign_file");
  t.campaign_name = rd.attribute_string("campaign_name");
  t.campaign_runs = static_cast<std::uint64_t>(rd.attribute_number("campaign_runs"));
  t.columns = split(rd.attribute_string("columns"));
  const auto index = rd.has("runs/index") ? rd.read_vector("runs/index") : std::vector<double>{};
  if (!index.empty()) {
    const hal::H5Table table = rd.read("runs/table");
    for (std::size_t r = 0; r < index.size(); ++r)
      t.rows[static_cast<std::uint64_t>(index[r])] =
          std::vector<double>(table.values.begin() + static_cast<std::ptrdiff_t>(r * table.columns),
                              table.values.begin() + static_cast<std::ptrdiff_t>((r + 1) * table.columns));
  }
  return t;
}

ResultTable merge_results(const std::vector<ResultTable>& parts) {
  if (parts.empty()) throw InputError("results", "nothing to merge");
  ResultTable out = parts.front();
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const ResultTable& t = parts[p];
    if (t.campaign_text != out.campaign_text || t.columns != out.columns)
      throw InputError("results", "file " + std::to_string(p + 1) + " holds another campaign (its campaign text or columns differ)");
    for (const auto& [i, row] : t.rows) {
      auto it = out.rows.find(i);
      if (it == out.rows.end()) out.rows[i] = row;
      else if (!std::equal(row.begin(), row.end(), it->second.begin(), same_bits))
        throw std::runtime_error("run " + std::to_string(i) + " differs between the files being merged");
    }
  }
  return out;
}

std::size_t differing_rows(const ResultTable& a, const ResultTable& b, std::size_t* missing) {
  std::size_t diff = 0, miss = 0;
  for (const auto& [i, row] : a.rows) {
    auto it = b.rows.find(i);
    if (it == b.rows.end()) ++miss;
    else if (row.size() != it->second.size() || !std::equal(row.begin(), row.end(), it->second.begin(), same_bits)) ++diff;
  }
  if (missing) *missing = miss;
  return diff;
}

}  // namespace stc::runner
