#pragma once
// The reference scales of the non-dimensional solver (docs/physics.md §8): p_ref = the operating point's P0,
// T_ref = its T0, ρ_ref = p_ref/(R T_ref), a_ref = √(R T_ref) (so p = ρT in solver units), L_ref = D,
// t_ref = L_ref/a_ref (≈ 0.22 ms). All conversions between SI/rig units and solver units go through here.
#include <cmath>

#include "core/units.hpp"

namespace stc::sim {

struct Scales {
  double p_ref_pa, t_ref_K, rho_ref, a_ref, l_ref_m, t_ref_s;

  static Scales from(double p0_psia, double t0_R, double l_ref_m) {
    Scales s{};
    s.p_ref_pa = units::psi_to_pa(p0_psia);
    s.t_ref_K = units::rankine_to_kelvin(t0_R);
    s.rho_ref = s.p_ref_pa / (units::kRAir_J_kgK * s.t_ref_K);
    s.a_ref = std::sqrt(units::kRAir_J_kgK * s.t_ref_K);
    s.l_ref_m = l_ref_m;
    s.t_ref_s = l_ref_m / s.a_ref;
    return s;
  }
  double p_psia(double p_nd) const { return units::pa_to_psi(p_nd * p_ref_pa); }
  double p_nd(double p_psia) const { return units::psi_to_pa(p_psia) / p_ref_pa; }
  double mdot_kg_s(double mdot_nd) const { return mdot_nd * rho_ref * a_ref * l_ref_m * l_ref_m; }
  double time_s(double t_nd) const { return t_nd * t_ref_s; }
  double time_nd(double t_s) const { return t_s / t_ref_s; }
};

}  // namespace stc::sim
