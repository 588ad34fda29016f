#include "app/campaign.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/format.hpp"
#include "scenarios/yaml_input.hpp"
#include "sim/forcing/seed.hpp"

namespace stc::app {

using scenario::YamlError;
using sim::splitmix64;
using sim::unit_open_interval;

namespace {

/// The draw of stream `stream` of run `index`: independent of every other run and of the order of runs.
std::uint64_t draw(std::uint64_t campaign_seed, std::uint64_t index, std::uint64_t stream) noexcept {
  return splitmix64(splitmix64(splitmix64(campaign_seed) ^ index) ^ (stream * 0xd1b54a32d192ed03ULL));
}

std::string fmt17(double v) { return format_g(v, 17); }

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

std::filesystem::path beside(const std::string& file, const std::string& rel) {
  std::filesystem::path p = rel;
  if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
  return p.lexically_normal();
}

[[noreturn]] void fail(const std::string& file, const YAML::Node& n, const std::string& path, const std::string& what) {
  throw YamlError(file, n.Mark(), path, what);
}


std::string scalar(const std::string& file, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) fail(file, n, path, "expected a scalar (a number, a name or true/false)");
  return n.Scalar();
}

double number(const std::string& file, const YAML::Node& n, const std::string& path) {
  double v = 0.0;
  if (!n.IsScalar() || !parse_number(n.Scalar(), v)) fail(file, n, path, "expected a finite number");
  return v;
}

/// `overrides:` — a map of dotted scenario paths to scalars.
std::vector<Override> read_overrides(const std::string& file, const YAML::Node& m, const std::string& path) {
  if (!m.IsMap()) fail(file, m, path, "expected a map of scenario keys (dotted paths) to values");
  std::vector<Override> out;
  for (const auto& kv : m) {
    Override o;
    o.path = kv.first.as<std::string>();
    o.text = scalar(file, kv.second, path + "." + o.path);
    if (!parse_number(o.text, o.number)) o.number = 0.0;
    o.mark = kv.second.Mark();
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<Dimension> read_grid(const std::string& file, const YAML::Node& m) {
  if (!m.IsMap()) fail(file, m, "grid", "expected a map of scenario keys (dotted paths) to lists of values");
  std::vector<Dimension> out;
  for (const auto& kv : m) {
    Dimension d;
    d.path = kv.first.as<std::string>();
    d.mark = kv.second.Mark();
    const std::string p = "grid." + d.path;
    if (!kv.second.IsSequence() || kv.second.size() == 0) fail(file, kv.second, p, "expected a non-empty list of values");
    bool all_numbers = true;
    for (std::size_t i = 0; i < kv.second.size(); ++i) {
      d.values.push_back(scalar(file, kv.second[i], p + "[" + std::to_string(i) + "]"));
      double v = 0.0;
      all_numbers = all_numbers && parse_number(d.values.back(), v);
      d.numbers.push_back(v);
    }
    if (!all_numbers)  // names (a controller variant, a method): the table records the position in the list
      for (std::size_t i = 0; i < d.numbers.size(); ++i) d.numbers[i] = static_cast<double>(i);
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<Dimension> read_dispersions(const std::string& file, const YAML::Node& m) {
  const std::string base = "monte_carlo.dispersions";
  if (!m.IsMap()) fail(file, m, base, "expected a map of scenario keys to distributions");
  std::vector<Dimension> out;
  for (const auto& kv : m) {
    Dimension d;
    d.path = kv.first.as<std::string>();
    d.mark = kv.second.Mark();
    const std::string p = base + "." + d.path;
    const YAML::Node& spec = kv.second;
    if (!spec.IsMap() || spec.size() != 1)
      fail(file, spec, p, "expected one distribution: {uniform: [lo, hi]}, {normal: [mean, sigma]}, {integer: [lo, hi]} or {choice: [...]}");
    const std::string kind = spec.begin()->first.as<std::string>();
    const YAML::Node args = spec.begin()->second;
    const std::string pk = p + "." + kind;
    if (kind == "choice") {
      d.kind = Dimension::Kind::choice;
      if (!args.IsSequence() || args.size() == 0) fail(file, args, pk, "expected a non-empty list of values");
      bool all_numbers = true;
      for (std::size_t i = 0; i < args.size(); ++i) {
        d.values.push_back(scalar(file, args[i], pk + "[" + std::to_string(i) + "]"));
        double v = 0.0;
        all_numbers = all_numbers && parse_number(d.values.back(), v);
        d.numbers.push_back(v);
      }
      if (!all_numbers)
        for (std::size_t i = 0; i < d.numbers.size(); ++i) d.numbers[i] = static_cast<double>(i);
    } else if (kind == "uniform" || kind == "normal" || kind == "integer") {
      if (!args.IsSequence() || args.size() != 2) fail(file, args, pk, "expected two numbers");
      d.a = number(file, args[0], pk + "[0]");
      d.b = number(file, args[1], pk + "[1]");
      d.kind = kind == "uniform" ? Dimension::Kind::uniform : kind == "normal" ? Dimension::Kind::normal : Dimension::Kind::integer;
      if (d.kind == Dimension::Kind::normal ? !(d.b >= 0.0) : !(d.b >= d.a))
        fail(file, args, pk, d.kind == Dimension::Kind::normal ? "sigma must be >= 0" : "expected lo <= hi");
      if (d.kind == Dimension::Kind::integer && (d.a != std::floor(d.a) || d.b != std::floor(d.b)))
        fail(file, args, pk, "expected two integers");
    } else {
      throw YamlError(file, spec.begin()->first.Mark(), pk, "unknown distribution; expected uniform, normal, integer or choice");
    }
    out.push_back(std::move(d));
  }
  return out;
}

/// A dotted path with list indices ("ramp_program.steps[1][0]") in a YAML tree, created where missing.
YAML::Node locate(YAML::Node root, const std::string& path) {
  YAML::Node n = root;
  std::size_t i = 0;
  while (i < path.size()) {
    std::size_t j = path.find_first_of(".[", i);
    const std::string key = path.substr(i, j == std::string::npos ? std::string::npos : j - i);
    if (!key.empty()) {
      if (n.IsDefined() && !n.IsMap() && !n.IsNull()) throw std::invalid_argument("'" + key + "' is inside a value that is not a map");
      n.reset(n[key]);
    }
    i = j == std::string::npos ? path.size() : j;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw std::invalid_argument("unclosed '['");
      const std::size_t k = std::stoul(path.substr(i + 1, close - i - 1));
      if (!n.IsSequence() || k >= n.size()) throw std::invalid_argument("index " + std::to_string(k) + " is not in the list");
      n.reset(n[k]);
      i = close + 1;
    }
    if (i < path.size() && path[i] == '.') ++i;
  }
  return n;
}

void apply(const Campaign& c, YAML::Node& root, const Override& o, std::uint64_t index) {
  try {
    YAML::Node target = locate(root, o.path);
    target = o.text;
  } catch (const std::exception& e) {
    throw YamlError(c.file, o.mark, o.path, "run " + std::to_string(index) + ": cannot set this key: " + e.what());
  }
}

std::string read_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("campaign", "cannot open '" + file + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t index) noexcept {
  return draw(campaign_seed, index, 0) >> 11;
}

Campaign parse_campaign(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw YamlError(file, e.mark, "", e.msg);
  }
  if (!root.IsMap()) throw YamlError(file, root.Mark(), "", "expected a map (name, base, grid / monte_carlo / runs, ...)");
  scenario::YamlNode(file, root, "").only_keys({"name", "description", "base", "seed", "per_run_seed", "overrides", "grid", "monte_carlo", "runs", "tolerances"});
  Campaign c;
  c.file = file;
  c.text = text;
  c.name = root["name"] ? scalar(file, root["name"], "name") : std::filesystem::path(file).stem().string();
  if (root["seed"]) {
    const double s = number(file, root["seed"], "seed");
    if (s < 0 || s >= 9007199254740992.0 || s != std::floor(s)) fail(file, root["seed"], "seed", "expected an integer, 0 <= seed < 2^53");
    c.seed = static_cast<std::uint64_t>(s);
  }
  if (root["base"]) {
    c.base = beside(file, scalar(file, root["base"], "base")).string();
    if (!std::filesystem::exists(c.base)) fail(file, root["base"], "base", "no such file '" + c.base + "'");
  }
  if (root["overrides"]) c.overrides = read_overrides(file, root["overrides"], "overrides");
  if (root["runs"]) {
    if (root["grid"] || root["monte_carlo"]) fail(file, root["runs"], "runs", "a runs: list excludes grid and monte_carlo");
    const YAML::Node rl = root["runs"];
    if (!rl.IsSequence() || rl.size() == 0) fail(file, rl, "runs", "expected a non-empty list of scenario files");
    for (std::size_t i = 0; i < rl.size(); ++i) {
      const std::string p = "runs[" + std::to_string(i) + "]";
      CampaignRun r;
      YAML::Node fnode = rl[i];
      if (rl[i].IsMap()) {
        scenario::YamlNode(file, rl[i], p).only_keys({"file", "overrides", "label"});
        if (!rl[i]["file"]) fail(file, rl[i], p + ".file", "missing; expected a scenario file");
        // reset(), not `=`: assigning a YAML::Node overwrites the node it refers to (here the list entry itself).
        fnode.reset(rl[i]["file"]);
        if (rl[i]["overrides"]) r.set = read_overrides(file, rl[i]["overrides"], p + ".overrides");
      }
      r.file = beside(file, scalar(file, fnode, p)).string();
      if (!std::filesystem::exists(r.file)) fail(file, fnode, p, "no such file '" + r.file + "'");
      r.label = std::filesystem::path(r.file).stem().string();
      if (rl[i].IsMap() && rl[i]["label"]) r.label = scalar(file, rl[i]["label"], p + ".label");  // one file, two runs
      for (const CampaignRun& o : c.runs)
        if (o.label == r.label) fail(file, rl[i], p, "the label '" + r.label + "' is taken by another run; expected a label: of its own");
      c.runs.push_back(std::move(r));
    }
    c.per_run_seed = false;
  } else {
    if (c.base.empty()) fail(file, root, "base", "missing; expected the base scenario file (or a runs: list)");
    if (root["grid"]) c.grid = read_grid(file, root["grid"]);
    if (root["monte_carlo"]) {
      const YAML::Node m = root["monte_carlo"];
      if (!m.IsMap()) fail(file, m, "monte_carlo", "expected a map {runs: N, dispersions: {...}}");
      scenario::YamlNode(file, m, "monte_carlo").only_keys({"runs", "dispersions"});
      if (!m["runs"]) fail(file, m, "monte_carlo.runs", "missing; expected the number of draws");
      const double n = number(file, m["runs"], "monte_carlo.runs");
      if (n < 1 || n > 1e7 || n != std::floor(n)) fail(file, m["runs"], "monte_carlo.runs", "expected an integer, 1 <= runs <= 1e7");
      c.mc_runs = static_cast<std::size_t>(n);
      if (m["dispersions"]) c.mc = read_dispersions(file, m["dispersions"]);
    }
    if (c.grid.empty() && c.mc_runs == 0) fail(file, root, "grid", "missing; expected grid, monte_carlo or runs");
  }
  if (root["per_run_seed"]) {
    const std::string v = scalar(file, root["per_run_seed"], "per_run_seed");
    if (v != "true" && v != "false") fail(file, root["per_run_seed"], "per_run_seed", "expected true or false");
    c.per_run_seed = v == "true";
  }
  for (const auto* dims : {&c.grid, &c.mc})
    for (const auto& d : *dims)
      if (d.path == "seed") c.per_run_seed = false;  // the campaign disperses the seed itself
  if (root["tolerances"]) {
    const YAML::Node t = root["tolerances"];
    if (!t.IsMap()) fail(file, t, "tolerances", "expected a map of metric names to {abs, rel}");
    for (const auto& kv : t) {
      const std::string k = kv.first.as<std::string>(), p = "tolerances." + k;
      if (!kv.second.IsMap()) fail(file, kv.second, p, "expected {abs: A, rel: R}");
      scenario::YamlNode(file, kv.second, p).only_keys({"abs", "rel"});
      Tolerance tol;
      if (kv.second["abs"]) tol.abs = number(file, kv.second["abs"], p + ".abs");
      if (kv.second["rel"]) tol.rel = number(file, kv.second["rel"], p + ".rel");
      if (tol.abs < 0 || tol.rel < 0) fail(file, kv.second, p, "tolerances are >= 0");
      c.tolerances[k] = tol;
    }
  }
  // Validate every run now, so that a bad override stops the campaign before anything runs.
  for (std::uint64_t i = 0; i < c.size(); ++i) (void)build_scenario(c, run_spec(c, i));
  return c;
}

Campaign load_campaign(const std::string& file) { return parse_campaign(read_file(file), file); }

std::size_t Campaign::size() const {
  if (!runs.empty()) return runs.size();
  std::size_t g = 1;
  for (const auto& d : grid) g *= d.values.size();
  return g * (mc_runs ? mc_runs : 1);
}

std::vector<std::string> Campaign::columns() const {
  std::vector<std::string> out = {"seed"};
  for (const auto& d : grid) out.push_back("set." + d.path);
  for (const auto& d : mc) out.push_back("set." + d.path);
  return out;
}

std::string Campaign::label(std::uint64_t index) const {
  return runs.empty() ? "run-" + std::to_string(index) : runs.at(index).label;
}

RunSpec run_spec(const Campaign& c, std::uint64_t index) {
  if (index >= c.size()) throw InputError("run", std::to_string(index) + " is out of range; the campaign has " + std::to_string(c.size()) + " runs");
  RunSpec r;
  r.index = index;
  r.scenario_file = c.runs.empty() ? c.base : c.runs[index].file;
  const std::uint64_t per = c.mc_runs ? c.mc_runs : 1;
  std::uint64_t g = index / per;
  // Grid: the last dimension varies fastest.
  std::vector<std::size_t> at(c.grid.size());
  for (std::size_t d = c.grid.size(); d-- > 0;) {
    at[d] = g % c.grid[d].values.size();
    g /= c.grid[d].values.size();
  }
  for (std::size_t d = 0; d < c.grid.size(); ++d)
    r.set.push_back({c.grid[d].path, c.grid[d].values[at[d]], c.grid[d].numbers[at[d]], c.grid[d].mark});
  for (std::size_t d = 0; d < c.mc.size(); ++d) {
    const Dimension& dim = c.mc[d];
    const double u1 = unit_open_interval(draw(c.seed, index, 2 * d + 1)), u2 = unit_open_interval(draw(c.seed, index, 2 * d + 2));
    Override o{dim.path, "", 0.0, dim.mark};
    switch (dim.kind) {
      case Dimension::Kind::uniform: o.number = dim.a + (dim.b - dim.a) * u1; break;
      case Dimension::Kind::normal:  // Box–Muller from two independent counters
        o.number = dim.a + dim.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
        break;
      case Dimension::Kind::integer: o.number = dim.a + std::floor(u1 * (dim.b - dim.a + 1.0)); break;
      case Dimension::Kind::choice:
      case Dimension::Kind::grid: {
        const auto k = std::min(static_cast<std::size_t>(u1 * static_cast<double>(dim.values.size())), dim.values.size() - 1);
        o.number = dim.numbers[k];
        o.text = dim.values[k];
        break;
      }
    }
    if (o.text.empty()) o.text = fmt17(o.number);
    r.set.push_back(std::move(o));
  }
  for (const auto& o : c.overrides) r.set.push_back(o);
  if (!c.runs.empty())
    for (const auto& o : c.runs[index].set) r.set.push_back(o);
  r.seed = c.per_run_seed ? run_seed(c.seed, index) : 0;
  return r;
}

scenario::Scenario build_scenario(const Campaign& c, const RunSpec& r) {
  YAML::Node root;
  const std::string text = read_file(r.scenario_file);
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw YamlError(r.scenario_file, e.mark, "", e.msg);
  }
  (void)scenario::parse_scenario(text, r.scenario_file);  // the scenario alone first: its errors at its own lines
  for (const auto& o : r.set) apply(c, root, o, r.index);
  if (c.per_run_seed) root["seed"] = std::to_string(r.seed);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  try {
    return scenario::parse_scenario(std::string(out.c_str()) + "\n", r.scenario_file);
  } catch (const YamlError& e) {
    std::string inner = e.message();  // "file:line:col: key: what": keep "what", the place is the campaign's
    if (const auto p = inner.find(e.param() + ": "); !e.param().empty() && p != std::string::npos)
      inner = inner.substr(p + e.param().size() + 2);
    // Name the campaign's override when the failing key is one the campaign set; else the scenario's place.
    for (const auto& o : r.set)
      if (e.param() == o.path || e.param().rfind(o.path, 0) == 0)
        throw YamlError(c.file, o.mark, o.path, "run " + std::to_string(r.index) + " (" + o.path + " = " + o.text + "): " + inner);
    throw YamlError(c.file, YAML::Mark::null_mark(), "", "run " + std::to_string(r.index) + " (" + r.scenario_file + " with the campaign's overrides): " + e.message());
  }
}

std::vector<double> spec_columns(const Campaign& c, const RunSpec& r) {
  std::vector<double> v;
  if (c.per_run_seed) v.push_back(static_cast<double>(r.seed));
  else {
    // The seed the scenario itself names (after overrides).
    v.push_back(static_cast<double>(build_scenario(c, r).seed));
  }
  for (std::size_t d = 0; d < c.grid.size() + c.mc.size(); ++d) v.push_back(r.set[d].number);
  return v;
}

}  // namespace stc::app
