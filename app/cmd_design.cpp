// `stc design`: the Ch VI controller from an identified model (Eq 6.8–6.32) — the open loop of the ramp and
// the shock train, its controllability and observability, the deadbeat gain K_DB (Ackermann) and the two
// deadbeat observers L_s, L_r — written as CONTROLLER.yaml for the control stack.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/report.hpp"
#include "controller/design/state_space.hpp"
#include "core/error.hpp"
#include "scenarios/controller_file.hpp"
#include "scenarios/model_file.hpp"

namespace stc::app {
namespace {

struct DesignArgs {
  std::string model, ramp, out, variant = "rig", estimator = "rise_50";
  double ki = control::StackConfig{}.ki;
  int delay = control::StackConfig{}.delay_samples;
  int per_set = 1;
  double phi_min_deg = NAN, phi_max_deg = NAN;  // NaN: the model's static input range, else 9 / 21 (Table 3.x)
  bool json = false;
};

/// The linear ARX part of a model file as (a, b) of y(k) = Σ a_i y(k−i) + Σ b_j u(k−j).
void arx_of(const scenario::ModelFile& m, std::vector<double>& a, std::vector<double>& b, const char* param) {
  a.clear();
  b.clear();
  for (std::size_t i = 0; i < m.terms.size(); ++i) {
    const auto& t = m.terms[i];
    if (!t.linear() || t.factors().size() != 1)
      throw InputError(param, "term '" + t.name() + "' is not linear; expected an ARX model (the Ch VI design is linear)");
    const auto& f = t.factors().front();
    if (f.signal == control::Signal::input && f.lag == 0)
      throw InputError(param, "term 'u(k)' is a direct feedthrough; expected input lags >= 1");
    auto& v = f.signal == control::Signal::output ? a : b;
    if (v.size() < static_cast<std::size_t>(f.lag)) v.resize(static_cast<std::size_t>(f.lag), 0.0);
    v[static_cast<std::size_t>(f.lag - 1)] = m.coefficients[i];
  }
  if (a.size() > 2 || b.size() > 2)
    throw InputError(param, "has lags beyond 2; expected a second-order ARX (Eq 5.24-5.26 are ARX(2,2,1))");
}

}  // namespace

void add_design_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("design", "the Ch VI controller from an identified model: K_DB, the deadbeat "
                                           "observers, CONTROLLER.yaml");
  auto a = std::make_shared<DesignArgs>();
  cmd->add_option("--model", a->model, "MODEL.yaml of the shock train (stc identify --input phi_meas)")->required();
  cmd->add_option("--ramp", a->ramp, "MODEL.yaml of the ramp (default: Eq 3.2)");
  cmd->add_option("--variant", a->variant, "rig (the integral loop, observers logged) or literal (Fig 6.1)")
      ->check(CLI::IsMember({"rig", "literal"}))->capture_default_str();
  cmd->add_option("--ki", a->ki, "integral gain per sample (Table 6.1)")->capture_default_str();
  cmd->add_option("--delay-samples", a->delay, "command to ramp-model input delay")->capture_default_str();
  cmd->add_option("--samples-per-set", a->per_set, "commands issued every N samples (Table 6.6)")->capture_default_str();
  cmd->add_option("--estimator", a->estimator, "the LE measurement method")->capture_default_str();
  cmd->add_option("--phi-min-deg", a->phi_min_deg, "lowest command (default: the model's static input range, "
                                                   "else 9)");
  cmd->add_option("--phi-max-deg", a->phi_max_deg, "highest command (default: the model's static input range, "
                                                   "else 21)");
  cmd->add_option("-o,--output", a->out, "CONTROLLER.yaml to write")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] {
    const scenario::ModelFile m = scenario::read_model_file(a->model);
    control::StackConfig c;
    c.variant = a->variant == "literal" ? control::StackVariant::literal : control::StackVariant::rig;
    c.estimator = a->estimator;
    c.ki = a->ki;
    c.delay_samples = a->delay;
    c.samples_per_set = a->per_set;
    // A map fitted on a branch (stc plant static-map --fit) says where the loop may command.
    const bool ranged = m.static_input_max > m.static_input_min;
    c.phi_min_deg = std::isfinite(a->phi_min_deg) ? a->phi_min_deg : ranged ? m.static_input_min : 9.0;
    c.phi_max_deg = std::isfinite(a->phi_max_deg) ? a->phi_max_deg : ranged ? m.static_input_max : 21.0;
    c.forward = control::StaticPolynomial(m.static_coefficients);
    c.inverse = control::StaticPolynomial(m.inverse_coefficients);
    arx_of(m, c.shock_a, c.shock_b, "model");
    if (!a->ramp.empty()) {
      const scenario::ModelFile r = scenario::read_model_file(a->ramp);
      arx_of(r, c.ramp_a, c.ramp_b, "ramp");
    }
    const control::ControlStack stack(c, nullptr);  // validates and designs
    const control::StateSpace shock = control::companion_from_arx(c.shock_a, c.shock_b);
    const control::StateSpace ramp = control::companion_from_arx(c.ramp_a, c.ramp_b);
    scenario::DesignRecord rec;
    rec.model_path = a->model;
    rec.model_hash = scenario::file_hash(a->model);
    rec.controllability_cond = control::condition_number(control::controllability_matrix(control::series(ramp, shock)));
    rec.observability_cond_shock = control::condition_number(control::observability_matrix(shock));
    rec.observability_cond_ramp = control::condition_number(control::observability_matrix(ramp));
    scenario::write_controller_file(a->out, c, stack, rec);
    Report r;
    r.add("output", a->out);
    r.add("variant", a->variant);
    for (int i = 0; i < 4; ++i) r.add("k_db_" + std::to_string(i + 1), stack.k_db()(i));
    for (int i = 0; i < 2; ++i) r.add("l_s_" + std::to_string(i + 1), stack.l_s()(i));
    for (int i = 0; i < 2; ++i) r.add("l_r_" + std::to_string(i + 1), stack.l_r()(i));
    r.add("controllability_condition", rec.controllability_cond);
    r.add("observability_condition_shock_train", rec.observability_cond_shock);
    r.add("observability_condition_ramp", rec.observability_cond_ramp);
    r.add("ki", c.ki);
    r.print(std::cout, a->json);
  });
}

}  // namespace stc::app
