// CONTROLLER.yaml read and written (scenarios/controller_file.hpp): its keys bound once to the StackConfig,
// FeedbackConfig and SchedulePoint members (scenarios/bound_keys.hpp) for the schema, the reader and the writer; a
// stack built on load checks the whole configuration, its refusal located at the map that holds the keys.
#include "scenarios/controller_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/format.hpp"
#include "scenarios/bound_keys.hpp"
#include "stc_version.hpp"

namespace stc::scenario {
namespace {

std::string num(double v) { return format_shortest(v); }

void emit_list(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << num(x);
  e << YAML::EndSeq;
}

using control::FeedbackConfig;
using control::SchedulePoint;
using control::StackConfig;

/// CONTROLLER.yaml's `controller` map (variant and state_feedback apart), in the order `stc design` writes it.
const std::vector<Bound<StackConfig>>& stack_keys() {
  static const std::vector<Bound<StackConfig>> k = {
      {.path = "estimator", .help = "the leading-edge method the stack measures with (a `stc measure` method name)", .text = [](StackConfig& c) -> std::string& { return c.estimator; }},
      {.path = "ki", .help = "integral gain per sample, u_NL units (Table 6.1: 0.005, 0.0075, 0.01)", .number = [](StackConfig& c) -> double& { return c.ki; }},
      {.path = "delay_samples", .help = "command to ramp-model input, whole loop, samples (>= 1 used)", .integer = [](StackConfig& c) -> int& { return c.delay_samples; }},
      {.path = "samples_per_set", .help = "a new command every N samples (Table 6.6: 20, 30, 40, 60)", .integer = [](StackConfig& c) -> int& { return c.samples_per_set; }},
      {.path = "phi_min_deg", .help = "lowest command, deg", .number = [](StackConfig& c) -> double& { return c.phi_min_deg; }},
      {.path = "phi_max_deg", .help = "highest command, deg", .number = [](StackConfig& c) -> double& { return c.phi_max_deg; }},
      {.path = "rate_max_deg_s", .help = "command rate limit, deg/s (0: none)", .number = [](StackConfig& c) -> double& { return c.rate_max_deg_s; }},
      {.path = "safe_deg", .help = "the safe state's angle (0: retracted)", .number = [](StackConfig& c) -> double& { return c.safe_deg; }},
      {.path = "static_map", .help = "phi -> u_NL, ascending polynomial coefficients (Eq 5.19)", .polynomial = [](StackConfig& c) -> control::StaticPolynomial& { return c.forward; }},
      {.path = "inverse_map", .help = "u_NL -> phi, its separately regressed inverse (Eq 5.23)", .polynomial = [](StackConfig& c) -> control::StaticPolynomial& { return c.inverse; }},
      {.path = "shock_train.a", .help = "its a_i", .list = [](StackConfig& c) -> std::vector<double>& { return c.shock_a; }},
      {.path = "shock_train.b", .help = "its b_j", .list = [](StackConfig& c) -> std::vector<double>& { return c.shock_b; }},
      {.path = "ramp.a", .help = "its a_i", .list = [](StackConfig& c) -> std::vector<double>& { return c.ramp_a; }},
      {.path = "ramp.b", .help = "its b_j", .list = [](StackConfig& c) -> std::vector<double>& { return c.ramp_b; }},
      {.path = "unstart.p1_over_tare", .help = "trip when station 1 reads above this times its tare", .number = [](StackConfig& c) -> double& { return c.unstart.p1_over_tare; }},
      {.path = "unstart.x_le_min_in", .help = "trip when the measured LE is upstream of this, in", .number = [](StackConfig& c) -> double& { return c.unstart.x_le_min_in; }},
      {.path = "unstart.debounce", .help = "consecutive samples before it trips", .integer = [](StackConfig& c) -> int& { return c.unstart.debounce; }},
  };
  return k;
}

/// The `state_feedback` map of the lqr and lqg variants (the schedule apart).
const std::vector<Bound<FeedbackConfig>>& feedback_keys() {
  static const std::vector<Bound<FeedbackConfig>> k = {
      {.path = "delay_samples", .help = "the command's transport delay, samples", .integer = [](FeedbackConfig& f) -> int& { return f.model.delay_samples; }},
      {.path = "servo.a", .help = "its a_i", .list = [](FeedbackConfig& f) -> std::vector<double>& { return f.model.servo_a; }},
      {.path = "servo.b", .help = "its b_j", .list = [](FeedbackConfig& f) -> std::vector<double>& { return f.model.servo_b; }},
      {.path = "dist_tau_s", .help = "the throat forcing's correlation time, s", .number = [](FeedbackConfig& f) -> double& { return f.model.dist_tau_s; }},
      {.path = "slow_tau_s", .help = "the slow disturbance's correlation time, s", .number = [](FeedbackConfig& f) -> double& { return f.model.slow_tau_s; }},
      {.path = "weights.q_x", .help = "on the LE error", .number = [](FeedbackConfig& f) -> double& { return f.weights.q_x; }},
      {.path = "weights.q_i", .help = "on the integral state", .number = [](FeedbackConfig& f) -> double& { return f.weights.q_i; }},
      {.path = "weights.r", .help = "on the command", .number = [](FeedbackConfig& f) -> double& { return f.weights.r; }},
      {.path = "noise.meas_sigma_in", .help = "x_Meas - x_LE, rms, in", .number = [](FeedbackConfig& f) -> double& { return f.noise.meas_sigma_in; }},
      {.path = "noise.phi_sigma_u", .help = "the measured angle through the static map, rms, u_NL units", .number = [](FeedbackConfig& f) -> double& { return f.noise.phi_sigma_u; }},
      {.path = "noise.servo_sigma_u", .help = "process noise on the servo's states", .number = [](FeedbackConfig& f) -> double& { return f.noise.servo_sigma_u; }},
      {.path = "noise.le_sigma_in", .help = "process noise on the LE state", .number = [](FeedbackConfig& f) -> double& { return f.noise.le_sigma_in; }},
      {.path = "noise.slow_sigma_u", .help = "the slow disturbance's stationary rms, u_NL units", .number = [](FeedbackConfig& f) -> double& { return f.noise.slow_sigma_u; }},
      {.path = "observer_pole", .help = "lqr: the LE observer's error pole", .number = [](FeedbackConfig& f) -> double& { return f.observer_pole; }},
      {.path = "windup_in", .help = "the integral freezes while a limit holds the wanted command back by more than this, u_NL units (0: at every clip)", .number = [](FeedbackConfig& f) -> double& { return f.windup_in; }},
      {.path = "schedule_tau_s", .help = "low-pass of the P0 reading and of the LE estimate that schedule the gains, s", .number = [](FeedbackConfig& f) -> double& { return f.schedule_tau_s; }},
      {.path = "model_error.gain_scale", .help = "the believed static gain / the map's (every variant)", .number = [](FeedbackConfig& f) -> double& { return f.error.gain_scale; }},
      {.path = "model_error.tau_scale", .help = "the model's tau_LE / the identified", .number = [](FeedbackConfig& f) -> double& { return f.error.tau_scale; }},
      {.path = "model_error.delay_offset_samples", .help = "added to the model's delay", .integer = [](FeedbackConfig& f) -> int& { return f.error.delay_offset_samples; }},
      {.path = "governor.enabled", .help = "lqg: the constraint layer that keeps the predicted LE downstream of x_min_in", .boolean = [](FeedbackConfig& f) -> bool& { return f.governor.enabled; }},
      {.path = "governor.x_min_in", .help = "the LE limit in x_Meas's frame (station 1 plus the method's bias), in", .number = [](FeedbackConfig& f) -> double& { return f.governor.x_min_in; }},
      {.path = "governor.probability", .help = "the allowed probability of the LE upstream of x_min_in at each predicted sample", .number = [](FeedbackConfig& f) -> double& { return f.governor.probability; }},
      {.path = "governor.horizon_samples", .help = "how far the prediction looks, samples", .integer = [](FeedbackConfig& f) -> int& { return f.governor.horizon_samples; }},
      {.path = "governor.stride_samples", .help = "the predicted samples checked: every N-th after the delay", .integer = [](FeedbackConfig& f) -> int& { return f.governor.stride_samples; }},
  };
  return k;
}

/// One design point of `state_feedback.schedule`.
const std::vector<Bound<SchedulePoint>>& point_keys() {
  static const std::vector<Bound<SchedulePoint>> k = {
      {.path = "p0_psia", .help = "the point's P0, psia", .number = [](SchedulePoint& p) -> double& { return p.p0_psia; }, .required = true},
      {.path = "static_map", .help = "phi -> the steady LE, in (ascending coefficients), monotone on the branch", .polynomial = [](SchedulePoint& p) -> control::StaticPolynomial& { return p.forward; }, .required = true},
      {.path = "phi_min_deg", .help = "the branch's lower end, deg", .number = [](SchedulePoint& p) -> double& { return p.phi_min_deg; }, .required = true},
      {.path = "phi_max_deg", .help = "its upper end, deg", .number = [](SchedulePoint& p) -> double& { return p.phi_max_deg; }, .required = true},
      {.path = "le_x_in", .help = "LE positions of the lag's knots, ascending, in", .list = [](SchedulePoint& p) -> std::vector<double>& { return p.le_x_in; }, .required = true},
      {.path = "le_tau_s", .help = "the LE's lag at each knot, s", .list = [](SchedulePoint& p) -> std::vector<double>& { return p.le_tau_s; }, .required = true},
      {.path = "dist_sigma_u", .help = "the input disturbance's rms at this P0, u_NL units", .number = [](SchedulePoint& p) -> double& { return p.dist_sigma_u; }},
  };
  return k;
}

std::vector<Field> controller_fields() {
  std::vector<Field> f = {
      {"controller", "map", "", "the control stack (required)"},
      {"controller.variant", "rig | literal | lqr | lqg", "rig", "rig: Ch VI's loop as the rig ran it; literal: the dissertation's equations as printed; lqr, lqg: the scheduled state feedback beyond the rig (docs/formats/controller.md)"},
  };
  const auto add = [&f](std::vector<Field> more) { f.insert(f.end(), more.begin(), more.end()); };
  add(bound_fields("controller.", stack_keys(), StackConfig{}));
  f.push_back({"controller.state_feedback", "map", "", "variants lqr and lqg (required there): the loop model, weights, noise and the P0 schedule"});
  add(bound_fields("controller.state_feedback.", feedback_keys(), FeedbackConfig{}));
  f.push_back({"controller.state_feedback.schedule", "list of maps", "", "required: the design points, ascending p0_psia"});
  add(bound_fields("controller.state_feedback.schedule[].", point_keys(), SchedulePoint{}));
  insert_maps(f, {{"controller.shock_train", "the shock train's ARX on u_NL (Eq 5.26): y(k) = sum a_i y(k-i) + sum b_j u(k-j)"},
                  {"controller.ramp", "the ramp's ARX (Eq 3.2)"},
                  {"controller.unstart", "the unstart detector (latches the safe angle)"},
                  {"controller.state_feedback.servo", "the servo's ARX on the angle (unit DC gain)"},
                  {"controller.state_feedback.weights", "the LQR weights"},
                  {"controller.state_feedback.noise", "lqg: the Kalman filter's noise model"},
                  {"controller.state_feedback.model_error", "the model against the plant (robustness campaigns)"},
                  {"controller.state_feedback.governor", "lqg: the constraint layer (a reference governor on the filter's covariance)"}});
  f.push_back({"design", "map", "", "written by `stc design` for the record (K_DB, observer gains, condition numbers, the model and its hash, the stc version); recomputed on load, not read", -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), "", true});
  return f;
}

control::SchedulePoint parse_point(const YamlNode& n) {
  control::SchedulePoint p;
  read_bound(n, point_keys(), p);
  try {
    control::check_point(p);
  } catch (const InputError& e) {
    n.fail(e.param(), e.message());
  }
  return p;
}

control::FeedbackConfig parse_feedback(const YamlNode& n) {
  control::FeedbackConfig f;
  read_bound(n, feedback_keys(), f);
  for (const YamlNode& pt : n.maps("schedule", "schedule points {p0_psia, static_map, phi_min_deg, phi_max_deg, le_x_in, le_tau_s}"))
    f.schedule.push_back(parse_point(pt));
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
  read_bound(n, stack_keys(), c);
  if (n.has("state_feedback")) c.feedback = parse_feedback(n.child("state_feedback"));
  // The stack checks every range (and that the models give controllable, observable designs); report its
  // refusal at the key it names where the file has one, else at the map that holds the keys.
  try {
    // The template method's template is the scenario's (measurement.template), checked where the scenario is
    // read; the file's own check stands in the plain rise method for it.
    control::StackConfig checked = c;
    if (checked.estimator == "template" && !checked.measure.le_template) checked.estimator = "rise_50";
    const control::ControlStack check(checked, nullptr);
  } catch (const InputError& e) {
    n.fail(e.param(), e.message());
  }
  return c;
}

control::StackConfig read_controller_file(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path, &controller_schema(), "controller");
  return parse_stack_config(root.child("controller"));
}

void write_controller_file(const std::string& path, const control::StackConfig& c, const control::ControlStack& s,
                           const DesignRecord& rec) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "variant" << YAML::Value << control::variant_name(c.variant);
  write_bound(e, stack_keys(), c);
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
  AtomicFile f(path);
  f.stream() << "# Control stack configuration, written by stc design (controller/stack/control_stack.hpp).\n"
             << "# The gains under `design` are recomputed from the models on load.\n"
             << e.c_str() << "\n";
  f.commit();
}

}  // namespace stc::scenario
