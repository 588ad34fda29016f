// The rig laws and lumped coefficients (sim/flow/rig_laws.hpp): C_d and the chord as powers of the relative Reynolds
// number, the k₂ blockage held at its φ_form value below the formation angle, C_f as a power of Re; and the chamber's,
// tank's, dispersion's and hole's constants in solver units.
#include "sim/flow/rig_laws.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"
#include "sim/flow/scales.hpp"
#include "sim/gas/reynolds.hpp"

namespace stc::sim {

LumpedCoefficients LumpedCoefficients::from(const FlowConfig& c, const Scales& sc, double t0_R) {
  LumpedCoefficients k;
  const double g = c.gamma;
  k.t0_nd = units::rankine_to_kelvin(t0_R) / sc.t_ref_K;
  k.nu0_nd = c.dispersion.enabled ? c.dispersion.nu0_m2_s / (sc.a_ref * sc.l_ref_m) : 0.0;
  const double l3 = sc.l_ref_m * sc.l_ref_m * sc.l_ref_m;
  k.chamber_coef = g * k.t0_nd * l3 / c.volumes.chamber_m3;
  k.tank_coef = c.volumes.tank_m3 > 0.0 ? g * k.t0_nd * l3 / c.volumes.tank_m3 : 0.0;
  k.p_amb_nd = sc.p_nd(c.bleed.p_ambient_psia);
  k.t_amb_nd = units::rankine_to_kelvin(c.bleed.t_ambient_R) / sc.t_ref_K;
  return k;
}

RigLaws::RigLaws(const FlowConfig& c, double p0_nominal_psia, double t0_R)
    : ramp_(c.ramp), friction_(c.friction), height_in_(c.geometry.height_in),
      re_nominal_per_ft_(gas::unit_reynolds_isentropic(p0_nominal_psia, t0_R).re_per_ft),
      p0_nominal_psia_(p0_nominal_psia) {}

double RigLaws::ramp_area_ratio(double phi_deg, double throat_noise, double p0_psia) const {
  const auto& r = ramp_;
  double cd = r.cd, chord = r.chord_in;
  if (r.cd_re_exponent != 0.0 || r.chord_re_exponent != 0.0) {
    const double re_rel = re_nominal_per_ft_ * (p0_psia / p0_nominal_psia_) / friction_.re_ref_per_ft;
    cd *= std::pow(re_rel, r.cd_re_exponent);
    chord *= std::pow(re_rel, r.chord_re_exponent);
  }
  const double blockage = chord / height_in_ * std::sin(units::deg_to_rad(phi_deg));
  // The k₂ blockage belongs to the separated flow over a raised ramp: it was fitted over 9–20° and is held at
  // its formation-angle value below φ_form. (Extrapolated to a flat ramp it would close the throat by 9 % and
  // make a started duct impossible to restart by retracting the ramp.)
  const double dphi = std::max(phi_deg, r.phi_form_deg) - r.phi_ref_deg;
  return cd * (1.0 - blockage) * (1.0 + throat_noise) - r.k2_per_deg2 * dphi * dphi;
}

double RigLaws::friction_coefficient(double p0_psia) const {
  const auto& f = friction_;
  if (!f.enabled) return 0.0;
  if (f.cf_constant) return f.cf_ref;
  const double re = re_nominal_per_ft_ * (p0_psia / p0_nominal_psia_);
  return f.cf_ref * std::pow(re / f.re_ref_per_ft, f.re_exponent);
}

}  // namespace stc::sim
