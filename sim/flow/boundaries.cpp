#include "sim/flow/boundaries.hpp"

#include <cmath>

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
    if (std::fabs(next - m) <= 4e-16 * m) return next;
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

}  // namespace stc::sim::boundary
