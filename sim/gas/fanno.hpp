#pragma once
// Fanno flow: adiabatic flow with wall friction in a constant-area duct (Anderson, Modern Compressible Flow,
// §3.9; Shapiro ch. 6). Starred quantities are at the sonic (choking) state; 4 f L*/D uses the Fanning f.
#include "sim/gas/branch.hpp"
#include "sim/gas/isentropic.hpp"

namespace stc::sim::gas {

struct Fanno {
  double fanno_4fl_d;  ///< 4 f L*/D: the duct length to choke, in hydraulic diameters × 4f
  double p_pstar;      ///< static pressure / sonic static pressure
  double t_tstar;      ///< static temperature / sonic static temperature
  double rho_rhostar;  ///< density / sonic density (= u*/u)
  double p0_p0star;    ///< total pressure / sonic total pressure (≥ 1: the friction loss still to come)
};

Fanno fanno(double mach, double gamma = kGammaAir);
double fanno_4fl_d(double mach, double gamma = kGammaAir);

/// The largest 4fL*/D a supersonic flow can have (M → ∞): −1/γ + (γ+1)/(2γ) ln((γ+1)/(γ−1)) = 0.82153
/// for γ = 1.4. The subsonic branch is unbounded.
double fanno_4fl_d_supersonic_limit(double gamma = kGammaAir);

double mach_from_fanno_4fl_d(double fanno_4fl_d, Branch branch, double gamma = kGammaAir);
double mach_from_p_pstar(double p_pstar, double gamma = kGammaAir);  ///< monotone: one Mach number
double mach_from_t_tstar(double t_tstar, double gamma = kGammaAir);  ///< monotone: one Mach number
double mach_from_p0_p0star(double p0_p0star, Branch branch, double gamma = kGammaAir);

}  // namespace stc::sim::gas
