// `stc regress CAMPAIGN.yaml --baseline BASELINE.json [--update] [-j N] [--json]`: runs a campaign
// (normally a `runs:` list of short scenarios) and compares each run's metrics with the baseline; a metric has
// moved when |now − baseline| > abs + rel·|baseline| (per-metric defaults below, overridden by the campaign's
// `tolerances:`). NaN (a step that never settles, no set point) equals only NaN. Exit 1 on any moved metric or
// a run missing from either side, with the table of what moved; --update writes the baseline instead.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/arg_checks.hpp"
#include "app/commands.hpp"
#include "app/report.hpp"
#include "runner/run_scenario.hpp"
#include "runner/sweep.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::app {

using namespace stc::runner;  // the run pipeline and campaigns this command calls
namespace {

/// The compared metrics and their default tolerances. The runs are deterministic (bit for bit on one build),
/// so the tolerances only absorb what another compiler or libm may move; a 20 % gain change moves far more.
const std::vector<std::pair<std::string, Tolerance>>& compared() {
  static const std::vector<std::pair<std::string, Tolerance>> m = {
      {"e_rms_truth_in", {0.005, 0.02}}, {"e_rms_meas_in", {0.005, 0.02}}, {"overshoot_max_pct", {0.5, 0.05}},
      {"settling_max_s", {0.02, 0.05}},  {"steady_error_in", {0.01, 0.05}}, {"unstarts", {0.0, 0.0}},
      {"overruns", {0.0, 0.0}}};
  return m;
}

std::string cell(double v) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", v);
  return b;
}

struct BaselineRun {
  std::string label;
  std::map<std::string, double> metrics;
};

/// The committed baseline (JSON, read as YAML by the one located reader): each run's index, label and the compared
/// metrics, `null` for a metric that was not finite. A bad value is a located error, never yaml-cpp's own.
std::map<std::uint64_t, BaselineRun> read_baseline(const std::string& file) {
  if (std::error_code ec; !std::filesystem::exists(file, ec))
    throw InputError("baseline", "no such file '" + file + "' (write it with --update)");
  const scenario::YamlNode root = scenario::YamlNode::load_file(file, nullptr, "baseline");
  std::map<std::uint64_t, BaselineRun> out;
  for (const scenario::YamlNode& r : root.maps("runs", "maps, one per run")) {
    BaselineRun b;
    b.label = r.text("label", "");
    for (const auto& [name, tol] : compared())
      b.metrics[name] = r.has(name) ? r.number(name) : std::numeric_limits<double>::quiet_NaN();
    const long long index = r.integer("index");
    if (index < 0) r.fail("index", "expected a run index >= 0");
    if (!out.emplace(static_cast<std::uint64_t>(index), b).second) r.fail("index", "run " + std::to_string(index) + " appears twice");
  }
  return out;
}

void write_baseline(const std::string& file, const Campaign& c, const ResultTable& t) {
  std::vector<Report> runs;
  for (const auto& [i, row] : t.rows) {
    Report r;
    r.add("index", static_cast<long long>(i));
    r.add("label", c.label(i));
    for (const auto& [name, tol] : compared())
      for (std::size_t k = 0; k < t.columns.size(); ++k)
        if (t.columns[k] == name) r.add_number_or_null(name, row[k]);
    runs.push_back(std::move(r));
  }
  Report baseline;
  baseline.add("campaign", c.name);
  baseline.add_list("runs", std::move(runs));
  AtomicFile out(file);
  baseline.print_json_lines(out.stream());  // a run per line: a baseline's update reads as a diff
  out.commit();
}

/// One comparison of a run's metric with its baseline value.
struct Line {
  std::string run, metric;
  double base, now, tol;
  bool pass;
};

/// Every compared metric of every run against the baseline; runs missing on either side fail.
std::vector<Line> compare(const Campaign& c, const SweepResult& r, const std::map<std::uint64_t, BaselineRun>& base) {
  std::vector<Line> lines;
  auto column = [&](const std::string& n) {
    for (std::size_t k = 0; k < r.table.columns.size(); ++k)
      if (r.table.columns[k] == n) return k;
    throw std::logic_error("no column " + n);
  };
  for (const auto& [i, row] : r.table.rows) {
    const std::string label = c.label(i);
    auto b = base.find(i);
    if (b == base.end() || b->second.label != label) {
      lines.push_back({label, "(run not in the baseline)", NAN, NAN, NAN, false});
      continue;
    }
    for (const auto& [name, def] : compared()) {
      const Tolerance tol = c.tolerances.count(name) ? c.tolerances.at(name) : def;
      const double was = b->second.metrics.at(name), now = row[column(name)];
      const double allowed = tol.abs + tol.rel * std::fabs(was);
      const bool pass = (std::isnan(was) && std::isnan(now)) ||
                        (std::isfinite(was) && std::isfinite(now) && std::fabs(now - was) <= allowed);
      lines.push_back({label, name, was, now, allowed, pass});
    }
  }
  for (const auto& [i, b] : base)
    if (!r.table.rows.count(i)) lines.push_back({b.label, "(run no longer in the campaign)", NAN, NAN, NAN, false});
  return lines;
}

void print_json(const Campaign& c, const SweepResult& r, const std::vector<Line>& lines, std::size_t failures) {
  Report rep;
  rep.add("campaign", c.name);
  rep.add("runs", static_cast<long long>(r.table.rows.size()));
  rep.add("failures", static_cast<long long>(failures));
  rep.add("passed", failures == 0);
  std::vector<Report> moved;
  for (const auto& l : lines)
    if (!l.pass) {
      Report m;
      m.add("run", l.run);
      m.add("metric", l.metric);
      m.add_number_or_null("baseline", l.base);
      m.add_number_or_null("now", l.now);
      m.add_number_or_null("tolerance", l.tol);
      moved.push_back(std::move(m));
    }
  rep.add_list("moved", std::move(moved));
  rep.print(std::cout, true);
}

void print_text(const SweepResult& r, const std::vector<Line>& lines, std::size_t failures) {
  std::printf("%-24s %-20s %12s %12s %12s %12s  %s\n", "run", "metric", "baseline", "now", "delta", "tolerance", "status");
  for (const auto& l : lines)
    std::printf("%-24s %-20s %12s %12s %12s %12s  %s\n", l.run.c_str(), l.metric.c_str(), cell(l.base).c_str(),
                cell(l.now).c_str(), cell(l.now - l.base).c_str(), cell(l.tol).c_str(), l.pass ? "PASS" : "FAIL");
  std::string moved;
  for (const auto& l : lines)
    if (!l.pass) moved += (moved.empty() ? "" : ", ") + l.run + ":" + l.metric;
  if (!moved.empty()) std::printf("moved: %s\n", moved.c_str());
  std::printf("%s: %zu of %zu comparisons moved (%zu runs, %.1f s)\n", failures ? "REGRESSION" : "PASS", failures,
              lines.size(), r.table.rows.size(), r.wall_s);
}

void add_regress(CLI::App& app) {
  auto* cmd = app.add_subcommand("regress", "run a campaign of scenarios and compare its metrics with a baseline "
                                            "(exit 1 on a regression, with the table of what moved)");
  auto file = std::make_shared<std::string>();
  auto baseline = std::make_shared<std::string>();
  auto update = std::make_shared<bool>(false);
  auto threads = std::make_shared<int>(1);
  auto json = std::make_shared<bool>(false);
  cmd->add_option("campaign", *file, "the campaign (validation/regress/campaign.yaml)")->required();
  cmd->add_option("--baseline", *baseline, "the baseline metrics (JSON)")->required();
  cmd->add_flag("--update", *update, "write the baseline from this run instead of comparing");
  cmd->add_option("-j,--threads", *threads, "OpenMP threads over runs (1 to 256)")->check(integer_in(1, 256));
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([=] {
    const Campaign c = load_campaign(*file);
    // The baseline is read before any run: a bad one is refused with nothing run.
    const std::map<std::uint64_t, BaselineRun> base = *update ? std::map<std::uint64_t, BaselineRun>{} : read_baseline(*baseline);
    SweepOptions so;
    so.campaign = *file;
    so.quiet = true;
    ThreadExecutor ex(*threads);
    const SweepResult r = sweep(so, ex);
    if (*update) {
      write_baseline(*baseline, c, r.table);
      std::printf("baseline written: %s (%zu runs)\n", baseline->c_str(), r.table.rows.size());
      return;
    }
    const std::vector<Line> lines = compare(c, r, base);
    std::size_t failures = 0;
    for (const auto& l : lines) failures += l.pass ? 0 : 1;
    if (*json)
      print_json(c, r, lines, failures);
    else
      print_text(r, lines, failures);
    if (failures) throw ExitWith{1};
  });
}

}  // namespace

void add_regress_commands(CLI::App& app) { add_regress(app); }

}  // namespace stc::app
