// The campaign sweep (runner/sweep.hpp): the coordinator picks up an existing results file of the same campaign and
// this shard's missing indexes and hands them to the executor; a run that throws becomes a row of NaN metrics with
// exit_code 1, and every finished row rewrites the results file.
#include "runner/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <system_error>
#include <limits>

#include "runner/run_metrics_sink.hpp"
#include "core/error.hpp"

namespace stc::runner {

std::vector<std::string> campaign_columns(const Campaign& c) {
  std::vector<std::string> cols = c.columns();
  for (const auto& m : metric_names()) cols.push_back(m);
  return cols;
}

std::vector<double> campaign_row(const Campaign& c, std::uint64_t index, const std::string& log_path) {
  const RunSpec spec = run_spec(c, index);
  std::vector<double> row = spec_columns(c, spec);
  std::vector<double> m;
  // A failure in one run must not stop the others, and nothing may escape the executor's threads.
  auto failed = [&](const char* why) {
    std::fprintf(stderr, "stc sweep: run %llu failed: %s\n", static_cast<unsigned long long>(index), why);
    m.assign(metric_names().size(), std::numeric_limits<double>::quiet_NaN());
    const auto& names = metric_names();
    m[static_cast<std::size_t>(std::find(names.begin(), names.end(), "exit_code") - names.begin())] = 1.0;
  };
  try {
    m = run_metrics(build_scenario(c, spec), log_path);
  } catch (const std::exception& e) {
    failed(e.what());
  } catch (...) {
    failed("an unexpected failure inside a library");
  }
  row.insert(row.end(), m.begin(), m.end());
  return row;
}

SweepResult sweep(const SweepOptions& o, SweepExecutor& ex) {
  const Campaign c = load_campaign(o.campaign);
  SweepResult res;
  ResultTable& t = res.table;
  t.campaign_text = c.text;
  t.campaign_file = o.campaign;
  t.campaign_name = c.name;
  t.campaign_runs = c.size();
  t.columns = campaign_columns(c);
  if (o.only >= 0 && static_cast<std::uint64_t>(o.only) >= c.size())
    throw InputError("run", std::to_string(o.only) + " is out of range; the campaign has " + std::to_string(c.size()) + " runs");
  std::vector<std::uint64_t> pending;
  if (ex.coordinator()) {
    if (std::error_code ec; o.only < 0 && !o.output.empty() && std::filesystem::exists(o.output, ec)) {
      ResultTable prev = read_results(o.output);
      if (prev.campaign_text != t.campaign_text || prev.columns != t.columns)
        throw InputError("output", "'" + o.output + "' holds the results of another campaign (or another version of this one); "
                                   "give another -o or remove it");
      t.rows = std::move(prev.rows);
    }
    for (std::uint64_t i = 0; i < c.size(); ++i) {
      if (o.only >= 0 ? i != static_cast<std::uint64_t>(o.only) : i % o.shard_count != o.shard_index) continue;
      if (t.rows.count(i)) ++res.skipped;
      else pending.push_back(i);
    }
  }
  // The results file is written before any run, so that an unwritable -o (a read-only folder, a full disk)
  // fails at once with nothing run; a later write failure ends the sweep once the runs in flight are done.
  if (ex.coordinator() && !o.output.empty()) write_results(o.output, t);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t finished = 0;
  const std::size_t total = pending.size();
  std::exception_ptr write_failure, observer_failure;
  if (ex.coordinator() && o.on_start) {
    SweepStart start{c.name, t.columns, c.size(), total, res.skipped, {}};
    for (const auto& [i, row] : t.rows)
      if (o.only < 0 && i % o.shard_count == o.shard_index) start.present.push_back({0, total, i, c.label(i), &row, 0.0});
    o.on_start(start);
  }
  ex.run(
      pending,
      [&](std::uint64_t i) { return campaign_row(c, i, o.only >= 0 ? o.log : std::string()); },
      [&](std::uint64_t i, const std::vector<double>& row) {
        t.rows[i] = row;
        ++finished;
        if (!o.output.empty() && !write_failure) try {
            write_results(o.output, t);
          } catch (...) {  // an exception must not cross the executor's threads: kept, rethrown below
            write_failure = std::current_exception();
          }
        if (!o.quiet) {
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::fprintf(stderr, "[%zu/%zu] run %llu (%s) done, %.1f s\n", finished, total,
                       static_cast<unsigned long long>(i), c.label(i).c_str(), wall);
        }
        if (o.on_row && !observer_failure) try {
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            o.on_row({finished, total, i, c.label(i), &t.rows[i], wall});
          } catch (...) {  // as write_failure: kept, rethrown below
            observer_failure = std::current_exception();
          }
      });
  if (write_failure) std::rethrow_exception(write_failure);
  if (observer_failure) std::rethrow_exception(observer_failure);
  res.ran = finished;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.runs_per_s = res.wall_s > 0 ? static_cast<double>(finished) / res.wall_s : 0.0;
  return res;
}

}  // namespace stc::runner
