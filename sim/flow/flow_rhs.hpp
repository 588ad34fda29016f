#pragma once
// The method-of-lines right-hand side of the quasi-1D duct (docs/physics.md §2, §4, §5, §8): conservative cell
// states A·[ρ, ρu, E], MUSCL on primitive variables with van Albada, HLLC, the geometric source p dA/dx,
// Fanning wall friction, the Mach-switched dispersion flux, the bleed orifice, the stagnation chamber
// and the vacuum tank as lumped states at the two ends of the vector so that the Jacobian stays banded.
//
// State layout (size 3N + 2): y[0] = P0 of the chamber, y[1 + 3i + v] = cell i's A·(ρ, ρu, E), y[3N + 1] =
// the tank pressure; all in solver units (Scales). Cell i depends on cells i−2..i+2: half-bandwidths 8.
// No allocation and no search per call; strictly local (the LE is found outside, in FlowTruth).
#include <vector>

#include "sim/flow/euler.hpp"
#include "sim/flow/flow_config.hpp"
#include "sim/flow/flow_inputs.hpp"
#include "sim/flow/geometry.hpp"
#include "sim/flow/rig_laws.hpp"
#include "sim/flow/scales.hpp"
#include "sim/integrator/ode_system.hpp"

namespace stc::sim {

/// How the duct ends at the ramp hinge (docs/physics.md §4).
enum class OutletMode {
  supersonic,  ///< before formation (or after a swallow): everything extrapolated
  choked,      ///< the compact choked ramp throat (falls back to an orifice to the tank when unchoked)
  fixed_pressure,  ///< verification only: a static exit pressure imposed on subsonic outflow
};

/// What the last call of rhs() computed at the boundaries (for truth outputs and tests).
struct BoundaryDiagnostics {
  double mdot_in = 0, mdot_out = 0, mdot_bleed = 0;  ///< solver units
  double a_eff = 0, m_b = 0, cf = 0;
  euler::Prim inlet{}, outlet{};
};

class FlowRhs final : public OdeSystem {
 public:
  FlowRhs(const FlowConfig& config, const Geometry& geometry);

  /// Sets the scales and the nominal operating point (the Reynolds number that scales C_f).
  void set_operating_point(const Scales& scales, double p0_nominal_psia, double t0_R);
  void set_inputs(const FlowInputs* inputs) { inputs_ = inputs; }
  void set_outlet_mode(OutletMode mode) { mode_ = mode; }
  /// The exit pressure of OutletMode::fixed_pressure, solver units.
  void set_exit_pressure(double p_nd) { p_exit_nd_ = p_nd; }
  OutletMode outlet_mode() const { return mode_; }

  std::size_t size() const override { return static_cast<std::size_t>(3 * n_ + 2); }
  int upper_bandwidth() const override { return 8; }
  int lower_bandwidth() const override { return 8; }
  RhsStatus rhs(double t, const double* y, double* ydot) const override;
  /// rhs() for an observer (truth outputs): fills diagnostics() but leaves the warm start of the boundary's
  /// Newton solve as the integrator left it, so that looking at the plant never changes its trajectory —
  /// not even in the last bit.
  RhsStatus evaluate_for_diagnostics(double t, const double* y, double* ydot) const {
    const double guess = mb_guess_;
    const RhsStatus st = rhs(t, y, ydot);
    mb_guess_ = guess;
    return st;
  }

  static constexpr int kChamber = 0;
  int cell_offset(int i) const { return 1 + 3 * i; }
  int tank_index() const { return 3 * n_ + 1; }

  /// A_t,eff / A of the ramp throat (docs/physics.md §4) at the regulator set point p0_psia (its Reynolds number).
  double ramp_area_ratio(double phi_deg, double throat_noise, double p0_psia) const;
  /// Fanning C_f at the regulator set point p0_psia (∝ Re^−0.2 with Re ∝ P0 at fixed T0).
  double friction_coefficient(double p0_psia) const;
  /// Primitive state of cell i from y (no checks).
  euler::Prim primitive(const double* y, int i) const;
  const BoundaryDiagnostics& diagnostics() const { return diag_; }
  const Geometry& geometry() const { return geo_; }
  const Scales& scales() const { return sc_; }
  const FlowConfig& config() const { return cfg_; }

 private:
  FlowConfig cfg_;
  Geometry geo_;
  Scales sc_{};
  const FlowInputs* inputs_ = nullptr;
  OutletMode mode_ = OutletMode::supersonic;
  int n_;
  double gamma_;
  double sub_factor_;
  LumpedCoefficients k_;
  double astar_nd_ = 0, gamma_choke_ = 0;
  RigLaws laws_;
  double p_exit_nd_ = 0.5;
  int bleed_cell_ = -1;
  double hole_area_nd_ = 0;
  // Scratch, sized once (rhs() is const and allocation-free; one FlowRhs per thread).
  mutable std::vector<euler::Prim> w_;       // cells with two ghosts each side
  mutable std::vector<double> slope_;        // 3 per cell (per unit length)
  mutable std::vector<double> af_;           // A·F per face, 3 per face
  mutable double mb_guess_ = 0.5;
  mutable BoundaryDiagnostics diag_;
};

}  // namespace stc::sim
