// The isentropic relations of sim/gas/isentropic.hpp: closed forms and their closed-form inverses; A/A* inverted by
// Brent's method on ln(A/A*) with the branch bracketed. Mach numbers above 100 are refused.
#include "sim/gas/isentropic.hpp"

#include <cmath>
#include <string>

#include "sim/gas/checks.hpp"
#include "sim/gas/root.hpp"

namespace stc::sim::gas {
namespace {

double total_temperature_ratio(double mach, double gamma) {  // T0/T
  return 1.0 + 0.5 * (gamma - 1.0) * mach * mach;
}

void require_ratio(const char* name, double value, double hi_inclusive) {
  if (!(std::isfinite(value) && value > 0.0 && value <= hi_inclusive))
    throw_out_of_range(name, value, std::string("0 < ") + name + " <= 1");
}

}  // namespace

double t_t0(double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  return 1.0 / total_temperature_ratio(mach, gamma);
}

double p_p0(double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  return std::pow(total_temperature_ratio(mach, gamma), -gamma / (gamma - 1.0));
}

double rho_rho0(double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  return std::pow(total_temperature_ratio(mach, gamma), -1.0 / (gamma - 1.0));
}

double a_astar(double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  const double e = 0.5 * (gamma + 1.0) / (gamma - 1.0);
  return std::pow(2.0 / (gamma + 1.0) * total_temperature_ratio(mach, gamma), e) / mach;
}

double mass_flow_parameter(double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  const double e = -0.5 * (gamma + 1.0) / (gamma - 1.0);
  return std::sqrt(gamma) * mach * std::pow(total_temperature_ratio(mach, gamma), e);
}

double mach_from_t_t0(double t_t0_ratio, double gamma) {
  require_gamma(gamma);
  require_ratio("t_t0", t_t0_ratio, 1.0);
  const double mach = std::sqrt(2.0 / (gamma - 1.0) * (1.0 / t_t0_ratio - 1.0));
  if (mach > kMachMax) throw_out_of_range("t_t0", t_t0_ratio, "a value whose Mach number is <= 100");
  return mach;
}

double mach_from_p_p0(double p_p0_ratio, double gamma) {
  require_gamma(gamma);
  require_ratio("p_p0", p_p0_ratio, 1.0);
  const double mach =
      std::sqrt(2.0 / (gamma - 1.0) * (std::pow(p_p0_ratio, -(gamma - 1.0) / gamma) - 1.0));
  if (mach > kMachMax) throw_out_of_range("p_p0", p_p0_ratio, "a value whose Mach number is <= 100");
  return mach;
}

double mach_from_rho_rho0(double rho_rho0_ratio, double gamma) {
  require_gamma(gamma);
  require_ratio("rho_rho0", rho_rho0_ratio, 1.0);
  const double mach =
      std::sqrt(2.0 / (gamma - 1.0) * (std::pow(rho_rho0_ratio, -(gamma - 1.0)) - 1.0));
  if (mach > kMachMax)
    throw_out_of_range("rho_rho0", rho_rho0_ratio, "a value whose Mach number is <= 100");
  return mach;
}

double mach_from_a_astar(double ratio, Branch branch, double gamma) {
  require_gamma(gamma);
  if (!(std::isfinite(ratio) && ratio >= 1.0))
    throw_out_of_range("a_astar", ratio, "a_astar >= 1");
  if (ratio == 1.0) return 1.0;
  // Solve in log space: ln(A/A*) is far better conditioned than A/A* over the whole range.
  const double target = std::log(ratio);
  auto f = [&](double m) { return std::log(a_astar(m, gamma)) - target; };
  if (branch == Branch::subsonic) {
    // A/A* ≈ c/M as M → 0, so M ≈ c/ratio brackets the root from below.
    double lo = 0.5 / ratio;
    while (f(lo) < 0.0) lo *= 0.5;
    return detail::brent(f, lo, 1.0);
  }
  double hi = 2.0;
  while (f(hi) < 0.0) {
    hi *= 2.0;
    if (hi > kMachMax) {
      if (f(kMachMax) < 0.0)
        throw_out_of_range("a_astar", ratio, "a value whose supersonic Mach number is <= 100");
      hi = kMachMax;
      break;
    }
  }
  return detail::brent(f, 1.0, hi);
}

}  // namespace stc::sim::gas
