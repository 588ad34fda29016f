// The unit Reynolds number of sim/gas/reynolds.hpp: the Mach number from the static-to-stagnation pressure ratio, then
// T, V, ρ and Sutherland's μ in SI with air's gas constant, converted to 1/ft; the isentropic variant takes the static
// pressure from a Mach number.
#include "sim/gas/reynolds.hpp"

#include <cmath>

#include "core/units.hpp"
#include "sim/gas/checks.hpp"
#include "sim/gas/viscosity.hpp"

namespace stc::sim::gas {

UnitReynolds unit_reynolds(double p0_psia, double t0_R, double ps_psia, double gamma) {
  require_gamma(gamma);
  if (!(std::isfinite(p0_psia) && p0_psia > 0.0 && p0_psia <= 1e4))
    throw_out_of_range("p0_psia", p0_psia, "0 < p0_psia <= 10000");
  if (!(std::isfinite(t0_R) && t0_R > 0.0 && t0_R <= 1e4))
    throw_out_of_range("t0_R", t0_R, "0 < t0_R <= 10000");
  if (!(std::isfinite(ps_psia) && ps_psia > 0.0 && ps_psia < p0_psia))
    throw_out_of_range("ps_psia", ps_psia, "0 < ps_psia < p0_psia");

  UnitReynolds r{};
  r.mach = mach_from_p_p0(ps_psia / p0_psia, gamma);
  const double t0_K = units::rankine_to_kelvin(t0_R);
  r.t_K = t0_K * t_t0(r.mach, gamma);
  r.velocity_m_s = r.mach * std::sqrt(gamma * units::kRAir_J_kgK * r.t_K);
  r.rho_kg_m3 = units::psi_to_pa(ps_psia) / (units::kRAir_J_kgK * r.t_K);
  r.mu_pa_s = sutherland_viscosity_pa_s(r.t_K);
  r.re_per_m = r.rho_kg_m3 * r.velocity_m_s / r.mu_pa_s;
  r.re_per_ft = units::per_m_to_per_ft(r.re_per_m);
  return r;
}

UnitReynolds unit_reynolds_isentropic(double p0_psia, double t0_R, double mach, double gamma) {
  require_mach(mach);
  require_gamma(gamma);
  if (!(std::isfinite(p0_psia) && p0_psia > 0.0 && p0_psia <= 1e4))
    throw_out_of_range("p0_psia", p0_psia, "0 < p0_psia <= 10000");
  return unit_reynolds(p0_psia, t0_R, p0_psia * p_p0(mach, gamma), gamma);
}

}  // namespace stc::sim::gas
