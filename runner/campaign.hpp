#pragma once
// A campaign (docs/notes.md "Campaigns"): one base scenario and a rule that turns a run index into a
// scenario, so that every run can be rebuilt alone from (campaign file, index). Three ways to list runs:
//   runs:         an explicit list of scenario files (what `stc regress` uses), each with optional overrides;
//   grid:         the Cartesian product of listed values over scenario keys (dotted paths);
//   monte_carlo:  N draws from distributions over scenario keys (uniform, normal, choice, integer).
// grid and monte_carlo combine: index = g·N + m (grid point g, draw m). Every draw comes from a counter-based
// generator (splitmix64 of the campaign seed, the run index and the key's position), so no run depends on
// another or on the order in which runs are done. The per-run plant seed is derived the same way unless the
// campaign turns it off (per_run_seed: false, the default for `runs:` lists, whose files name their seeds).
// Overrides are applied to the YAML tree of the scenario, which is then validated by parse_scenario: a bad
// override is a located error (the campaign file's line and column, the run and the key) before anything runs.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scenarios/scenario.hpp"

namespace stc::runner {

/// The plant seed of run `index`: 53 bits (a scenario seed is < 2^53).
std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t index) noexcept;

/// One scenario key set for one run. `text` is the YAML scalar written into the tree; `number` is what the
/// results table records (the value itself, or the position in a list of names for a textual choice).
struct Override {
  std::string path;
  std::string text;
  double number = 0.0;
  YAML::Mark mark;  ///< where the campaign states it (for errors)
};

struct RunSpec {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;          ///< the scenario's seed after the overrides
  std::string scenario_file;       ///< the scenario the overrides apply to
  std::vector<Override> set;       ///< in column order (the campaign's dimensions), then the fixed ones
};

/// A per-metric tolerance for `stc regress`: a change is a regression when |now − base| > abs + rel·|base|.
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
};

struct Dimension {
  std::string path;
  enum class Kind { grid, uniform, normal, choice, integer } kind = Kind::grid;
  std::vector<std::string> values;  ///< grid / choice: the scalars as written
  std::vector<double> numbers;      ///< grid / choice: their numbers (parsed, or the position for names)
  double a = 0.0, b = 0.0;          ///< uniform/integer [a, b]; normal mean a, sigma b
  YAML::Mark mark;
};

struct CampaignRun {  ///< an entry of `runs:`
  std::string file;
  std::string label;
  std::vector<Override> set;
};

struct Campaign {
  std::string file, text, name;
  std::uint64_t seed = 1;
  bool per_run_seed = true;
  std::string base;                   ///< resolved path of the base scenario ("" with a runs: list)
  std::vector<Override> overrides;    ///< applied to every run
  std::vector<CampaignRun> runs;      ///< the runs: list (empty for grid / monte_carlo)
  std::vector<Dimension> grid, mc;
  std::size_t mc_runs = 0;
  std::map<std::string, Tolerance> tolerances;  ///< tolerances: overrides of the metric defaults

  std::size_t size() const;                  ///< how many runs
  std::vector<std::string> columns() const;  ///< "seed", then "set.<path>" for each dimension
  std::string label(std::uint64_t index) const;  ///< runs: the file's stem; else "run-<index>"
};

/// The campaign file's keys (`stc schema campaign`).
const scenario::Schema& campaign_schema();
/// Reads and validates a campaign file (YamlError with file:line:column and key path).
Campaign load_campaign(const std::string& file);
Campaign parse_campaign(const std::string& text, const std::string& file);

/// The overrides and seed of run `index` (0 <= index < size()).
RunSpec run_spec(const Campaign& c, std::uint64_t index);
/// The validated scenario of a run: the overrides applied to its YAML tree, then parse_scenario. An error is
/// reported at the campaign's override, naming the run.
scenario::Scenario build_scenario(const Campaign& c, const RunSpec& r);
/// The values of the table's columns for a run (seed, then each dimension's number).
std::vector<double> spec_columns(const Campaign& c, const RunSpec& r);

}  // namespace stc::runner
