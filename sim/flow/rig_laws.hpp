#pragma once
// The empirical laws both flow solvers share (docs/physics.md §3–§4), evaluated at the regulator's set point: the
// ramp throat's effective area and the Fanning friction coefficient, each scaled with the Reynolds number
// Re ∝ P0 (fixed T0) relative to the operating point's.
#include "sim/flow/flow_config.hpp"

namespace stc::sim {

struct Scales;

/// The operating point's constants of the right-hand sides, in solver units: T0, the dispersion's ν0, the
/// chamber's and the tank's dp/dt per unit mass flow (V dP/dt = γ R T0 ṁ: dp/dt = γ T0 (L³/V) ṁ, the inflow
/// carrying the stagnation enthalpy; 0 for an infinite tank), and the bleed's ambient.
struct LumpedCoefficients {
  double t0_nd = 1.0, nu0_nd = 0.0, chamber_coef = 0.0, tank_coef = 0.0, p_amb_nd = 0.0, t_amb_nd = 0.0;
  static LumpedCoefficients from(const FlowConfig& config, const Scales& scales, double t0_R);
};

class RigLaws {
 public:
  RigLaws() = default;
  /// The operating point's set point and T0 fix the nominal Reynolds number.
  RigLaws(const FlowConfig& config, double p0_nominal_psia, double t0_R);

  /// A_t,eff / A = C_d ρ^m (1 − (L_r ρ^n / D) sin φ)(1 + n_A) − k₂ (max(φ, φ_form) − φ_ref)², ρ = Re/Re_ref.
  double ramp_area_ratio(double phi_deg, double throat_noise, double p0_psia) const;
  /// C_f = cf_ref (Re/Re_ref)^re_exponent (or cf_ref when cf_constant; 0 when friction is off).
  double friction_coefficient(double p0_psia) const;
  double re_nominal_per_ft() const { return re_nominal_per_ft_; }

 private:
  RampThroatConfig ramp_{};
  FrictionConfig friction_{};
  double height_in_ = 2.5;
  double re_nominal_per_ft_ = 0, p0_nominal_psia_ = 1;
};

}  // namespace stc::sim
