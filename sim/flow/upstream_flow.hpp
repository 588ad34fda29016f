#pragma once
// The supersonic region ahead of the fitted shock (docs/physics.md §8b), quasi-steady: disturbances cannot travel
// upstream in it and a P0/T0 change crosses it in well under a millisecond. The nozzle's diverging part is
// isentropic from the chamber; the test section is Fanno flow from the nozzle-exit Mach number; the bleed
// hole, while upstream of the shock, adds mass at constant area with no axial momentum (Shapiro's mass-
// addition relation: impulse and total temperature conserved). Exact, no grid; solver units (scales.hpp).
#include "sim/flow/euler.hpp"
#include "sim/flow/flow_config.hpp"

namespace stc::sim {

/// What the upstream flow depends on at one instant.
struct UpstreamConditions {
  double p0 = 1.0;              ///< chamber total pressure
  double t0 = 1.0;              ///< total temperature
  double cf = 0.0;              ///< Fanning C_f of the test-section walls
  double mdot_injected = 0.0;   ///< mass added at the hole, or at x when x is before it (0: shut)
};

class UpstreamFlow {
 public:
  /// `x_hole` in solver lengths (from the geometry's L_ref = D).
  UpstreamFlow(const FlowConfig& config, double x_hole);

  /// The flow at x (solver length) ahead of the shock. `m_guess` warm-starts the Mach-number solve and is
  /// updated (the caller keeps one per position it tracks). Beyond the throat's supersonic side only: x at or
  /// before the nozzle throat returns the sonic state.
  euler::Prim state_at(double x, const UpstreamConditions& c, double* m_guess) const;
  /// The choked nozzle's mass flow Γ A* P0/√T0.
  double nozzle_mass_flow(double p0, double t0) const;
  double exit_mach() const { return m_exit_; }

  /// Supersonic M with 4fL*/D(M) = f (Newton from `guess`, to a few ulp).
  static double fanno_supersonic_mach(double f, double g, double guess);
  /// Supersonic M with φ(M) = M√(1 + kM²)/(1 + γM²) = v: the mass-addition (constant impulse) relation.
  static double impulse_supersonic_mach(double v, double g, double guess);

 private:
  GeometryConfig geo_;
  double g_, l_ref_in_, x_hole_, astar_, m_exit_, f_exit_;
};

}  // namespace stc::sim
