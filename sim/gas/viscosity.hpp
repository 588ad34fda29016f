#pragma once
// Sutherland's law for the viscosity of air.
#include "core/units.hpp"

namespace stc::sim::gas {

struct SutherlandLaw {
  double mu_ref_pa_s;  ///< viscosity at t_ref_K
  double t_ref_K;
  double s_K;  ///< Sutherland's constant
};

/// The constants of the dissertation's Appendix A (Eq A.8): μ_ref 1.2e−5 lbm/(ft·s) at 518.69 °R,
/// S = 198.72 °R — standard sea-level air.
inline constexpr SutherlandLaw kSutherlandAppendixA{units::lbm_per_ft_s_to_pa_s(1.2e-5),
                                                    units::rankine_to_kelvin(518.69),
                                                    units::rankine_to_kelvin(198.72)};

/// μ(T) in Pa·s; T in kelvin (> 0, else InputError).
double sutherland_viscosity_pa_s(double t_K, const SutherlandLaw& law = kSutherlandAppendixA);

}  // namespace stc::sim::gas
