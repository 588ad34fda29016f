// The shock-capturing solver (sim/flow/captured_flow.hpp): reset to the started tare flow, the outlet switched between
// supersonic and choked after each advance (with a CVODE restart), and the truth read off the cells, the LE by the
// steepest compression within 3 in before the first supersonic → subsonic crossing (sim/flow/leading_edge.hpp).
#include "sim/flow/captured_flow.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/units.hpp"
#include "sim/flow/interpolate.hpp"
#include "sim/flow/leading_edge.hpp"
#include "sim/flow/solver_support.hpp"
#include "sim/flow/tare_profile.hpp"
#include "sim/gas/isentropic.hpp"

namespace stc::sim {

IntegratorOptions CapturedFlow::default_options() {
  IntegratorOptions o;
  o.rtol = 1e-4;
  o.atol = 1e-6;
  o.max_order = 2;
  o.lsetup_frequency = 50;
  o.jac_eval_frequency = 200;
  return o;
}

CapturedFlow::CapturedFlow(const FlowConfig& config, const IntegratorOptions& options)
    : cfg_((validate(config), config)), rhs_(cfg_, Geometry(cfg_)), opts_(options) {
  opts_.rtol = cfg_.rtol;
  opts_.atol = cfg_.atol;
  scratch_.resize(rhs_.size());
}

CapturedFlow::~CapturedFlow() = default;

void CapturedFlow::set_inputs(const FlowInputs* inputs) { inputs_ = inputs; rhs_.set_inputs(inputs); }

FlowSnapshot CapturedFlow::snapshot() const {
  return integration_.snapshot(op_, rhs_.scales(), static_cast<int>(rhs_.outlet_mode()), "CapturedFlow");
}

void CapturedFlow::restore(const FlowSnapshot& snap) {
  if (snap.y.size() != rhs_.size())
    throw std::invalid_argument("CapturedFlow::restore: snapshot of a different grid");
  reset(snap.op);  // scales, swallow limit, tare reference
  rhs_.set_outlet_mode(static_cast<OutletMode>(snap.outlet_mode));
  restart_integrator(rhs_.scales().time_nd(snap.t_s), snap.y);
  integration_.forget_history();
}

void CapturedFlow::reset(const OperatingPoint& op) {
  validate_operating_point(op);
  if (inputs_ == nullptr) throw std::logic_error("CapturedFlow::reset: no inputs set");
  op_ = op;
  const Geometry& geo = rhs_.geometry();
  const Scales sc = Scales::from(op.p0_psia, op.t0_R, geo.length_ref_m());
  rhs_.set_operating_point(sc, op.p0_psia, op.t0_R);
  rhs_.set_outlet_mode(OutletMode::supersonic);
  opts_.max_step = cfg_.max_step_s / sc.t_ref_s;  // solver units; fixed when the first integration starts

  // Started tare flow: isentropic nozzle + Fanno duct at the friction of the operating point.
  const double cf = rhs_.friction_coefficient(op.p0_psia);
  const double g = cfg_.gamma;
  std::vector<double> y(rhs_.size());
  y[FlowRhs::kChamber] = 1.0;
  for (int i = 0; i < geo.cells(); ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const double x = geo.x_in(geo.x_cell()[ii]);
    const double m = tare_mach(cfg_, cf, x);
    const double p = tare_p_over_p0(cfg_, cf, x);
    const double t = gas::t_t0(m, g);
    const double rho = p / t, u = m * std::sqrt(g * t);
    const double a = geo.area_cell()[ii];
    double* c = y.data() + rhs_.cell_offset(i);
    c[0] = a * rho;
    c[1] = a * rho * u;
    c[2] = a * (p / (g - 1.0) + 0.5 * rho * u * u);
  }
  y[static_cast<std::size_t>(rhs_.tank_index())] = sc.p_nd(cfg_.volumes.tank_p_initial_psia);

  a_swallow_ = sim::swallow_area_ratio(cfg_, cf);
  restart_integrator(0.0, y);
  integration_.forget_history();  // a new run: not the statistics of the last
}

void CapturedFlow::restart_here() {
  integration_.restart_here();
}

void CapturedFlow::restart_integrator(double t_nd, const std::vector<double>& y) {
  integration_.start(rhs_, opts_, t_nd, y);
}

void CapturedFlow::advance_to(double t_s, double t_stop_s) {
  if (!integration_) throw std::logic_error("CapturedFlow::advance_to before reset");
  advance_in_seconds(*integration_, rhs_.scales(), t_s, t_stop_s);
  update_outlet_mode(t_s);
}

void CapturedFlow::impose_exit_pressure(double p_psia) {
  if (!integration_) throw std::logic_error("CapturedFlow::impose_exit_pressure before reset");
  rhs_.set_exit_pressure(rhs_.scales().p_nd(p_psia));
  rhs_.set_outlet_mode(OutletMode::fixed_pressure);
  restart_here();
}

void CapturedFlow::update_outlet_mode(double t_s) {
  if (rhs_.outlet_mode() == OutletMode::fixed_pressure) return;
  const double phi = inputs_->phi_deg(t_s);
  const auto& r = cfg_.ramp;
  OutletMode next = rhs_.outlet_mode();
  // Formation needs the 2-D ramp shock (φ ≥ φ_form) and a throat too small for the flow behind a normal
  // shock at the hinge; a throat that grows past that requirement swallows the train whatever φ_form is.
  const bool too_small = rhs_.ramp_area_ratio(phi, 0.0, inputs_->p0_set_psia(t_s)) < a_swallow_;
  if (next == OutletMode::supersonic && phi >= r.phi_form_deg && too_small) next = OutletMode::choked;
  if (next == OutletMode::choked && !too_small) next = OutletMode::supersonic;
  if (next == rhs_.outlet_mode()) return;
  rhs_.set_outlet_mode(next);
  restart_here();
}

void CapturedFlow::restart() {
  if (!integration_) return;
  update_outlet_mode(time_s());
  restart_here();
}

double CapturedFlow::time_s() const { return integration_.time_s(rhs_.scales()); }

IntegratorStats CapturedFlow::stats() const { return integration_.stats(); }

FlowProfile CapturedFlow::profile() const {
  FlowProfile pr;
  if (!integration_) return pr;
  const Geometry& geo = rhs_.geometry();
  const Scales& sc = rhs_.scales();
  const double* y = integration_->state().data();
  const double g = cfg_.gamma;
  for (int i = 0; i < geo.cells(); ++i) {
    const euler::Prim q = rhs_.primitive(y, i);
    pr.x_in.push_back(geo.x_in(geo.x_cell()[static_cast<std::size_t>(i)]));
    pr.p_psia.push_back(sc.p_psia(q.p));
    pr.mach.push_back(q.u / euler::sound_speed(q, g));
    pr.rho_kg_m3.push_back(q.rho * sc.rho_ref);
    pr.u_m_s.push_back(q.u * sc.a_ref);
  }
  return pr;
}

namespace {

/// q₁ = ½γpM² (psi) of the supersonic core just ahead of the leading edge, read off the cells, over which
/// the captured shock is smeared: at the cell two before the first at or past x_le_in.
double core_q1_from_profile(const FlowProfile& pr, double x_le_in, double gamma) {
  auto it = std::lower_bound(pr.x_in.begin(), pr.x_in.end(), std::min(x_le_in, pr.x_in.back()));
  std::size_t j = static_cast<std::size_t>(it - pr.x_in.begin());
  j = j >= 2 ? j - 2 : 0;
  return 0.5 * gamma * pr.p_psia[j] * pr.mach[j] * pr.mach[j];
}

}  // namespace

double CapturedFlow::core_sample(std::span<const double, kStations> x_in, std::span<double, kStations> p_psia) const {
  const FlowProfile pr = profile();
  for (std::size_t s = 0; s < kStations; ++s) p_psia[s] = interpolate_linear(pr.x_in, pr.p_psia, x_in[s]);
  return core_q1_from_profile(pr, truth().x_le_in, cfg_.gamma);
}

FlowTruth CapturedFlow::truth() const {
  FlowTruth tr;
  if (!integration_) return tr;
  const Geometry& geo = rhs_.geometry();
  const Scales& sc = rhs_.scales();
  const double* y = integration_->state().data();
  const double g = cfg_.gamma;
  tr.t_s = time_s();
  // Boundary fluxes of the current state.
  if (rhs_.evaluate_for_diagnostics(integration_->time(), y, scratch_.data()) != RhsStatus::ok)
    throw std::runtime_error("flow state is not physical at t = " + std::to_string(tr.t_s) + " s");
  const auto& d = rhs_.diagnostics();
  tr.mdot_in_kg_s = sc.mdot_kg_s(d.mdot_in);
  tr.mdot_out_kg_s = sc.mdot_kg_s(d.mdot_out);
  tr.mdot_bleed_kg_s = sc.mdot_kg_s(d.mdot_bleed);
  tr.a_eff = d.a_eff;
  tr.p0_psia = sc.p_psia(y[FlowRhs::kChamber]);
  tr.p_tank_psia = sc.p_psia(y[static_cast<std::size_t>(rhs_.tank_index())]);

  const int n = geo.cells();
  std::vector<double> mach(static_cast<std::size_t>(n)), p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const euler::Prim q = rhs_.primitive(y, i);
    mach[static_cast<std::size_t>(i)] = q.u / euler::sound_speed(q, g);
    p[static_cast<std::size_t>(i)] = q.p;
  }
  const auto& xc = geo.x_cell();
  for (std::size_t s = 0; s < kStations; ++s)
    tr.p_station_psia[s] = sc.p_psia(interpolate_linear(xc, p, geo.nondim(kStationX_in[s])));
  tr.p_bp_psia = tr.p_station_psia[kBackPressureStation];

  // LE: the steepest compression ahead of the first supersonic → subsonic crossing downstream of the throat
  // (leading_edge.hpp), searched over the 3 in before that crossing.
  int i = geo.throat_face();
  while (i < n && mach[static_cast<std::size_t>(i)] < 1.0) ++i;  // first supersonic cell
  bool crossing = false;
  double x_le = geo.x_in(geo.x_face()[static_cast<std::size_t>(n)]);
  for (++i; i < n; ++i) {
    if (mach[static_cast<std::size_t>(i)] < 1.0 && mach[static_cast<std::size_t>(i - 1)] >= 1.0) {
      int f_lo = i;
      const double x_search = xc[static_cast<std::size_t>(i)] - geo.nondim(3.0);
      while (f_lo > geo.throat_face() + 1 && geo.x_face()[static_cast<std::size_t>(f_lo - 1)] > x_search) --f_lo;
      x_le = geo.x_in(steepest_compression(xc, geo.x_face(), p, f_lo, i));
      crossing = true;
      break;
    }
  }
  if (i >= n && !crossing && mach[static_cast<std::size_t>(geo.throat_face())] < 1.0)
    x_le = geo.x_in(xc[static_cast<std::size_t>(geo.throat_face())]);
  tr.x_le_in = x_le;
  tr.formed = rhs_.outlet_mode() == OutletMode::choked && crossing;
  bool supersonic_in_duct = false;
  for (int j = geo.first_duct_cell(); j < n; ++j)
    if (mach[static_cast<std::size_t>(j)] > 1.0) supersonic_in_duct = true;
  // Unstarted: the leading edge has left the duct, or no supersonic flow is left in it; an LE between the entry
  // and station 1 (2.57 in) raises p_1 above its tare but is still started.
  tr.unstarted = (tr.formed && x_le < 0.5) || !supersonic_in_duct;
  return tr;
}

}  // namespace stc::sim
