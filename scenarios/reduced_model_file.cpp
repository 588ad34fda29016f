// The reduced plant's file read by its declared schema (scenarios/reduced_model_file.hpp): the static maps, the
// 14-value profile rows (a bad value located), the noise, and the ARX of `dynamics_file` (resolved beside the file)
// split into a, b and nk; the model's own validate() reports at the file's root.
#include "scenarios/reduced_model_file.hpp"

#include <cmath>
#include <filesystem>

#include "core/format.hpp"
#include "scenarios/model_file.hpp"
#include "scenarios/parsed_file_cache.hpp"
#include "scenarios/schema.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {

std::string default_reduced_model_path() { return STC_DATA_DIR "/reduced_plant.yaml"; }

namespace {

std::vector<Field> reduced_fields() {
  return {
      {"p0_ref_psia", "number", "", "required: the P0 of the main static map, psia"},
      {"p0_low_psia", "number", "", "required: the P0 of the second static map, psia"},
      {"dynamics_file", "path", "", "required: the ARX MODEL.yaml of the LE's dynamics, relative to this file"},
      {"static", "map", "", "required: the static maps, at phi_deg increasing"},
      {"static.phi_deg", "list of numbers", "", "required: the ramp angles, deg"},
      {"static.x_le_in", "list of numbers", "", "required: the steady LE at p0_ref_psia, in"},
      {"static.x_le_hole_in", "list of numbers", "", "required: the same with the tap open (Disturbance I), in"},
      {"static.x_le_low_p0_in", "list of numbers", "", "required: the steady LE at p0_low_psia, in"},
      {"static.formed", "list", "", "for the record (the angles at which a train is formed); not read"},
      {"profile", "map", "", "required: the wall-pressure profile against the LE"},
      {"profile.x_le_in", "list of numbers", "", "required: LE positions, increasing, in"},
      {"profile.p_over_p0", "list of 14-number rows", "", "required: the 14 stations' p/P0 at each LE position"},
      {"profile.tare_p_over_p0", "list of 14 numbers", "", "required: the stations' p/P0 with no train (the tare)"},
      {"noise", "map", "", "required: the identified noise"},
      {"noise.x_sigma_in", "number", "", "for the record: the LE's open-loop rms, in; not read"},
      {"noise.u_sigma_in", "number", "", "required: the input disturbance's rms, in of LE"},
      {"noise.u_tau_s", "number", "", "required: its correlation time, s"},
      {"noise.p_sigma_up_rel", "number", "", "required: the stations' relative fluctuation upstream of the LE"},
      {"noise.p_sigma_down_rel", "number", "", "required: and downstream of it"},
      {"noise.throat_sigma", "number", format_shortest(sim::ReducedModel{}.throat_sigma_ref), "the quasi-1D plant's throat forcing the noise was identified at (scales the noise for another noise.throat_sigma)"},
  };
}

}  // namespace

const Schema& reduced_model_schema() {
  static const Schema schema("reduced plant", reduced_fields());
  return schema;
}

namespace {

std::shared_ptr<const sim::ReducedModel> parse_reduced_model(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path, &reduced_model_schema(), "reduced_model");
  auto m = std::make_shared<sim::ReducedModel>();
  m->p0_ref_psia = root.number("p0_ref_psia");
  m->p0_low_psia = root.number("p0_low_psia");
  const YamlNode st = root.child("static");
  m->phi_deg = st.numbers("phi_deg");
  m->x_le_in = st.numbers("x_le_in");
  m->x_le_hole_in = st.numbers("x_le_hole_in");
  m->x_le_low_p0_in = st.numbers("x_le_low_p0_in");
  const YamlNode pr = root.child("profile");
  m->profile_x_in = pr.numbers("x_le_in");
  const YAML::Node rows = pr.node()["p_over_p0"];
  if (!rows.IsSequence()) pr.fail("p_over_p0", "expected a list of 14-station rows");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const YAML::Node row = rows[r];
    const std::string where = pr.path() + ".p_over_p0[" + std::to_string(r) + "]";
    if (!row.IsSequence() || row.size() != sim::kStations)
      throw YamlError(path, row.Mark(), where, "expected 14 values (stations 1-14)");
    std::array<double, sim::kStations> a{};
    for (std::size_t i = 0; i < sim::kStations; ++i) {
      double v = 0.0;
      if (!YAML::convert<double>::decode(row[i], v) || !std::isfinite(v))
        throw YamlError(path, row[i].Mark(), where + "[" + std::to_string(i) + "]", "expected a finite number");
      a[i] = v;
    }
    m->profile_p_over_p0.push_back(a);
  }
  const std::vector<double> tare = pr.numbers("tare_p_over_p0");
  if (tare.size() != sim::kStations) pr.fail("tare_p_over_p0", "expected 14 values (stations 1-14)");
  std::copy(tare.begin(), tare.end(), m->tare_p_over_p0.begin());
  const YamlNode nz = root.child("noise");
  // The throat forcing the noise was identified at (files written before it was recorded: ReducedModel's).
  m->throat_sigma_ref = nz.number("throat_sigma", m->throat_sigma_ref);
  m->u_sigma_in = nz.number("u_sigma_in");
  m->u_tau_s = nz.number("u_tau_s");
  m->p_sigma_up_rel = nz.number("p_sigma_up_rel");
  m->p_sigma_down_rel = nz.number("p_sigma_down_rel");
  // The dynamics: the ARX of a MODEL.yaml, y(k-1..na) then u(k-nk..) coefficients.
  std::filesystem::path dyn = root.text("dynamics_file");
  if (dyn.is_relative()) dyn = std::filesystem::path(path).parent_path() / dyn;
  const ModelFile mf = read_model_file(dyn.string());
  if (mf.dynamic_type != "arx") root.fail("dynamics_file", "'" + dyn.string() + "' is not an ARX model");
  const auto na = static_cast<std::size_t>(mf.orders.na), nb = static_cast<std::size_t>(mf.orders.nb);
  if (mf.coefficients.size() != na + nb) root.fail("dynamics_file", "the ARX has " + std::to_string(mf.coefficients.size()) + " coefficients, expected na + nb");
  m->a.assign(mf.coefficients.begin(), mf.coefficients.begin() + static_cast<std::ptrdiff_t>(na));
  m->b.assign(mf.coefficients.begin() + static_cast<std::ptrdiff_t>(na), mf.coefficients.end());
  m->nk = static_cast<int>(mf.orders.nk);
  try {
    m->validate();
  } catch (const InputError& e) {
    throw YamlError(path, root.node().Mark(), "", e.message());
  }
  return m;
}

}  // namespace

std::shared_ptr<const sim::ReducedModel> read_reduced_model(const std::string& path) {
  static ParsedFileCache<std::shared_ptr<const sim::ReducedModel>> cache;
  return cache.get(path, "reduced_model", parse_reduced_model);
}

}  // namespace stc::scenario
