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

control::SchedulePoint parse_point(const YamlNode& n) {
  n.only_keys({"p0_psia", "static_map", "phi_min_deg", "phi_max_deg", "le_x_in", "le_tau_s", "dist_sigma_u"});
  control::SchedulePoint p;
  p.p0_psia = n.number("p0_psia");
  try {
    p.forward = control::StaticPolynomial(n.numbers("static_map"));
  } catch (const InputError& e) {
    n.fail("static_map", e.message());
  }
  p.phi_min_deg = n.number("phi_min_deg");
  p.phi_max_deg = n.number("phi_max_deg");
  p.le_x_in = n.numbers("le_x_in");
  p.le_tau_s = n.numbers("le_tau_s");
  p.dist_sigma_u = n.number("dist_sigma_u", p.dist_sigma_u);
  try {
    control::check_point(p);
  } catch (const InputError& e) {
    n.fail(e.param(), e.message());
  }
  return p;
}

/// The `state_feedback` map of the lqr and lqg variants (README, "Beyond the rig").
control::FeedbackConfig parse_feedback(const YamlNode& n) {
  n.only_keys({"delay_samples", "servo", "dist_tau_s", "slow_tau_s", "weights", "noise", "observer_pole", "schedule_tau_s",
               "schedule", "model_error"});
  control::FeedbackConfig f;
  f.model.delay_samples = n.integer("delay_samples", f.model.delay_samples);
  std::tie(f.model.servo_a, f.model.servo_b) = arx(n, "servo", f.model.servo_a, f.model.servo_b);
  f.model.dist_tau_s = n.number("dist_tau_s", f.model.dist_tau_s);
  f.model.slow_tau_s = n.number("slow_tau_s", f.model.slow_tau_s);
  if (n.has("weights")) {
    const YamlNode w = n.child("weights");
    w.only_keys({"q_x", "q_i", "r"});
    f.weights.q_x = w.number("q_x", f.weights.q_x);
    f.weights.q_i = w.number("q_i", f.weights.q_i);
    f.weights.r = w.number("r", f.weights.r);
  }
  if (n.has("noise")) {
    const YamlNode v = n.child("noise");
    v.only_keys({"meas_sigma_in", "phi_sigma_u", "servo_sigma_u", "le_sigma_in", "slow_sigma_u"});
    f.noise.slow_sigma_u = v.number("slow_sigma_u", f.noise.slow_sigma_u);
    f.noise.meas_sigma_in = v.number("meas_sigma_in", f.noise.meas_sigma_in);
    f.noise.phi_sigma_u = v.number("phi_sigma_u", f.noise.phi_sigma_u);
    f.noise.servo_sigma_u = v.number("servo_sigma_u", f.noise.servo_sigma_u);
    f.noise.le_sigma_in = v.number("le_sigma_in", f.noise.le_sigma_in);
  }
  f.observer_pole = n.number("observer_pole", f.observer_pole);
  f.schedule_tau_s = n.number("schedule_tau_s", f.schedule_tau_s);
  if (!n.has("schedule")) n.fail("schedule", "missing; expected a list of {p0_psia, static_map, phi_min_deg, phi_max_deg, le_x_in, le_tau_s}");
  const YAML::Node list = n.node()["schedule"];
  if (!list.IsSequence() || list.size() == 0) n.fail("schedule", "expected a non-empty list of schedule points");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = (n.path().empty() ? "" : n.path() + ".") + "schedule[" + std::to_string(i) + "]";
    if (!list[i].IsMap()) throw YamlError(n.file(), list[i].Mark(), path, "expected a map {p0_psia, static_map, ...}");
    const YamlNode pt(n.file(), list[i], path);
    f.schedule.push_back(parse_point(pt));
  }
  if (n.has("model_error")) {
    const YamlNode e = n.child("model_error");
    e.only_keys({"gain_scale", "tau_scale", "delay_offset_samples"});
    f.error.gain_scale = e.number("gain_scale", f.error.gain_scale);
    f.error.tau_scale = e.number("tau_scale", f.error.tau_scale);
    f.error.delay_offset_samples = e.integer("delay_offset_samples", f.error.delay_offset_samples);
  }
  return f;
}

}  // namespace

control::StackConfig parse_stack_config(const YamlNode& n) {
  n.only_keys({"variant", "estimator", "ki", "delay_samples", "samples_per_set", "phi_min_deg", "phi_max_deg",
               "rate_max_deg_s", "safe_deg", "static_map", "inverse_map", "shock_train", "ramp", "unstart",
               "state_feedback"});
  control::StackConfig c;
  const std::string variant = n.text("variant", "rig");
  if (variant == "rig") c.variant = control::StackVariant::rig;
  else if (variant == "literal") c.variant = control::StackVariant::literal;
  else if (variant == "lqr") c.variant = control::StackVariant::lqr;
  else if (variant == "lqg") c.variant = control::StackVariant::lqg;
  else n.fail("variant", "'" + variant + "' is unknown; expected rig, literal, lqr or lqg");
  const bool feedback = c.variant == control::StackVariant::lqr || c.variant == control::StackVariant::lqg;
  if (feedback && !n.has("state_feedback")) n.fail("state_feedback", "missing; variants lqr and lqg need their loop model and schedule");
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
  if (n.has("state_feedback")) c.feedback = parse_feedback(n.child("state_feedback"));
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
  e << YAML::Key << "variant" << YAML::Value << control::variant_name(c.variant);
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
