#pragma once
// Boundary states of the quasi-1D duct (docs/physics.md §4–§5), non-dimensional like euler.hpp.
#include "sim/flow/euler.hpp"

namespace stc::sim::boundary {

/// Subsonic inflow from the stagnation chamber: total pressure p0 and total temperature t0 imposed, the
/// outgoing invariant J− = u − 2a/(γ−1) taken from the interior.
euler::Prim stagnation_inflow(double p0, double t0, double j_minus, double g);

/// Subsonic Mach number with (A/A*)(M) = area_ratio ≥ 1 by Newton from `guess` (warm start; converges to a
/// few ulp; falls back to bracketing if Newton leaves (0, 1)).
double subsonic_mach_from_area_ratio(double area_ratio, double g, double guess);

/// The compact choked nozzle (Marble & Candel 1977): the boundary Mach number m_b is fixed by the throat,
/// entropy s = p/ρ^γ and the outgoing invariant J+ = u + 2a/(γ−1) come from the interior.
euler::Prim compact_nozzle_outflow(double m_b, double j_plus, double entropy, double g);

/// The boundary's A/A* when the ramp throat passes to a tank at p_tank: choked (1/a_eff) while
/// p_tank/p0 is below critical, else the subsonic-nozzle value (1/a_eff)·(A/A*)(M_t) — continuous at the
/// choking point.
double outlet_area_ratio(double a_eff, double p_tank, double p0_interior, double g);

/// Mass flux through an orifice per unit area and upstream total pressure / √T0, for the pressure ratio
/// r = p_downstream / p0_upstream: Γ while choked, 0 at r ≥ 1 (the bleed hole).
double orifice_flux(double r, double g);

/// The ramp throat as the duct's outlet (docs/physics.md §4): the compact choked nozzle of A_t,eff/A = a_eff
/// fed by the subsonic approach state `qa`, unchoking into the tank at p_tank when the tank is high.
struct RampOutflow {
  euler::Prim q;  ///< the boundary state
  double m_b;     ///< its Mach number (the next call's warm start)
};
RampOutflow ramp_outflow(const euler::Prim& qa, double a_eff, double p_tank, double g, double mb_guess);

}  // namespace stc::sim::boundary
