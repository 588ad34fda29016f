// The shock-fitted solver (sim/flow/fitted_flow.hpp) and make_flow_solver(): formation checked after each advance, a
// swallow root answered by a CVODE restart with the duct supersonic; wall pressures from the exact upstream flow ahead
// of the shock and interpolated between the nodes behind it; the truth cached per state.
#include "sim/flow/fitted_flow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/units.hpp"
#include "sim/flow/captured_flow.hpp"
#include "sim/flow/interpolate.hpp"
#include "sim/flow/make_flow_solver.hpp"
#include "sim/flow/solver_support.hpp"
#include "sim/flow/tare_profile.hpp"
#include "sim/gas/isentropic.hpp"

namespace stc::sim {

std::unique_ptr<FlowSolver> make_flow_solver(const FlowConfig& config) {
  if (config.solver == SolverKind::captured) return std::make_unique<CapturedFlow>(config);
  return std::make_unique<FittedFlow>(config);
}

IntegratorOptions FittedFlow::default_options() {
  IntegratorOptions o = CapturedFlow::default_options();
  // The smooth RHS keeps the Newton matrix good for long: set it up again only when γ = h·l0 has changed
  // by 100 % (CVODE's default 30 % made the set-ups the largest cost under noise; docs/physics.md §8b).
  o.delta_gamma_max_lsetup = 1.0;
  return o;
}

FittedFlow::FittedFlow(const FlowConfig& config, const IntegratorOptions& options)
    : cfg_((validate(config), config)), rhs_(cfg_), opts_(options) {
  opts_.rtol = cfg_.fitted.rtol;
  opts_.atol = cfg_.atol;
}

FittedFlow::~FittedFlow() = default;

void FittedFlow::set_inputs(const FlowInputs* inputs) {
  inputs_ = inputs;
  rhs_.set_inputs(inputs);
}

void FittedFlow::reset(const OperatingPoint& op) {
  validate_operating_point(op);
  if (inputs_ == nullptr) throw std::logic_error("FittedFlow::reset: no inputs set");
  op_ = op;
  const double l_ref_m = units::in_to_m(rhs_.x_in(1.0));
  const Scales sc = Scales::from(op.p0_psia, op.t0_R, l_ref_m);
  rhs_.set_operating_point(sc, op.p0_psia, op.t0_R);
  // CVODE counts in solver units; the options are fixed when the first integration starts.
  opts_.max_step = cfg_.max_step_s / sc.t_ref_s;
  rhs_.set_outlet_mode(OutletMode::supersonic);
  const double cf = rhs_.friction_coefficient(op.p0_psia);
  a_swallow_ = sim::swallow_area_ratio(cfg_, cf);

  // The started tare flow: the chamber at P0, no train; the parked cells hold the state a train would
  // start from, so that the state vector is always physical.
  std::vector<double> y(rhs_.size());
  y[FittedRhs::kChamber] = 1.0;
  y[static_cast<std::size_t>(rhs_.tank_index())] = sc.p_nd(cfg_.volumes.tank_p_initial_psia);
  rhs_.form_train(0.0, y.data(), cfg_.fitted.form_offset_in);
  station_mach_.fill(rhs_.upstream().exit_mach());
  sample_mach_.fill(rhs_.upstream().exit_mach());
  restart_integrator(0.0, y);
  integration_.forget_history();  // a new run: not the statistics of the last
}

bool FittedFlow::diagnose() const {
  if (!diag_valid_) {
    diag_ok_ = rhs_.evaluate_for_diagnostics(integration_->time(), integration_->state().data()) ==
               RhsStatus::ok;
    diag_valid_ = true;
  }
  return diag_ok_;
}

void FittedFlow::restart_here() {
  invalidate();
  integration_.restart_here();
}

void FittedFlow::restart_integrator(double t_nd, const std::vector<double>& y) {
  invalidate();
  integration_.start(rhs_, opts_, t_nd, y);
}

void FittedFlow::advance_to(double t_s, double t_stop_s) {
  if (!integration_) throw std::logic_error("FittedFlow::advance_to before reset");
  const Scales& sc = rhs_.scales();
  invalidate();
  while (true) {
    const double reached = advance_in_seconds(*integration_, sc, t_s, t_stop_s);
    if (!integration_->root_found()) break;
    // The shock reached the hinge: swallowed. The duct is supersonic to the hinge from here on.
    rhs_.set_outlet_mode(OutletMode::supersonic);
    const std::vector<double> y(integration_->state().begin(), integration_->state().end());
    restart_integrator(sc.time_nd(reached), y);
    if (reached >= t_s) break;
  }
  update_outlet_mode(t_s);
}

void FittedFlow::update_outlet_mode(double t_s) {
  if (rhs_.outlet_mode() != OutletMode::supersonic) return;
  // Formation, as in the captured solver: the 2-D ramp shock (φ ≥ φ_form) and a throat too small for the
  // flow behind a normal shock at the hinge. The shock then enters at the hinge and runs upstream.
  const double phi = inputs_->phi_deg(t_s);
  const bool too_small = rhs_.ramp_area_ratio(phi, 0.0, inputs_->p0_set_psia(t_s)) < a_swallow_;
  if (!(phi >= cfg_.ramp.phi_form_deg && too_small)) return;
  std::vector<double> y(integration_->state().begin(), integration_->state().end());
  rhs_.set_outlet_mode(OutletMode::choked);
  rhs_.form_train(integration_->time(), y.data(), cfg_.fitted.form_offset_in);
  restart_integrator(integration_->time(), y);
}

void FittedFlow::restart() {
  if (!integration_) return;
  update_outlet_mode(time_s());
  restart_here();
}

FlowSnapshot FittedFlow::snapshot() const {
  return integration_.snapshot(op_, rhs_.scales(), static_cast<int>(rhs_.outlet_mode()), "FittedFlow");
}

void FittedFlow::restore(const FlowSnapshot& snap) {
  if (snap.y.size() != rhs_.size())
    throw std::invalid_argument("FittedFlow::restore: snapshot of a different solver or grid");
  reset(snap.op);
  rhs_.set_outlet_mode(static_cast<OutletMode>(snap.outlet_mode));
  restart_integrator(rhs_.scales().time_nd(snap.t_s), snap.y);
  integration_.forget_history();
}

double FittedFlow::time_s() const { return integration_.time_s(rhs_.scales()); }

IntegratorStats FittedFlow::stats() const { return integration_.stats(); }

FlowTruth FittedFlow::truth() const {
  FlowTruth tr;
  if (!integration_) return tr;
  if (truth_valid_) return truth_cache_;
  const Scales& sc = rhs_.scales();
  const double* y = integration_->state().data();
  const double t = integration_->time();
  tr.t_s = time_s();
  if (!diagnose())
    throw std::runtime_error("flow state is not physical at t = " + std::to_string(tr.t_s) + " s");
  const auto& d = rhs_.diagnostics();
  tr.mdot_in_kg_s = sc.mdot_kg_s(d.mdot_in);
  tr.mdot_out_kg_s = sc.mdot_kg_s(d.mdot_out);
  tr.mdot_bleed_kg_s = sc.mdot_kg_s(d.mdot_bleed);
  tr.a_eff = d.a_eff;
  tr.p0_psia = sc.p_psia(y[FittedRhs::kChamber]);
  tr.p_tank_psia = sc.p_psia(y[static_cast<std::size_t>(rhs_.tank_index())]);
  const bool formed = rhs_.outlet_mode() == OutletMode::choked;
  const double x_s = formed ? y[FittedRhs::kShock] : rhs_.x_hinge();

  // Wall pressures: the exact upstream flow ahead of the shock, the nodes behind it.
  std::array<double, kStations> xs{};
  std::array<euler::Prim, kStations> up{};
  std::size_t n_up = 0;  // the stations ahead of the shock (ascending x)
  for (std::size_t s = 0; s < kStations; ++s) {
    xs[s] = rhs_.nondim(kStationX_in[s]);
    if (!formed || xs[s] < x_s) n_up = s + 1;
  }
  rhs_.upstream_states(t, y, xs.data(), n_up, up.data(), station_mach_.data());
  for (std::size_t s = 0; s < kStations; ++s)
    tr.p_station_psia[s] = sc.p_psia(s < n_up ? up[s].p : pressure_behind_shock(y, xs[s]));
  tr.p_bp_psia = tr.p_station_psia[kBackPressureStation];
  tr.x_le_in = rhs_.x_in(x_s);
  tr.formed = formed;
  // Unstarted: the leading edge has left the duct (PHYSICS: x_LE < 0.5 in). A train whose LE sits between the
  // entry and station 1 (2.57 in) raises p_1 above its tare but is still started, so p_1 is not a criterion.
  tr.unstarted = formed && tr.x_le_in < 0.5;
  truth_cache_ = tr;
  truth_valid_ = true;
  return tr;
}

double FittedFlow::pressure_behind_shock(const double* y, double x) const {
  const auto& d = rhs_.diagnostics();
  const int n = rhs_.cells();
  const double x_s = y[FittedRhs::kShock], x_h = rhs_.x_hinge();
  // Node k: −1 the post-jump state at x_s, 0 … n−1 the cell centres, n the outlet at the hinge.
  auto node_x = [&](int k) { return k < 0 ? x_s : (k >= n ? x_h : rhs_.cell_x(y, k)); };
  auto node_p = [&](int k) { return k < 0 ? d.post.p : (k >= n ? d.outlet.p : rhs_.primitive(y, k).p); };
  if (!(x >= x_s)) return d.post.p;
  if (x >= x_h) return d.outlet.p;
  // The last node at or before x: the centres sit at ξ = (j + ½)/n; corrected against the nodes' own
  // positions so that rounding picks the same pair a search would.
  int k = static_cast<int>(std::floor((x - x_s) / (x_h - x_s) * n - 0.5));
  k = std::clamp(k, -1, n - 1);
  while (k + 1 <= n && node_x(k + 1) <= x) ++k;
  while (k > -1 && node_x(k) > x) --k;
  if (k >= n) return d.outlet.p;
  const double xa = node_x(k), xb = node_x(k + 1);
  const double w = (x - xa) / (xb - xa);
  return (1.0 - w) * node_p(k) + w * node_p(k + 1);
}

double FittedFlow::core_sample(std::span<const double, kStations> x_in, std::span<double, kStations> p_psia) const {
  if (!integration_) throw std::logic_error("FittedFlow::core_sample before reset");
  const Scales& sc = rhs_.scales();
  const double* y = integration_->state().data();
  const double t = integration_->time();
  if (!diagnose())
    throw std::runtime_error("flow state is not physical at t = " + std::to_string(time_s()) + " s");
  const bool formed = rhs_.outlet_mode() == OutletMode::choked;
  const double x_s = formed ? y[FittedRhs::kShock] : rhs_.x_hinge();
  std::array<double, kStations> xs{};
  std::array<euler::Prim, kStations> up{};
  std::size_t n_up = 0;  // the positions ahead of the shock (they are ascending)
  for (std::size_t s = 0; s < kStations; ++s) {
    xs[s] = rhs_.nondim(x_in[s]);
    if (!formed || xs[s] < x_s) n_up = s + 1;
  }
  rhs_.upstream_states(t, y, xs.data(), n_up, up.data(), sample_mach_.data());
  for (std::size_t s = 0; s < kStations; ++s)
    p_psia[s] = sc.p_psia(s < n_up ? up[s].p : pressure_behind_shock(y, xs[s]));
  // q₁ of the core at the shock's foot: the pre-jump state (at the hinge without a train).
  const euler::Prim q1 = formed ? rhs_.diagnostics().pre : rhs_.upstream_state(t, y, rhs_.x_hinge());
  const double m1 = q1.u / euler::sound_speed(q1, cfg_.gamma);
  return sc.p_psia(0.5 * cfg_.gamma * q1.p * m1 * m1);
}

FlowProfile FittedFlow::profile() const {
  FlowProfile pr;
  if (!integration_) return pr;
  const Scales& sc = rhs_.scales();
  const double* y = integration_->state().data();
  const double t = integration_->time();
  const double g = cfg_.gamma;
  const bool formed = rhs_.outlet_mode() == OutletMode::choked;
  const double x_s = formed ? y[FittedRhs::kShock] : rhs_.x_hinge();
  auto push = [&](double x_nd, const euler::Prim& q) {
    pr.x_in.push_back(rhs_.x_in(x_nd));
    pr.p_psia.push_back(sc.p_psia(q.p));
    pr.mach.push_back(q.u / euler::sound_speed(q, g));
    pr.rho_kg_m3.push_back(q.rho * sc.rho_ref);
    pr.u_m_s.push_back(q.u * sc.a_ref);
  };
  // Upstream every 0.5 in from the nozzle throat (the converging part is the chamber's business here), and
  // the pre-shock state at x_s itself.
  std::vector<double> xs;
  for (double x_in = cfg_.geometry.x_throat_in; rhs_.nondim(x_in) < x_s; x_in += 0.5) xs.push_back(rhs_.nondim(x_in));
  xs.push_back(x_s);
  std::vector<euler::Prim> up(xs.size());
  rhs_.upstream_states(t, y, xs.data(), xs.size(), up.data());
  for (std::size_t k = 0; k < up.size(); ++k) push(xs[k], up[k]);
  if (formed) {
    if (diagnose()) push(x_s, rhs_.diagnostics().post);
    for (int j = 0; j < rhs_.cells(); ++j) push(rhs_.cell_x(y, j), rhs_.primitive(y, j));
  }
  return pr;
}

}  // namespace stc::sim
