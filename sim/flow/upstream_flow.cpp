// The exact upstream flow of sim/flow/upstream_flow.hpp: the isentropic nozzle, Fanno flow inverted by Newton kept on
// the supersonic branch, and the hole's mass addition as a jump at constant impulse function; each query warm-starts
// from the caller's last Mach number.
#include "sim/flow/upstream_flow.hpp"

#include <algorithm>
#include <cmath>

#include "sim/flow/geometry.hpp"
#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"

namespace stc::sim {
namespace {

double impulse_function(double m, double g) {
  const double k = 0.5 * (g - 1.0);
  return m * std::sqrt(1.0 + k * m * m) / (1.0 + g * m * m);
}

/// Newton on a monotone function on the supersonic branch, bracketed to M > 1. Converged when a step is
/// below 1e-10 M: Newton's next error, (f''/2f') step², is then below 1e-18 M for |f''/2f'| < 100, under half
/// an ulp (a warm start one sample old mostly takes one step).
template <class F>
double supersonic_newton(F&& f_and_df, double guess) {
  double m = guess > 1.0 ? guess : 1.8;
  for (int it = 0; it < 60; ++it) {
    double df = 0.0;
    const double r = f_and_df(m, &df);
    double next = m - r / df;
    if (!(next > 1.0)) next = 0.5 * (m + 1.0);
    if (!(next < 50.0)) next = 0.5 * (m + 50.0);
    if (std::fabs(next - m) <= 1e-10 * m) return next;
    m = next;
  }
  return m;
}

}  // namespace

UpstreamFlow::UpstreamFlow(const FlowConfig& c, double x_hole)
    : geo_(c.geometry), g_(c.gamma), x_hole_(x_hole) {
  l_ref_in_ = 2.0 * geo_.width_in * geo_.height_in / (geo_.width_in + geo_.height_in);
  astar_ = geo_.throat_area_ratio * geo_.width_in * geo_.height_in / (l_ref_in_ * l_ref_in_);
  m_exit_ = gas::mach_from_a_astar(1.0 / geo_.throat_area_ratio, gas::Branch::supersonic, g_);
  f_exit_ = gas::fanno_4fl_d(m_exit_, g_);
}

double UpstreamFlow::fanno_supersonic_mach(double f, double g, double guess) {
  return supersonic_newton(
      [&](double m, double* df) {
        const double m2 = m * m;
        *df = 4.0 * (m2 - 1.0) / (g * m2 * m * (2.0 + (g - 1.0) * m2));
        return gas::fanno_4fl_d(m, g) - f;
      },
      guess);
}

double UpstreamFlow::impulse_supersonic_mach(double v, double g, double guess) {
  const double k = 0.5 * (g - 1.0);
  return supersonic_newton(
      [&](double m, double* df) {
        const double s = std::sqrt(1.0 + k * m * m), d = 1.0 + g * m * m;
        *df = ((1.0 + 2.0 * k * m * m) / s * d - m * s * 2.0 * g * m) / (d * d);
        return impulse_function(m, g) - v;
      },
      guess);
}

double UpstreamFlow::nozzle_mass_flow(double p0, double t0) const {
  return gas::mass_flow_parameter(1.0, g_) * astar_ * p0 / std::sqrt(t0);
}

euler::Prim UpstreamFlow::state_at(double x, const UpstreamConditions& c, double* m_guess) const {
  const double g = g_, k = 0.5 * (g - 1.0);
  const double x_in = x * l_ref_in_;
  if (x_in < 0.0) {  // the nozzle's diverging part: isentropic from the chamber
    const double ratio = nozzle_area_ratio(geo_, x_in) / geo_.throat_area_ratio;
    const double m = (x_in <= geo_.x_throat_in || ratio <= 1.0)
                         ? 1.0
                         : gas::mach_from_a_astar(ratio, gas::Branch::supersonic, g);
    *m_guess = std::max(m, 1.0 + 1e-9);
    const double t = c.t0 / (1.0 + k * m * m);
    const double p = c.p0 * gas::p_p0(m, g);
    return {p / t, m * std::sqrt(g * t), p};
  }
  // Fanno from the exit; 4fL*/D falls by 4 C_f Δx/D_h (lengths are in D_h already).
  const double mdot0 = nozzle_mass_flow(c.p0, c.t0);
  double mdot = mdot0, f_start = f_exit_, x_start = 0.0;
  if (c.mdot_injected != 0.0) {
    // At the hole, or at x itself when the caller counts a share of the hole's spread source there.
    const double x_inj = std::min(x_hole_, x);
    double mg = *m_guess;
    const double f_hole = std::max(f_exit_ - 4.0 * c.cf * x_inj, 1e-12);
    const double m_before = fanno_supersonic_mach(f_hole, g, mg);
    mdot = mdot0 + c.mdot_injected;
    const double m_after = impulse_supersonic_mach(impulse_function(m_before, g) * mdot / mdot0, g, m_before);
    f_start = gas::fanno_4fl_d(m_after, g);
    x_start = x_inj;
  }
  const double f = std::max(f_start - 4.0 * c.cf * (x - x_start), 1e-12);  // never past choking
  const double m = fanno_supersonic_mach(f, g, *m_guess);
  *m_guess = m;
  // ṁ = p A M √(γ (1 + kM²) / T0) in solver units (p = ρT), A = 1 in the test section.
  const double area = geo_.width_in * geo_.height_in / (l_ref_in_ * l_ref_in_);
  const double p = mdot * std::sqrt(c.t0) / (area * m * std::sqrt(g * (1.0 + k * m * m)));
  const double t = c.t0 / (1.0 + k * m * m);
  return {p / t, m * std::sqrt(g * t), p};
}

}  // namespace stc::sim
