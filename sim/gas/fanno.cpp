// The Fanno relations of sim/gas/fanno.hpp: the direct ones in closed form; the inverses by Brent's method on the
// bracketed branch for 4fL*/D, in closed form for p/p* and T/T*, and through the isentropic A/A* for p0/p0*.
#include "sim/gas/fanno.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/format.hpp"
#include "sim/gas/checks.hpp"
#include "sim/gas/root.hpp"

namespace stc::sim::gas {
namespace {

double fanno_4fl_d_of(double m, double g) {
  const double m2 = m * m;
  return (1.0 - m2) / (g * m2) + 0.5 * (g + 1.0) / g * std::log((g + 1.0) * m2 / (2.0 + (g - 1.0) * m2));
}

std::string fmt(double v) { return format_g(v, 6); }

}  // namespace

double fanno_4fl_d(double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  return fanno_4fl_d_of(mach, gamma);
}

Fanno fanno(double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  const double g = gamma, m2 = mach * mach;
  const double t = (g + 1.0) / (2.0 + (g - 1.0) * m2);
  const double rho = std::sqrt(1.0 / t) / mach;
  return {fanno_4fl_d_of(mach, g), std::sqrt(t) / mach, t, rho, a_astar(mach, g)};
}

double fanno_4fl_d_supersonic_limit(double gamma) {
  require_gamma(gamma);
  return -1.0 / gamma + 0.5 * (gamma + 1.0) / gamma * std::log((gamma + 1.0) / (gamma - 1.0));
}

double mach_from_fanno_4fl_d(double value, Branch branch, double gamma) {
  require_gamma(gamma);
  if (!(std::isfinite(value) && value >= 0.0))
    throw_out_of_range("fanno_4fl_d", value, "fanno_4fl_d >= 0");
  if (value == 0.0) return 1.0;
  auto f = [&](double m) { return fanno_4fl_d_of(m, gamma) - value; };
  if (branch == Branch::subsonic) {
    double lo = 0.5 / std::sqrt(gamma * value + 1.0);  // 4fL*/D ≈ 1/(γM²) as M → 0
    while (f(lo) < 0.0) lo *= 0.5;
    return detail::brent(f, lo, 1.0);
  }
  const double top = fanno_4fl_d_of(kMachMax, gamma);
  if (!(value < top))
    throw_out_of_range("fanno_4fl_d", value,
                       "0 <= fanno_4fl_d < " + fmt(fanno_4fl_d_supersonic_limit(gamma)) +
                           " on the supersonic branch (the M -> infinity limit)");
  return detail::brent(f, 1.0, kMachMax);
}

double mach_from_p_pstar(double p_pstar, double gamma) {
  require_gamma(gamma);
  const double lo = fanno(kMachMax, gamma).p_pstar;
  if (!(std::isfinite(p_pstar) && p_pstar >= lo))
    throw_out_of_range("p_pstar", p_pstar, "p_pstar >= " + fmt(lo) + " (mach <= 100)");
  // (γ−1) r² X² + 2 r² X − (γ+1) = 0 for X = M², written without cancellation at large r.
  const double r2 = p_pstar * p_pstar;
  const double x = (gamma + 1.0) / (r2 * (1.0 + std::sqrt(1.0 + (gamma * gamma - 1.0) / r2)));
  return std::sqrt(x);
}

double mach_from_t_tstar(double t_tstar, double gamma) {
  require_gamma(gamma);
  const double hi = 0.5 * (gamma + 1.0);
  const double lo = fanno(kMachMax, gamma).t_tstar;
  if (!(std::isfinite(t_tstar) && t_tstar >= lo && t_tstar < hi))
    throw_out_of_range("t_tstar", t_tstar, fmt(lo) + " <= t_tstar < (gamma+1)/2 = " + fmt(hi));
  return std::sqrt(((gamma + 1.0) / t_tstar - 2.0) / (gamma - 1.0));
}

double mach_from_p0_p0star(double p0_p0star, Branch branch, double gamma) {
  require_gamma(gamma);
  if (!(std::isfinite(p0_p0star) && p0_p0star >= 1.0))
    throw_out_of_range("p0_p0star", p0_p0star, "p0_p0star >= 1");
  // p0/p0* of Fanno flow is the same function of M as the isentropic A/A*.
  return mach_from_a_astar(p0_p0star, branch, gamma);
}

}  // namespace stc::sim::gas
