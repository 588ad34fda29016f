// The duct's boundary states (sim/flow/boundaries.hpp): the chamber inflow from the outgoing Riemann invariant, the
// subsonic Mach number of an area ratio by safeguarded Newton, the compact ramp-throat outflow (choked, or unchoked by
// the tank in one fixed-point pass) and the orifice's mass-flux function.
#include "sim/flow/boundaries.hpp"

#include <cmath>

#include "sim/gas/isentropic.hpp"

namespace stc::sim::boundary {

euler::Prim stagnation_inflow(double p0, double t0, double j_minus, double g) {
  // a = k (u − J−) with k = (γ−1)/2 and a² + k u² = a_t² = γ t0 give (k² + k) u² − 2k² J u + k² J² − a_t² = 0;
  // the root with a > 0 is the larger one.
  const double k = 0.5 * (g - 1.0);
  const double at2 = g * t0;
  const double qa = k * k + k, qb = -2.0 * k * k * j_minus, qc = k * k * j_minus * j_minus - at2;
  const double disc = std::max(qb * qb - 4.0 * qa * qc, 0.0);
  double u = (-qb + std::sqrt(disc)) / (2.0 * qa);
  u = std::max(u, 0.0);  // the chamber only feeds the duct
  double a2 = at2 - k * u * u;
  a2 = std::max(a2, 1e-12 * at2);
  const double t = a2 / g;
  const double p = p0 * std::pow(t / t0, g / (g - 1.0));
  return {p / t, u, p};
}

namespace {
double area_ratio_of(double m, double g) {
  const double e = 0.5 * (g + 1.0) / (g - 1.0);
  return std::pow(2.0 / (g + 1.0) * (1.0 + 0.5 * (g - 1.0) * m * m), e) / m;
}
}  // namespace

// Newton from the caller's last Mach number; converged when a step is below 1e-10 M (the next error,
// quadratic in it, is then below an ulp: see supersonic_newton in upstream_flow.cpp).
double subsonic_mach_from_area_ratio(double ratio, double g, double guess) {
  if (!(ratio > 1.0)) return 1.0;
  double m = (guess > 0.0 && guess < 1.0) ? guess : 0.5;
  const double k = 0.5 * (g - 1.0);
  for (int it = 0; it < 50; ++it) {
    const double r = area_ratio_of(m, g);
    const double dr = r * (m * m - 1.0) / (m * (1.0 + k * m * m));
    const double step = (r - ratio) / dr;
    double next = m - step;
    if (!(next > 0.0 && next < 1.0)) next = next <= 0.0 ? 0.5 * m : 0.5 * (m + 1.0);
    if (std::fabs(next - m) <= 1e-10 * m) return next;
    m = next;
  }
  return m;
}

euler::Prim compact_nozzle_outflow(double m_b, double j_plus, double entropy, double g) {
  const double a = j_plus / (m_b + 2.0 / (g - 1.0));
  const double rho = std::pow(a * a / (g * entropy), 1.0 / (g - 1.0));
  return {rho, m_b * a, rho * a * a / g};
}

double outlet_area_ratio(double a_eff, double p_tank, double p0_interior, double g) {
  const double choked = 1.0 / a_eff;
  const double critical = std::pow(2.0 / (g + 1.0), g / (g - 1.0));
  const double r = p_tank / p0_interior;
  if (r <= critical) return choked;
  if (r >= 1.0) return 1e6;  // no through-flow: the boundary Mach number goes to zero
  const double mt = std::sqrt(2.0 / (g - 1.0) * (std::pow(r, -(g - 1.0) / g) - 1.0));
  return choked * area_ratio_of(mt, g);
}

double orifice_flux(double r, double g) {
  const double critical = std::pow(2.0 / (g + 1.0), g / (g - 1.0));
  if (r <= critical) return gas::mass_flow_parameter(1.0, g);
  if (r >= 1.0) return 0.0;
  return std::sqrt(2.0 * g / (g - 1.0) * (std::pow(r, 2.0 / g) - std::pow(r, (g + 1.0) / g)));
}

RampOutflow ramp_outflow(const euler::Prim& qa, double a_eff, double p_tank, double g, double mb_guess) {
  const double gm1 = g - 1.0;
  const double aa = euler::sound_speed(qa, g);
  const double jp = qa.u + 2.0 * aa / gm1;
  const double s = qa.p / std::pow(qa.rho, g);
  // Choked first; if the tank is high enough to unchoke the throat, the subsonic-nozzle area ratio from
  // the boundary state's own total pressure (one fixed-point pass: the correction is small and smooth).
  double mb = subsonic_mach_from_area_ratio(1.0 / a_eff, g, mb_guess);
  euler::Prim q = compact_nozzle_outflow(mb, jp, s, g);
  const double p0_b = q.p * std::pow(1.0 + 0.5 * gm1 * mb * mb, g / gm1);
  const double ratio = outlet_area_ratio(a_eff, p_tank, p0_b, g);
  if (ratio != 1.0 / a_eff) {
    mb = subsonic_mach_from_area_ratio(ratio, g, mb);
    q = compact_nozzle_outflow(mb, jp, s, g);
  }
  return {q, mb};
}

}  // namespace stc::sim::boundary
