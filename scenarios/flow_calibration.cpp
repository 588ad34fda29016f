// The plant calibration file read by its declared schema (scenarios/flow_calibration.hpp): the flow keys bound to the
// FlowConfig members they set (the members' defaults are the documented ones), the unsteadiness and transducer keys,
// and the flow's validation errors prefixed with the file's path; the residual tables are declared, not read.
#include "scenarios/flow_calibration.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/format.hpp"
#include "scenarios/parsed_file_cache.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {

std::string default_calibration_path() {
  if (const char* env = std::getenv("STC_PLANT_CALIBRATION"); env != nullptr && *env != '\0') return env;
  return STC_DATA_DIR "/plant_calibration.yaml";
}

namespace {

using sim::FlowConfig;

/// A flow parameter of the file, bound to the FlowConfig member it sets: the one place its key, meaning and
/// default (the member's own) are named.
struct FlowKey {
  const char* path;
  const char* help;
  double& (*number)(FlowConfig&);
  int& (*count)(FlowConfig&);
};

const FlowKey kFlowKeys[] = {
    {"fitted.cells", "cells from the shock to the hinge (fitted solver)", nullptr, [](FlowConfig& c) -> int& { return c.fitted.cells; }},
    {"fitted.m_plus", "M+: the fitted jump takes the flow to this Mach number relative to the shock; the dispersion does the rest (<= 0: the full jump)", [](FlowConfig& c) -> double& { return c.fitted.m_plus; }, nullptr},
    {"fitted.form_offset_in", "at formation the shock enters this far upstream of the hinge, in", [](FlowConfig& c) -> double& { return c.fitted.form_offset_in; }, nullptr},
    {"fitted.swallow_offset_in", "a shock that reaches this far from the hinge is swallowed, in", [](FlowConfig& c) -> double& { return c.fitted.swallow_offset_in; }, nullptr},
    {"fitted.rtol", "CVODE's relative tolerance (fitted solver)", [](FlowConfig& c) -> double& { return c.fitted.rtol; }, nullptr},
    {"grid.cells", "finite-volume cells from the nozzle entry to the hinge (captured solver)", nullptr, [](FlowConfig& c) -> int& { return c.grid.cells; }},
    {"grid.nozzle_refinement", "cells per inch in the nozzle relative to the test section (the nozzle's resolution dominates the grid error)", [](FlowConfig& c) -> double& { return c.grid.nozzle_refinement; }, nullptr},
    {"geometry.x_hinge_in", "the ramp hinge (the compact choked boundary), in", [](FlowConfig& c) -> double& { return c.geometry.x_hinge_in; }, nullptr},
    {"friction.cf_ref", "the skin-friction coefficient at re_ref_per_ft", [](FlowConfig& c) -> double& { return c.friction.cf_ref; }, nullptr},
    {"friction.re_ref_per_ft", "its reference unit Reynolds number, 1/ft", [](FlowConfig& c) -> double& { return c.friction.re_ref_per_ft; }, nullptr},
    {"friction.re_exponent", "C_f ~ Re^exponent", [](FlowConfig& c) -> double& { return c.friction.re_exponent; }, nullptr},
    {"friction.subsonic_factor", "C_f multiplier behind the shock train's front (a calibration knob)", [](FlowConfig& c) -> double& { return c.friction.subsonic_factor; }, nullptr},
    {"ramp.cd", "the ramp throat's discharge coefficient at Re_ref", [](FlowConfig& c) -> double& { return c.ramp.cd; }, nullptr},
    {"ramp.cd_re_exponent", "its Reynolds-number exponent", [](FlowConfig& c) -> double& { return c.ramp.cd_re_exponent; }, nullptr},
    {"ramp.chord_in", "the effective ramp chord L_r at Re_ref, in", [](FlowConfig& c) -> double& { return c.ramp.chord_in; }, nullptr},
    {"ramp.chord_re_exponent", "its Reynolds-number exponent", [](FlowConfig& c) -> double& { return c.ramp.chord_re_exponent; }, nullptr},
    {"ramp.k2_per_deg2", "the blockage growing with phi (2-D ramp separation), 1/deg^2", [](FlowConfig& c) -> double& { return c.ramp.k2_per_deg2; }, nullptr},
    {"ramp.phi_form_deg", "the formation angle: supersonic outflow below it, deg", [](FlowConfig& c) -> double& { return c.ramp.phi_form_deg; }, nullptr},
    {"dispersion.nu0_m2_s", "the pseudo-shock's axial dispersion coefficient, m^2/s", [](FlowConfig& c) -> double& { return c.dispersion.nu0_m2_s; }, nullptr},
    {"dispersion.mach_width", "the width of its Mach switch (it must span a few cells)", [](FlowConfig& c) -> double& { return c.dispersion.mach_width; }, nullptr},
    {"dispersion.mach_switch", "below this Mach number the dispersion acts", [](FlowConfig& c) -> double& { return c.dispersion.mach_switch; }, nullptr},
};

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Field> calibration_fields() {
  FlowConfig d;
  sim::TransducerChainParams t;  // its defaults (the key table binds non-const members)
  std::vector<Field> f = {{"solver", "fitted | captured", d.solver == sim::SolverKind::captured ? "captured" : "fitted",
                           "the flow solver a scenario uses unless it names one"}};
  const std::pair<const char*, const char*> sections[] = {
      {"fitted", "the shock-fitted solver"}, {"grid", "the shock-capturing solver's grid"},
      {"geometry", "the duct"},              {"friction", "wall friction (Fanno)"},
      {"ramp", "the ramp's second throat"},  {"dispersion", "the shock train's dispersion"}};
  for (const auto& [name, help] : sections) {
    f.push_back({name, "map", "", help});
    for (const FlowKey& k : kFlowKeys)
      if (std::string(k.path).rfind(std::string(name) + ".", 0) == 0)
        f.push_back({k.path, k.number ? "number" : "integer",
                     k.number ? format_shortest(k.number(d)) : std::to_string(k.count(d)), k.help});
  }
  f.push_back({"unsteadiness", "map", "", "the plant's stochastic forcing (a scenario's noise keys override it)"});
  const sim::ForcingConfig fd;
  const double defaults[] = {fd.throat_sigma, fd.throat_tau_s, fd.p0_sigma, fd.p0_tau_s};
  for (std::size_t i = 0; i < std::size(kForcingRanges); ++i) {
    const ForcingRange& r = kForcingRanges[i];
    f.push_back({std::string("unsteadiness.") + r.key, "number", format_shortest(defaults[i]), r.help, r.lo, r.hi, r.expected});
  }
  f.push_back({"transducers", "map", "", "what the wall stations see, and the chain's noise"});
  for (const TransducerKey& k : kTransducerKeys)
    f.push_back({std::string("transducers.") + k.key, "number", format_shortest(k.field(t)), k.help, k.lo, k.hi,
                 k.expected});
  for (const char* rec : {"residuals", "summary", "fidelity_residuals", "log_fit"})
    f.push_back({rec, "map", "", "the fit's record (residual tables), written by the calibrators; not read", -kInf, kInf, "", true});
  return f;
}

void read_flow(const YamlNode& root, FlowConfig& c) {
  if (root.has("solver")) c.solver = root.choice("solver") == "captured" ? sim::SolverKind::captured : sim::SolverKind::fitted;
  for (const FlowKey& k : kFlowKeys) {
    const std::string path = k.path;
    const std::string section = path.substr(0, path.find('.')), key = path.substr(path.find('.') + 1);
    if (!root.has(section)) continue;
    const YamlNode n = root.child(section);
    if (k.number) k.number(c) = n.number(key, k.number(c));
    if (k.count) k.count(c) = n.integer(key, k.count(c));
  }
}

}  // namespace

const Schema& calibration_schema() {
  static const Schema schema("plant calibration", calibration_fields());
  return schema;
}

namespace {

PlantCalibration parse_plant_calibration(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path, &calibration_schema(), "calibration");
  PlantCalibration cal;
  read_flow(root, cal.flow);
  try {
    sim::validate(cal.flow);
  } catch (const InputError& e) {
    throw InputError(e.param(), path + ": " + e.message());
  }
  if (root.has("unsteadiness")) {
    const YamlNode u = root.child("unsteadiness");
    for (std::size_t i = 0; i < std::size(kForcingRanges); ++i) {
      double& v = forcing_field(cal.forcing, i);
      v = u.number(kForcingRanges[i].key, v);
    }
  }
  if (root.has("transducers")) {
    const YamlNode t = root.child("transducers");
    for (std::size_t i = 0; i < std::size(kTransducerKeys); ++i)
      if (t.has(kTransducerKeys[i].key)) cal.transducers[i] = t.number(kTransducerKeys[i].key);
  }
  return cal;
}

}  // namespace

PlantCalibration load_plant_calibration(const std::string& path) {
  static ParsedFileCache<PlantCalibration> cache;
  return cache.get(path, "calibration", parse_plant_calibration);
}

sim::ForcingConfig calibrated_forcing(const std::string& path) { return load_plant_calibration(path).forcing; }

void apply_transducer_calibration(const std::string& path, sim::TransducerChainParams& params) {
  apply_transducer_calibration(load_plant_calibration(path), params);
}

void apply_transducer_calibration(const PlantCalibration& cal, sim::TransducerChainParams& params) {
  for (std::size_t i = 0; i < std::size(kTransducerKeys); ++i)
    if (cal.transducers[i]) kTransducerKeys[i].field(params) = *cal.transducers[i];
}

sim::FlowConfig calibrated_flow_config(const std::string& path) { return load_plant_calibration(path).flow; }

}  // namespace stc::scenario
