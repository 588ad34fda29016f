#include "scenarios/controller_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <stdexcept>

#include "stc_version.hpp"

namespace stc::scenario {
namespace {

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

void emit_list(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << num(x);
  e << YAML::EndSeq;
}

std::pair<std::vector<double>, std::vector<double>> arx(const YamlNode& parent, const char* key,
                                                        const std::vector<double>& a0, const std::vector<double>& b0) {
  if (!parent.has(key)) return {a0, b0};
  const YamlNode n = parent.child(key);
  n.only_keys({"a", "b"});
  return {n.numbers("a"), n.numbers("b")};
}

}  // namespace

control::StackConfig parse_stack_config(const YamlNode& n) {
  n.only_keys({"variant", "estimator", "ki", "delay_samples", "samples_per_set", "phi_min_deg", "phi_max_deg",
               "rate_max_deg_s", "safe_deg", "static_map", "inverse_map", "shock_train", "ramp", "unstart"});
  control::StackConfig c;
  const std::string variant = n.text("variant", "rig");
  if (variant == "rig") c.variant = control::StackVariant::rig;
  else if (variant == "literal") c.variant = control::StackVariant::literal;
  else n.fail("variant", "'" + variant + "' is unknown; expected rig or literal");
  c.estimator = n.text("estimator", c.estimator);
  c.ki = n.number("ki", c.ki);
  c.delay_samples = n.integer("delay_samples", c.delay_samples);
  c.samples_per_set = n.integer("samples_per_set", c.samples_per_set);
  c.phi_min_deg = n.number("phi_min_deg", c.phi_min_deg);
  c.phi_max_deg = n.number("phi_max_deg", c.phi_max_deg);
  c.rate_max_deg_s = n.number("rate_max_deg_s", c.rate_max_deg_s);
  c.safe_deg = n.number("safe_deg", c.safe_deg);
  try {
    if (n.has("static_map")) c.forward = control::StaticPolynomial(n.numbers("static_map"));
    if (n.has("inverse_map")) c.inverse = control::StaticPolynomial(n.numbers("inverse_map"));
  } catch (const InputError& e) {
    n.fail(n.has("inverse_map") ? "inverse_map" : "static_map", e.message());
  }
  std::tie(c.shock_a, c.shock_b) = arx(n, "shock_train", c.shock_a, c.shock_b);
  std::tie(c.ramp_a, c.ramp_b) = arx(n, "ramp", c.ramp_a, c.ramp_b);
  if (n.has("unstart")) {
    const YamlNode u = n.child("unstart");
    u.only_keys({"p1_over_tare", "x_le_min_in", "debounce"});
    c.unstart.p1_over_tare = u.number("p1_over_tare", c.unstart.p1_over_tare);
    c.unstart.x_le_min_in = u.number("x_le_min_in", c.unstart.x_le_min_in);
    c.unstart.debounce = u.integer("debounce", c.unstart.debounce);
  }
  // The stack checks every range (and that the models give controllable, observable designs); report its
  // refusal at the map that holds the keys.
  try {
    const control::ControlStack check(c, nullptr);
  } catch (const InputError& e) {
    throw YamlError(n.file(), n.node().Mark(), n.path().empty() ? e.param() : n.path() + "." + e.param(), e.message());
  }
  return c;
}

control::StackConfig read_controller_file(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  root.only_keys({"controller", "design"});
  return parse_stack_config(root.child("controller"));
}

void write_controller_file(const std::string& path, const control::StackConfig& c, const control::ControlStack& s,
                           const DesignRecord& rec) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "variant" << YAML::Value << (c.variant == control::StackVariant::rig ? "rig" : "literal");
  e << YAML::Key << "estimator" << YAML::Value << c.estimator;
  e << YAML::Key << "ki" << YAML::Value << num(c.ki);
  e << YAML::Key << "delay_samples" << YAML::Value << c.delay_samples;
  e << YAML::Key << "samples_per_set" << YAML::Value << c.samples_per_set;
  e << YAML::Key << "phi_min_deg" << YAML::Value << num(c.phi_min_deg);
  e << YAML::Key << "phi_max_deg" << YAML::Value << num(c.phi_max_deg);
  e << YAML::Key << "rate_max_deg_s" << YAML::Value << num(c.rate_max_deg_s);
  e << YAML::Key << "safe_deg" << YAML::Value << num(c.safe_deg);
  e << YAML::Key << "static_map" << YAML::Value;
  emit_list(e, c.forward.coefficients());
  e << YAML::Key << "inverse_map" << YAML::Value;
  emit_list(e, c.inverse.coefficients());
  for (const auto& [key, a, b] : {std::tuple{"shock_train", c.shock_a, c.shock_b}, std::tuple{"ramp", c.ramp_a, c.ramp_b}}) {
    e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "a" << YAML::Value;
    emit_list(e, a);
    e << YAML::Key << "b" << YAML::Value;
    emit_list(e, b);
    e << YAML::EndMap;
  }
  e << YAML::Key << "unstart" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "p1_over_tare" << YAML::Value << num(c.unstart.p1_over_tare);
  e << YAML::Key << "x_le_min_in" << YAML::Value << num(c.unstart.x_le_min_in);
  e << YAML::Key << "debounce" << YAML::Value << c.unstart.debounce << YAML::EndMap;
  e << YAML::EndMap;
  // For the record: recomputed from the models whenever the file is loaded.
  e << YAML::Key << "design" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "k_db" << YAML::Value;
  emit_list(e, {s.k_db()(0), s.k_db()(1), s.k_db()(2), s.k_db()(3)});
  e << YAML::Key << "l_s" << YAML::Value;
  emit_list(e, {s.l_s()(0), s.l_s()(1)});
  e << YAML::Key << "l_r" << YAML::Value;
  emit_list(e, {s.l_r()(0), s.l_r()(1)});
  e << YAML::Key << "controllability_condition" << YAML::Value << num(rec.controllability_cond);
  e << YAML::Key << "observability_condition_shock_train" << YAML::Value << num(rec.observability_cond_shock);
  e << YAML::Key << "observability_condition_ramp" << YAML::Value << num(rec.observability_cond_ramp);
  e << YAML::Key << "model" << YAML::Value << rec.model_path;
  e << YAML::Key << "model_hash" << YAML::Value << rec.model_hash;
  e << YAML::Key << "stc_version" << YAML::Value << std::string(kVersion);
  e << YAML::Key << "git_revision" << YAML::Value << std::string(kGitRevision);
  e << YAML::EndMap << YAML::EndMap;
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write the controller file '" + path + "'");
  f << "# Control stack configuration, written by stc design (controller/stack/control_stack.hpp).\n"
    << "# The gains under `design` are recomputed from the models on load.\n"
    << e.c_str() << "\n";
}

}  // namespace stc::scenario
