// Sutherland's law (sim/gas/viscosity.hpp): μ = μ_ref (T/T_ref)^(3/2) (T_ref + S)/(T + S), for a finite T > 0.
#include "sim/gas/viscosity.hpp"

#include <cmath>

#include "sim/gas/checks.hpp"

namespace stc::sim::gas {

double sutherland_viscosity_pa_s(double t_K, const SutherlandLaw& law) {
  if (!(std::isfinite(t_K) && t_K > 0.0)) throw_out_of_range("t_K", t_K, "a temperature > 0 K");
  const double tr = t_K / law.t_ref_K;
  return law.mu_ref_pa_s * tr * std::sqrt(tr) * (law.t_ref_K + law.s_K) / (t_K + law.s_K);
}

}  // namespace stc::sim::gas
