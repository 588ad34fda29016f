// LE_TEMPLATE.yaml read by its declared schema and written with yaml-cpp's emitter
// (scenarios/le_template_file.hpp). Every number is written in its shortest exact form, so a file read back
// gives the same template bit for bit.
#include "scenarios/le_template_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "core/atomic_file.hpp"
#include "core/format.hpp"
#include "scenarios/parsed_file_cache.hpp"
#include "scenarios/yaml_input.hpp"
#include "stc_version.hpp"

namespace stc::scenario {

namespace {

std::vector<Field> le_template_fields() {
  return {
      {"le_template", "map", "", "required: the template"},
      {"le_template.xi_min_in", "number", "", "required: xi of the first point, in (xi = x_station - x_LE)"},
      {"le_template.xi_step_in", "number", "", "required: the points' spacing in xi, in", 1e-3, 10.0, "0.001 <= xi_step_in <= 10"},
      {"le_template.profiles", "list of maps", "", "required: the profiles, at increasing P0"},
      {"le_template.profiles[].p0_psia", "number", "", "required: the operating point the profile was identified at, psia", 1.0, 100.0, "1 <= p0_psia <= 100"},
      {"le_template.x_le_min_in", "number", "0", "the LE position of the profiles' first row, in"},
      {"le_template.x_le_step_in", "number", "2", "the rows' spacing in the LE's position, in", 1e-3, 24.0, "0.001 <= x_le_step_in <= 24"},
      {"le_template.profiles[].ratio", "list of rows of numbers", "", "required: one row per LE position (x_le_min_in + j x_le_step_in), each the mean p / p_tare at every xi; every row as long"},
      {"le_template.profiles[].map", "list of 4 numbers", "[0, 0, 0, 0]", "the LE's static map at this P0, x_s = sum map[k] phi^k, in (phi in deg): where the filter's dynamics pull the LE"},
      {"le_template.profiles[].map_phi_deg", "[lo, hi]", "[0, 90]", "the angles the map was fitted over; outside them phi is held at the nearer end, deg"},
      {"le_template.tare_p_over_p0", "list of 14 numbers", "", "required: each station's tare p/P0 (the denominators before a tare is measured)"},
      {"le_template.residual_sigma", "number", "", "required: rms of a station's ratio about the template", 1e-6, 10.0, "0 < residual_sigma <= 10"},
      {"le_template.no_train_below_deg", "number", "", "required: below this measured ramp angle no train was ever seen formed, deg", -90.0, 90.0, "-90..90 deg"},
      {"le_template.identified_rate_hz", "number", "0", "for the record: the sample rate of the identification runs, Hz"},
      {"le_template.filter", "map", "", "required: the Kalman filter that fuses the samples' fits"},
      {"le_template.filter.q_in_per_sqrt_s", "number", "", "required: the LE's random walk, in/sqrt(s)", 1e-6, 1e4, "0 < q <= 1e4"},
      {"le_template.filter.r_scale", "number", "", "required: measurement variance / the fit's own variance", 1e-6, 1e6, "0 < r_scale <= 1e6"},
      {"le_template.filter.r_floor_in", "number", "0.02", "the fit's standard deviation is never taken below this, in", 0.0, 10.0, "0 <= r_floor_in <= 10"},
      {"le_template.filter.tau_s", "number", "0", "the LE's time constant towards the static map (0: a random walk, no model)", 0.0, 100.0, "0 <= tau_s <= 100"},
      {"le_template.filter.wander_sigma_in", "number", "0", "the LE's rms distance from where the dynamics alone put it, in: where a dead last station leaves a stretch blind, the LE is placed by the dynamics, this spread and the readings' 'past the last active station'", 0.0, 24.0, "0 <= wander_sigma_in <= 24"},
      {"le_template.filter.variance_scale", "number", "1", "the reported variance is the filter's times this: the mean of error^2 / variance over the identification runs' in-array samples", 1e-6, 1e12, "0 < variance_scale <= 1e12"},
      {"le_template.filter.beyond_smoothing_s", "number", "0", "the time constant over which the fits' verdicts 'past the last station' are smoothed, s (0: each fit decides alone)", 0.0, 1.0, "0 <= beyond_smoothing_s <= 1"},
      {"provenance", "map", "", "for the record: what wrote the file; not read", -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), "", true},
  };
}

/// A profile's `ratio`: rows of equal length, flattened; the first profile fixes the table's shape.
std::vector<double> read_rows(const YamlNode& p, control::LeTemplate& t) {
  // An absent key's node is invalid (yaml-cpp throws on asking its type), so absence is checked first.
  if (!p.has("ratio")) p.fail("ratio", "missing; expected a list of rows, one per LE position");
  const YAML::Node rows = p.get("ratio");
  const std::string where = p.sub("ratio");
  if (!rows.IsSequence() || rows.size() == 0) p.fail("ratio", "expected a list of rows, one per LE position");
  const bool first = t.profiles.empty();
  if (first) t.x_le_points = rows.size();
  if (rows.size() != t.x_le_points)
    throw YamlError(p.file(), rows.Mark(), where, "expected " + std::to_string(t.x_le_points) + " rows, as profiles[0]");
  std::vector<double> out;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const YAML::Node row = rows[j];
    const std::string rw = where + "[" + std::to_string(j) + "]";
    if (first && j == 0 && row.IsSequence()) t.xi_points = row.size();
    if (!row.IsSequence() || row.size() != t.xi_points || t.xi_points < 2)
      throw YamlError(p.file(), row.Mark(), rw, "expected a row of " + std::to_string(std::max<std::size_t>(t.xi_points, 2)) + " numbers, as the first");
    for (std::size_t k = 0; k < row.size(); ++k) {
      double v = 0.0;
      if (!YAML::convert<double>::decode(row[k], v) || !std::isfinite(v))
        throw YamlError(p.file(), row[k].Mark(), rw + "[" + std::to_string(k) + "]", "expected a finite number");
      out.push_back(v);
    }
  }
  return out;
}

std::shared_ptr<const control::LeTemplate> parse_le_template(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path, &le_template_schema(), "template");
  const YamlNode n = root.child("le_template");
  auto t = std::make_shared<control::LeTemplate>();
  t->xi_min_in = n.number("xi_min_in");
  t->xi_step_in = n.number("xi_step_in");
  t->x_le_min_in = n.number("x_le_min_in");
  t->x_le_step_in = n.number("x_le_step_in");
  for (const YamlNode& p : n.maps("profiles", "a list of {p0_psia, ratio, map} maps")) {
    control::LeTemplateProfile prof{p.number("p0_psia"), read_rows(p, *t), {}};
    const std::vector<double> map = p.numbers("map", {0.0, 0.0, 0.0, 0.0});
    if (map.size() != 4) p.fail("map", "expected 4 coefficients (phi^0 .. phi^3)");
    std::copy(map.begin(), map.end(), prof.map.begin());
    const std::vector<double> range = p.numbers("map_phi_deg", {0.0, 90.0});
    if (range.size() != 2) p.fail("map_phi_deg", "expected [lo, hi], deg");
    prof.map_phi_lo_deg = range[0];
    prof.map_phi_hi_deg = range[1];
    t->profiles.push_back(std::move(prof));
  }
  const std::vector<double> tare = n.numbers("tare_p_over_p0");
  if (tare.size() != control::kStations) n.fail("tare_p_over_p0", "expected 14 values (stations 1-14)");
  std::copy(tare.begin(), tare.end(), t->tare_p_over_p0.begin());
  t->residual_sigma = n.number("residual_sigma");
  t->no_train_below_deg = n.number("no_train_below_deg");
  t->identified_rate_hz = n.number("identified_rate_hz");
  const YamlNode f = n.child("filter");
  t->filter.q_in_per_sqrt_s = f.number("q_in_per_sqrt_s");
  t->filter.r_scale = f.number("r_scale");
  t->filter.r_floor_in = f.number("r_floor_in");
  t->filter.tau_s = f.number("tau_s");
  t->filter.wander_sigma_in = f.number("wander_sigma_in");
  t->filter.variance_scale = f.number("variance_scale");
  t->filter.beyond_smoothing_s = f.number("beyond_smoothing_s");
  try {
    control::validate(*t);
  } catch (const InputError& e) {
    n.fail(e.param(), e.message());
  }
  return t;
}

template <class C>
void emit_numbers(YAML::Emitter& e, const C& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << format_shortest(x);
  e << YAML::EndSeq;
}

}  // namespace

const Schema& le_template_schema() {
  static const Schema schema("LE template", le_template_fields());
  return schema;
}

std::shared_ptr<const control::LeTemplate> read_le_template(const std::string& path) {
  static ParsedFileCache<std::shared_ptr<const control::LeTemplate>> cache;
  return cache.get(path, "template", parse_le_template);
}

void write_le_template(const std::string& path, const control::LeTemplate& t, const std::string& provenance) {
  control::validate(t);
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "le_template" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "xi_min_in" << YAML::Value << format_shortest(t.xi_min_in);
  e << YAML::Key << "xi_step_in" << YAML::Value << format_shortest(t.xi_step_in);
  e << YAML::Key << "x_le_min_in" << YAML::Value << format_shortest(t.x_le_min_in);
  e << YAML::Key << "x_le_step_in" << YAML::Value << format_shortest(t.x_le_step_in);
  e << YAML::Key << "residual_sigma" << YAML::Value << format_shortest(t.residual_sigma);
  e << YAML::Key << "no_train_below_deg" << YAML::Value << format_shortest(t.no_train_below_deg);
  e << YAML::Key << "identified_rate_hz" << YAML::Value << format_shortest(t.identified_rate_hz);
  e << YAML::Key << "tare_p_over_p0" << YAML::Value;
  emit_numbers(e, t.tare_p_over_p0);
  e << YAML::Key << "filter" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "q_in_per_sqrt_s" << YAML::Value << format_shortest(t.filter.q_in_per_sqrt_s);
  e << YAML::Key << "r_scale" << YAML::Value << format_shortest(t.filter.r_scale);
  e << YAML::Key << "r_floor_in" << YAML::Value << format_shortest(t.filter.r_floor_in);
  e << YAML::Key << "tau_s" << YAML::Value << format_shortest(t.filter.tau_s);
  e << YAML::Key << "wander_sigma_in" << YAML::Value << format_shortest(t.filter.wander_sigma_in);
  e << YAML::Key << "variance_scale" << YAML::Value << format_shortest(t.filter.variance_scale);
  e << YAML::Key << "beyond_smoothing_s" << YAML::Value << format_shortest(t.filter.beyond_smoothing_s);
  e << YAML::EndMap;
  e << YAML::Key << "profiles" << YAML::Value << YAML::BeginSeq;
  for (const control::LeTemplateProfile& p : t.profiles) {
    e << YAML::BeginMap << YAML::Key << "p0_psia" << YAML::Value << format_shortest(p.p0_psia);
    e << YAML::Key << "map" << YAML::Value;
    emit_numbers(e, p.map);
    e << YAML::Key << "map_phi_deg" << YAML::Value;
    emit_numbers(e, std::vector<double>{p.map_phi_lo_deg, p.map_phi_hi_deg});
    e << YAML::Key << "ratio" << YAML::Value << YAML::BeginSeq;
    for (std::size_t j = 0; j < t.x_le_points; ++j)
      emit_numbers(e, std::vector<double>(p.ratio.begin() + static_cast<std::ptrdiff_t>(j * t.xi_points),
                                          p.ratio.begin() + static_cast<std::ptrdiff_t>((j + 1) * t.xi_points)));
    e << YAML::EndSeq;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  e << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "written_by" << YAML::Value << provenance;
  e << YAML::Key << "stc_version" << YAML::Value << std::string(kVersion);
  e << YAML::Key << "git_revision" << YAML::Value << std::string(kGitRevision);
  e << YAML::EndMap << YAML::EndMap;
  AtomicFile f(path);
  f.stream() << "# Leading-edge template of the template method (controller/measure/le_template.hpp):\n"
             << "# p / p_tare against xi = x_station - x_LE, identified from runs with a known LE.\n"
             << e.c_str() << "\n";
  f.commit();
}

}  // namespace stc::scenario
