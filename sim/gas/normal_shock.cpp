// The normal-shock relations of sim/gas/normal_shock.hpp: the jump in closed form (p02/p01 from the density and
// pressure ratios, free of cancellation), and the inverses in closed form or, for T2/T1 and p02/p01, by Brent's method.
#include "sim/gas/normal_shock.hpp"

#include <cmath>

#include "sim/gas/checks.hpp"
#include "sim/gas/root.hpp"

namespace stc::sim::gas {
namespace {

double p2_p1_of(double m1, double g) { return 1.0 + 2.0 * g / (g + 1.0) * (m1 * m1 - 1.0); }
double rho2_rho1_of(double m1, double g) {
  return (g + 1.0) * m1 * m1 / ((g - 1.0) * m1 * m1 + 2.0);
}
double m2_of(double m1, double g) {
  return std::sqrt((1.0 + 0.5 * (g - 1.0) * m1 * m1) / (g * m1 * m1 - 0.5 * (g - 1.0)));
}
double p02_p01_of(double m1, double g) {
  // p02/p01 = (ρ2/ρ1)^(γ/(γ−1)) (p2/p1)^(−1/(γ−1)), exact and free of cancellation.
  return std::pow(rho2_rho1_of(m1, g), g / (g - 1.0)) * std::pow(p2_p1_of(m1, g), -1.0 / (g - 1.0));
}

void require_finite(const char* name, double v, double lo, double hi, const char* expected) {
  if (!(std::isfinite(v) && v > lo && v < hi)) throw_out_of_range(name, v, expected);
}

}  // namespace

NormalShock normal_shock(double mach1, double gamma) {
  require_supersonic(mach1);
  require_gamma(gamma);
  const double p = p2_p1_of(mach1, gamma);
  const double r = rho2_rho1_of(mach1, gamma);
  return {m2_of(mach1, gamma), p, p / r, r, p02_p01_of(mach1, gamma)};
}

double mach1_from_m2(double m2, double gamma) {
  require_gamma(gamma);
  const double m2_min = m2_of(kMachMax, gamma);
  require_finite("m2", m2, m2_min, 1.0, "a subsonic downstream Mach number, sqrt((g-1)/(2g)) < m2 < 1");
  const double m1sq = (2.0 + (gamma - 1.0) * m2 * m2) / (2.0 * gamma * m2 * m2 - (gamma - 1.0));
  return std::sqrt(m1sq);
}

double mach1_from_p2_p1(double p2_p1, double gamma) {
  require_gamma(gamma);
  require_finite("p2_p1", p2_p1, 1.0, p2_p1_of(kMachMax, gamma) * (1 + 1e-15), "p2_p1 > 1");
  return std::sqrt(((gamma + 1.0) * p2_p1 + (gamma - 1.0)) / (2.0 * gamma));
}

double mach1_from_rho2_rho1(double rho2_rho1, double gamma) {
  require_gamma(gamma);
  require_finite("rho2_rho1", rho2_rho1, 1.0, rho2_rho1_of(kMachMax, gamma) * (1 + 1e-15),
                 "1 < rho2_rho1 < (g+1)/(g-1)");
  return std::sqrt(2.0 * rho2_rho1 / ((gamma + 1.0) - (gamma - 1.0) * rho2_rho1));
}

double mach1_from_t2_t1(double t2_t1, double gamma) {
  require_gamma(gamma);
  const double hi = p2_p1_of(kMachMax, gamma) / rho2_rho1_of(kMachMax, gamma);
  require_finite("t2_t1", t2_t1, 1.0, hi * (1 + 1e-15), "t2_t1 > 1");
  return detail::brent(
      [&](double m) { return p2_p1_of(m, gamma) / rho2_rho1_of(m, gamma) - t2_t1; }, 1.0, kMachMax);
}

double mach1_from_p02_p01(double p02_p01, double gamma) {
  require_gamma(gamma);
  require_finite("p02_p01", p02_p01, p02_p01_of(kMachMax, gamma), 1.0, "0 < p02_p01 < 1");
  // ln keeps the far tail (p02/p01 → 0) well scaled.
  const double target = std::log(p02_p01);
  return detail::brent([&](double m) { return std::log(p02_p01_of(m, gamma)) - target; }, 1.0,
                       kMachMax);
}

}  // namespace stc::sim::gas
