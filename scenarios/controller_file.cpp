#include "scenarios/controller_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "core/format.hpp"
#include "stc_version.hpp"

namespace stc::scenario {
namespace {

std::string num(double v) { return format_shortest(v); }

void emit_list(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << num(x);
  e << YAML::EndSeq;
}

std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + num(v[i]);
  return out + "]";
}

std::vector<Field> controller_fields() {
  const control::StackConfig c;
  const control::FeedbackConfig& f = c.feedback;
  const control::SchedulePoint pt;
  const std::string sf = "controller.state_feedback.";
  const std::string sp = sf + "schedule[].";
  return {
      {"controller", "map", "", "the control stack (required)"},
      {"controller.variant", "rig | literal | lqr | lqg", "rig", "rig: Ch VI's loop as the rig ran it; literal: the dissertation's equations as printed; lqr, lqg: the scheduled state feedback beyond the rig (docs/formats/controller.md)"},
      {"controller.estimator", "string", c.estimator, "the leading-edge method the stack measures with (a `stc measure` method name)"},
      {"controller.ki", "number", num(c.ki), "integral gain per sample, u_NL units (Table 6.1: 0.005, 0.0075, 0.01)"},
      {"controller.delay_samples", "integer", std::to_string(c.delay_samples), "command to ramp-model input, whole loop, samples (>= 1 used)"},
      {"controller.samples_per_set", "integer", std::to_string(c.samples_per_set), "a new command every N samples (Table 6.6: 20, 30, 40, 60)"},
      {"controller.phi_min_deg", "number", num(c.phi_min_deg), "lowest command, deg"},
      {"controller.phi_max_deg", "number", num(c.phi_max_deg), "highest command, deg"},
      {"controller.rate_max_deg_s", "number", num(c.rate_max_deg_s), "command rate limit, deg/s (0: none)"},
      {"controller.safe_deg", "number", num(c.safe_deg), "the safe state's angle (0: retracted)"},
      {"controller.static_map", "list of numbers", list(c.forward.coefficients()), "phi -> u_NL, ascending polynomial coefficients (Eq 5.19)"},
      {"controller.inverse_map", "list of numbers", list(c.inverse.coefficients()), "u_NL -> phi, its separately regressed inverse (Eq 5.23)"},
      {"controller.shock_train", "map", "", "the shock train's ARX on u_NL (Eq 5.26): y(k) = sum a_i y(k-i) + sum b_j u(k-j)"},
      {"controller.shock_train.a", "list of numbers", list(c.shock_a), "its a_i"},
      {"controller.shock_train.b", "list of numbers", list(c.shock_b), "its b_j"},
      {"controller.ramp", "map", "", "the ramp's ARX (Eq 3.2)"},
      {"controller.ramp.a", "list of numbers", list(c.ramp_a), "its a_i"},
      {"controller.ramp.b", "list of numbers", list(c.ramp_b), "its b_j"},
      {"controller.unstart", "map", "", "the unstart detector (latches the safe angle)"},
      {"controller.unstart.p1_over_tare", "number", num(c.unstart.p1_over_tare), "trip when station 1 reads above this times its tare"},
      {"controller.unstart.x_le_min_in", "number", num(c.unstart.x_le_min_in), "trip when the measured LE is upstream of this, in"},
      {"controller.unstart.debounce", "integer", std::to_string(c.unstart.debounce), "consecutive samples before it trips"},
      {"controller.state_feedback", "map", "", "variants lqr and lqg (required there): the loop model, weights, noise and the P0 schedule"},
      {sf + "delay_samples", "integer", std::to_string(f.model.delay_samples), "the command's transport delay, samples"},
      {sf + "servo", "map", "", "the servo's ARX on the angle (unit DC gain)"},
      {sf + "servo.a", "list of numbers", list(f.model.servo_a), "its a_i"},
      {sf + "servo.b", "list of numbers", list(f.model.servo_b), "its b_j"},
      {sf + "dist_tau_s", "number", num(f.model.dist_tau_s), "the throat forcing's correlation time, s"},
      {sf + "slow_tau_s", "number", num(f.model.slow_tau_s), "the slow disturbance's correlation time, s"},
      {sf + "weights", "map", "", "the LQR weights"},
      {sf + "weights.q_x", "number", num(f.weights.q_x), "on the LE error"},
      {sf + "weights.q_i", "number", num(f.weights.q_i), "on the integral state"},
      {sf + "weights.r", "number", num(f.weights.r), "on the command"},
      {sf + "noise", "map", "", "lqg: the Kalman filter's noise model"},
      {sf + "noise.meas_sigma_in", "number", num(f.noise.meas_sigma_in), "x_Meas - x_LE, rms, in"},
      {sf + "noise.phi_sigma_u", "number", num(f.noise.phi_sigma_u), "the measured angle through the static map, rms, u_NL units"},
      {sf + "noise.servo_sigma_u", "number", num(f.noise.servo_sigma_u), "process noise on the servo's states"},
      {sf + "noise.le_sigma_in", "number", num(f.noise.le_sigma_in), "process noise on the LE state"},
      {sf + "noise.slow_sigma_u", "number", num(f.noise.slow_sigma_u), "the slow disturbance's stationary rms, u_NL units"},
      {sf + "observer_pole", "number", num(f.observer_pole), "lqr: the LE observer's error pole"},
      {sf + "schedule_tau_s", "number", num(f.schedule_tau_s), "low-pass of the P0 reading and of the LE estimate that schedule the gains, s"},
      {sf + "schedule", "list of maps", "", "required: the design points, ascending p0_psia"},
      {sp + "p0_psia", "number", "", "required: the point's P0, psia"},
      {sp + "static_map", "list of numbers", "", "required: phi -> the steady LE, in (ascending coefficients), monotone on the branch"},
      {sp + "phi_min_deg", "number", "", "required: the branch's lower end, deg"},
      {sp + "phi_max_deg", "number", "", "required: its upper end, deg"},
      {sp + "le_x_in", "list of numbers", "", "required: LE positions of the lag's knots, ascending, in"},
      {sp + "le_tau_s", "list of numbers", "", "required: the LE's lag at each knot, s"},
      {sp + "dist_sigma_u", "number", num(pt.dist_sigma_u), "the input disturbance's rms at this P0, u_NL units"},
      {sf + "model_error", "map", "", "the model against the plant (robustness campaigns)"},
      {sf + "model_error.gain_scale", "number", num(f.error.gain_scale), "the believed static gain / the map's (every variant)"},
      {sf + "model_error.tau_scale", "number", num(f.error.tau_scale), "the model's tau_LE / the identified"},
      {sf + "model_error.delay_offset_samples", "integer", std::to_string(f.error.delay_offset_samples), "added to the model's delay"},
      {"design", "map", "", "written by `stc design` for the record (K_DB, observer gains, condition numbers, the model and its hash, the stc version); recomputed on load, not read", -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), "", true},
  };
}

std::pair<std::vector<double>, std::vector<double>> arx(const YamlNode& parent, const char* key,
                                                        const std::vector<double>& a0, const std::vector<double>& b0) {
  if (!parent.has(key)) return {a0, b0};
  const YamlNode n = parent.child(key);
  return {n.numbers("a", a0), n.numbers("b", b0)};
}

control::StaticPolynomial polynomial(const YamlNode& n, const char* key, const control::StaticPolynomial& fallback) {
  if (!n.has(key)) return fallback;
  try {
    return control::StaticPolynomial(n.numbers(key));
  } catch (const InputError& e) {
    n.fail(key, e.message());
  }
}

control::SchedulePoint parse_point(const YamlNode& n) {
  control::SchedulePoint p;
  p.p0_psia = n.number("p0_psia");
  if (!n.has("static_map")) n.fail("static_map", "missing; expected a list of numbers");
  p.forward = polynomial(n, "static_map", p.forward);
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

/// The `state_feedback` map of the lqr and lqg variants.
control::FeedbackConfig parse_feedback(const YamlNode& n) {
  control::FeedbackConfig f;
  f.model.delay_samples = n.integer("delay_samples", f.model.delay_samples);
  std::tie(f.model.servo_a, f.model.servo_b) = arx(n, "servo", f.model.servo_a, f.model.servo_b);
  f.model.dist_tau_s = n.number("dist_tau_s", f.model.dist_tau_s);
  f.model.slow_tau_s = n.number("slow_tau_s", f.model.slow_tau_s);
  if (n.has("weights")) {
    const YamlNode w = n.child("weights");
    f.weights.q_x = w.number("q_x", f.weights.q_x);
    f.weights.q_i = w.number("q_i", f.weights.q_i);
    f.weights.r = w.number("r", f.weights.r);
  }
  if (n.has("noise")) {
    const YamlNode v = n.child("noise");
    f.noise.slow_sigma_u = v.number("slow_sigma_u", f.noise.slow_sigma_u);
    f.noise.meas_sigma_in = v.number("meas_sigma_in", f.noise.meas_sigma_in);
    f.noise.phi_sigma_u = v.number("phi_sigma_u", f.noise.phi_sigma_u);
    f.noise.servo_sigma_u = v.number("servo_sigma_u", f.noise.servo_sigma_u);
    f.noise.le_sigma_in = v.number("le_sigma_in", f.noise.le_sigma_in);
  }
  f.observer_pole = n.number("observer_pole", f.observer_pole);
  f.schedule_tau_s = n.number("schedule_tau_s", f.schedule_tau_s);
  for (const YamlNode& pt : n.maps("schedule", "schedule points {p0_psia, static_map, phi_min_deg, phi_max_deg, le_x_in, le_tau_s}"))
    f.schedule.push_back(parse_point(pt));
  if (n.has("model_error")) {
    const YamlNode e = n.child("model_error");
    f.error.gain_scale = e.number("gain_scale", f.error.gain_scale);
    f.error.tau_scale = e.number("tau_scale", f.error.tau_scale);
    f.error.delay_offset_samples = e.integer("delay_offset_samples", f.error.delay_offset_samples);
  }
  return f;
}

}  // namespace

const Schema& controller_schema() {
  static const Schema schema("CONTROLLER.yaml", controller_fields());
  return schema;
}

control::StackConfig parse_stack_config(const YamlNode& node) {
  // Read by CONTROLLER.yaml's schema wherever the keys sit (a file's `controller:`, a scenario's inline
  // `controller.stack:`).
  const YamlNode n = node.with_schema(&controller_schema(), "controller");
  n.check_keys();
  control::StackConfig c;
  const std::string variant = n.choice("variant");
  c.variant = variant == "literal" ? control::StackVariant::literal
              : variant == "lqr"   ? control::StackVariant::lqr
              : variant == "lqg"   ? control::StackVariant::lqg
                                   : control::StackVariant::rig;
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
  c.forward = polynomial(n, "static_map", c.forward);
  c.inverse = polynomial(n, "inverse_map", c.inverse);
  std::tie(c.shock_a, c.shock_b) = arx(n, "shock_train", c.shock_a, c.shock_b);
  std::tie(c.ramp_a, c.ramp_b) = arx(n, "ramp", c.ramp_a, c.ramp_b);
  if (n.has("unstart")) {
    const YamlNode u = n.child("unstart");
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
  const YamlNode root = YamlNode::load_file(path, &controller_schema());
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
