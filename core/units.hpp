#pragma once
// Unit conversions between the rig's units (in, ft, psia, °R, deg, lbm) and SI. This header is the only place
// they live: the gas dynamics and the plant work in SI, the controller boundary in the rig's units.
#include <numbers>

namespace stc::units {

inline constexpr double kMetrePerInch = 0.0254;              // exact
inline constexpr double kMetrePerFoot = 0.3048;              // exact
inline constexpr double kPascalPerPsi = 6894.757293168361;   // lbf/in² (NIST)
inline constexpr double kKelvinPerRankine = 5.0 / 9.0;       // exact
inline constexpr double kKgPerLbm = 0.45359237;              // exact
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kSquareMetrePerSquareInch = kMetrePerInch * kMetrePerInch;

constexpr double in_to_m(double x_in) { return x_in * kMetrePerInch; }
constexpr double m_to_in(double x_m) { return x_m / kMetrePerInch; }
constexpr double ft_to_m(double x_ft) { return x_ft * kMetrePerFoot; }
constexpr double m_to_ft(double x_m) { return x_m / kMetrePerFoot; }
constexpr double in2_to_m2(double a_in2) { return a_in2 * kSquareMetrePerSquareInch; }
constexpr double m2_to_in2(double a_m2) { return a_m2 / kSquareMetrePerSquareInch; }
constexpr double psi_to_pa(double p_psi) { return p_psi * kPascalPerPsi; }
constexpr double pa_to_psi(double p_pa) { return p_pa / kPascalPerPsi; }
constexpr double rankine_to_kelvin(double t_R) { return t_R * kKelvinPerRankine; }
constexpr double kelvin_to_rankine(double t_K) { return t_K / kKelvinPerRankine; }
constexpr double deg_to_rad(double a_deg) { return a_deg * kRadPerDeg; }
constexpr double rad_to_deg(double a_rad) { return a_rad / kRadPerDeg; }
/// Reynolds number per metre → per foot (a length⁻¹ quantity).
constexpr double per_m_to_per_ft(double re_per_m) { return re_per_m * kMetrePerFoot; }
/// Dynamic viscosity lbm/(ft·s) → Pa·s.
constexpr double lbm_per_ft_s_to_pa_s(double mu) { return mu * kKgPerLbm / kMetrePerFoot; }

/// Specific gas constant of air. 287.05 J/(kg·K) = 53.35 ft·lbf/(lbm·°R) (docs/reference.md erratum: the
/// dissertation's 1545.31 is the universal constant per lbmol).
inline constexpr double kRAir_J_kgK = 287.05;

}  // namespace stc::units
