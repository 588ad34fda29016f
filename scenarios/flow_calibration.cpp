#include "scenarios/flow_calibration.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "scenarios/yaml_input.hpp"

namespace stc::scenario {

std::string default_calibration_path() {
  if (const char* env = std::getenv("STC_PLANT_CALIBRATION"); env != nullptr && *env != '\0') return env;
  return STC_DATA_DIR "/plant_calibration.yaml";
}

void apply_flow_calibration(const std::string& path, sim::FlowConfig& c) {
  const YamlNode root = YamlNode::load_file(path);
  root.only_keys({"solver", "fitted", "grid", "geometry", "friction", "ramp", "dispersion", "unsteadiness", "transducers", "residuals", "summary",
                 "fidelity_residuals"});
  if (root.has("solver")) {
    const YAML::Node n = root.node()["solver"];
    const std::string name = n.IsScalar() ? n.as<std::string>() : "";
    if (name == "fitted") c.solver = sim::SolverKind::fitted;
    else if (name == "captured") c.solver = sim::SolverKind::captured;
    else root.fail("solver", "expected 'fitted' or 'captured'");
  }
  if (root.has("fitted")) {
    const auto f = root.child("fitted");
    f.only_keys({"cells", "m_plus", "form_offset_in", "swallow_offset_in", "rtol"});
    c.fitted.rtol = f.number("rtol", c.fitted.rtol);
    c.fitted.cells = f.integer("cells", c.fitted.cells);
    c.fitted.m_plus = f.number("m_plus", c.fitted.m_plus);
    c.fitted.form_offset_in = f.number("form_offset_in", c.fitted.form_offset_in);
    c.fitted.swallow_offset_in = f.number("swallow_offset_in", c.fitted.swallow_offset_in);
  }
  if (root.has("grid")) {
    const auto g = root.child("grid");
    g.only_keys({"cells", "nozzle_refinement"});
    c.grid.cells = g.integer("cells", c.grid.cells);
    c.grid.nozzle_refinement = g.number("nozzle_refinement", c.grid.nozzle_refinement);
  }
  if (root.has("geometry")) {
    const auto g = root.child("geometry");
    g.only_keys({"x_hinge_in"});
    c.geometry.x_hinge_in = g.number("x_hinge_in", c.geometry.x_hinge_in);
  }
  if (root.has("friction")) {
    const auto f = root.child("friction");
    f.only_keys({"cf_ref", "re_ref_per_ft", "re_exponent", "subsonic_factor"});
    c.friction.subsonic_factor = f.number("subsonic_factor", c.friction.subsonic_factor);
    c.friction.cf_ref = f.number("cf_ref", c.friction.cf_ref);
    c.friction.re_ref_per_ft = f.number("re_ref_per_ft", c.friction.re_ref_per_ft);
    c.friction.re_exponent = f.number("re_exponent", c.friction.re_exponent);
  }
  if (root.has("ramp")) {
    const auto r = root.child("ramp");
    r.only_keys({"cd", "cd_re_exponent", "chord_in", "chord_re_exponent", "k2_per_deg2", "phi_form_deg"});
    c.ramp.chord_re_exponent = r.number("chord_re_exponent", c.ramp.chord_re_exponent);
    c.ramp.cd = r.number("cd", c.ramp.cd);
    c.ramp.cd_re_exponent = r.number("cd_re_exponent", c.ramp.cd_re_exponent);
    c.ramp.chord_in = r.number("chord_in", c.ramp.chord_in);
    c.ramp.k2_per_deg2 = r.number("k2_per_deg2", c.ramp.k2_per_deg2);
    c.ramp.phi_form_deg = r.number("phi_form_deg", c.ramp.phi_form_deg);
  }
  if (root.has("dispersion")) {
    const auto d = root.child("dispersion");
    d.only_keys({"nu0_m2_s", "mach_width", "mach_switch"});
    c.dispersion.mach_switch = d.number("mach_switch", c.dispersion.mach_switch);
    c.dispersion.mach_width = d.number("mach_width", c.dispersion.mach_width);
    c.dispersion.nu0_m2_s = d.number("nu0_m2_s", c.dispersion.nu0_m2_s);
  }
  try {
    sim::validate(c);
  } catch (const InputError& e) {
    throw InputError(e.param(), path + ": " + e.message());
  }
}

sim::ForcingConfig calibrated_forcing(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  sim::ForcingConfig f;
  if (!root.has("unsteadiness")) return f;
  const auto u = root.child("unsteadiness");
  u.only_keys({"throat_sigma", "throat_tau_s", "p0_sigma", "p0_tau_s"});
  for (std::size_t i = 0; i < std::size(kForcingRanges); ++i) {
    const ForcingRange& r = kForcingRanges[i];
    double& v = forcing_field(f, i);
    v = u.number(r.key, v);
    if (!(std::isfinite(v) && v >= r.lo && v <= r.hi)) u.fail(r.key, std::string("expected ") + r.expected);
  }
  return f;
}

void apply_transducer_calibration(const std::string& path, sim::TransducerChainParams& params) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.has("transducers")) return;
  const auto t = root.child("transducers");
  t.only_keys({"wall_interaction_length_in"});
  const double ell = t.number("wall_interaction_length_in", params.wall_interaction_length_in);
  if (!(std::isfinite(ell) && ell >= 0.0 && ell <= 2.5))
    t.fail("wall_interaction_length_in", "expected 0 <= wall_interaction_length_in <= 2.5 in");
  params.wall_interaction_length_in = ell;
}

sim::FlowConfig calibrated_flow_config(const std::string& path) {
  sim::FlowConfig c;
  apply_flow_calibration(path, c);
  return c;
}

}  // namespace stc::scenario
