#pragma once
// Isentropic flow of a calorically perfect gas (Anderson, Modern Compressible Flow, §3.5, §5.4; NACA 1135).
// Pure functions; γ is a parameter (default 1.4). Every function checks its arguments and throws
// stc::InputError naming the parameter and the valid range.
#include "sim/gas/branch.hpp"

namespace stc::sim::gas {

inline constexpr double kGammaAir = 1.4;

double p_p0(double mach, double gamma = kGammaAir);      ///< static / total pressure
double t_t0(double mach, double gamma = kGammaAir);      ///< static / total temperature
double rho_rho0(double mach, double gamma = kGammaAir);  ///< static / total density
double a_astar(double mach, double gamma = kGammaAir);   ///< area / sonic-throat area, A/A*

/// Inverses. p/p0, T/T0 and ρ/ρ0 are monotone in M (one Mach number each); A/A* ≥ 1 has two.
double mach_from_p_p0(double p_p0, double gamma = kGammaAir);
double mach_from_t_t0(double t_t0, double gamma = kGammaAir);
double mach_from_rho_rho0(double rho_rho0, double gamma = kGammaAir);
double mach_from_a_astar(double a_astar, Branch branch, double gamma = kGammaAir);

/// Mass-flow function ṁ √(R T0) / (p0 A) = √γ M (1 + (γ−1)/2 M²)^(−(γ+1)/(2(γ−1))). At M = 1 and γ = 1.4
/// this is 0.6847, the choked-nozzle coefficient of docs/physics.md §9.
double mass_flow_parameter(double mach, double gamma = kGammaAir);

}  // namespace stc::sim::gas
