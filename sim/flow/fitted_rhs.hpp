#pragma once
// The shock-fitted quasi-1D duct (docs/physics.md §8b): the leading shock is a state, x_s, not a jump between
// cells, so the right-hand side stays smooth while it moves (the captured solver's Newton failures came
// from the shock crossing cells).
//
//  - upstream of x_s the supersonic flow is quasi-steady and exact (UpstreamFlow);
//  - at x_s a partial jump to the relative Mach number M⁺ (mass and energy conserved) whose speed ẋ_s makes
//    the post-jump J⁻ = u − 2a/(γ−1) equal the J⁻ extrapolated from the first two cells; the face passes
//    the pre-shock flux through the moving face, F₁ − ẋ_s U₁, so it is exactly conservative;
//  - from x_s to the hinge, N_d cells on ξ = (x − x_s)/(x_h − x_s) moving with w = (1 − ξ) ẋ_s: the
//    conservative equations d(L U)/dt + ∂(A F − w U)/∂ξ = L S, L = x_h − x_s (the geometric conservation
//    law holds exactly), HLLC in the face frame, unlimited MUSCL (no jump is left inside), the same
//    friction, dispersion and bleed as the captured solver; the compact choked ramp throat at the hinge.
//
// State layout (size 3 N_d + 3): y[0] = chamber P0, y[1] = x_s, y[2 + 3j + v] = L·A·(ρ, ρu, E) of cell j,
// y[3 N_d + 2] = tank pressure; solver units (Scales). The band Jacobian (half-bandwidths 8) leaves out x_s's
// reach beyond its neighbours, which Newton does not need (docs/physics.md §8b).
#include <vector>

#include "sim/flow/euler.hpp"
#include "sim/flow/flow_config.hpp"
#include "sim/flow/flow_inputs.hpp"
#include "sim/flow/flow_rhs.hpp"  // OutletMode
#include "sim/flow/rig_laws.hpp"
#include "sim/flow/scales.hpp"
#include "sim/flow/upstream_flow.hpp"
#include "sim/integrator/ode_system.hpp"

namespace stc::sim {

struct FittedDiagnostics {
  double mdot_in = 0, mdot_out = 0, mdot_bleed = 0;  ///< solver units
  double a_eff = 0, m_b = 0, cf = 0;
  double shock_speed = 0;  ///< ẋ_s, solver units
  euler::Prim pre{}, post{}, outlet{};
};

class FittedRhs final : public OdeSystem {
 public:
  explicit FittedRhs(const FlowConfig& config);

  void set_operating_point(const Scales& scales, double p0_nominal_psia, double t0_R);
  void set_inputs(const FlowInputs* inputs) { inputs_ = inputs; }
  /// supersonic: no train, only the lumped volumes evolve; choked: the fitted train.
  void set_outlet_mode(OutletMode mode) { mode_ = mode; }
  OutletMode outlet_mode() const { return mode_; }

  std::size_t size() const override { return static_cast<std::size_t>(3 * n_ + 3); }
  int upper_bandwidth() const override { return 8; }
  int lower_bandwidth() const override { return 8; }
  RhsStatus rhs(double t, const double* y, double* ydot) const override;
  /// One root while a train sits in the duct: the shock reaching swallow_offset_in from the hinge.
  std::size_t num_roots() const override { return 1; }
  void roots(double t, const double* y, double* g) const override;
  /// The boundaries of rhs() alone (chamber, shock, hinge, hole: diagnostics() as rhs() leaves it, without
  /// the cells' fluxes), leaving every warm start as it was: looking at the plant never changes its
  /// trajectory, and costs a fraction of an RHS.
  RhsStatus evaluate_for_diagnostics(double t, const double* y) const;

  static constexpr int kChamber = 0;
  static constexpr int kShock = 1;
  int cell_offset(int j) const { return 2 + 3 * j; }
  int tank_index() const { return 3 * n_ + 2; }
  int cells() const { return n_; }

  /// Writes the train as it forms: the shock `offset_in` upstream of the hinge, every cell at the state
  /// behind a normal shock in the upstream flow there. y[0] and the tank must already be set.
  void form_train(double t, double* y, double offset_in) const;
  /// The upstream flow at the n positions x[] (solver lengths, ascending) for the state y at time t,
  /// marching one warm start along them (none is kept); or, with `m_guess`, one warm start per position,
  /// read and updated (a caller that asks at the same places every sample converges in one iteration).
  void upstream_states(double t, const double* y, const double* x, std::size_t n, euler::Prim* out,
                       double* m_guess = nullptr) const;
  euler::Prim upstream_state(double t, const double* y, double x) const {
    euler::Prim q{};
    upstream_states(t, y, &x, 1, &q);
    return q;
  }
  /// Cell j's primitive state and centre (solver length).
  euler::Prim primitive(const double* y, int j) const;
  double cell_x(const double* y, int j) const;
  double x_hinge() const { return x_hinge_; }
  double x_swallow() const { return x_hinge_ - nondim(cfg_.fitted.swallow_offset_in); }

  /// The post-jump state for shock speed s from the pre-shock state q1 (relative Mach M⁺, or the full
  /// Rankine–Hugoniot jump when fitted.m_plus ≤ 0).
  euler::Prim jump(const euler::Prim& q1, double s) const;
  double ramp_area_ratio(double phi_deg, double noise, double p0_psia) const {
    return laws_.ramp_area_ratio(phi_deg, noise, p0_psia);
  }
  double friction_coefficient(double p0_psia) const { return laws_.friction_coefficient(p0_psia); }
  const FittedDiagnostics& diagnostics() const { return diag_; }
  const Scales& scales() const { return sc_; }
  const FlowConfig& config() const { return cfg_; }
  const UpstreamFlow& upstream() const { return up_; }
  double x_in(double x_nd) const { return x_nd * l_ref_in_; }
  double nondim(double x_in) const { return x_in / l_ref_in_; }

 private:
  struct Geo {
    double area, perimeter, friction_mask;
  };
  Geo geometry_at(double x) const;
  UpstreamConditions upstream_conditions(double t_s, double cf, const double* y, double x_s, double* mdot_hole) const;
  double hole_mass_flow(double open, const euler::Prim& q) const;  ///< + in, − out (and its enthalpy below)
  double hole_cdf(double x) const;  ///< the fraction of the hole's source kernel upstream of x
  double solve_shock_speed(const euler::Prim& q1, double j_minus) const;
  /// rhs(), or with ydot == nullptr its boundaries only (evaluate_for_diagnostics).
  RhsStatus evaluate(double t, const double* y, double* ydot) const;
  /// Faces 0 … N−1 into flux_ (the hinge's, face N, is the boundary's), from the primitives in w_.
  void interior_fluxes(const euler::Prim& q1, double s, double x_s, double len) const;
  /// The cells' residuals from flux_ and w_: flux differences, area source, friction.
  void cell_residuals(double* ydot, double x_s, double len, double cf) const;

  FlowConfig cfg_;
  UpstreamFlow up_;
  RigLaws laws_;
  Scales sc_{};
  const FlowInputs* inputs_ = nullptr;
  OutletMode mode_ = OutletMode::supersonic;
  int n_;
  double g_, l_ref_in_, area_ts_, x_hinge_;
  LumpedCoefficients k_;
  double x_hole_ = 0, hole_width_ = 0, hole_area_nd_ = 0;
  // Scratch, sized once; warm starts of the three scalar solves.
  mutable std::vector<euler::Prim> w_;
  mutable std::vector<double> slope_, flux_;
  mutable double s_guess_ = 0.0, m_shock_guess_ = 1.6, m_hole_guess_ = 1.7, mb_guess_ = 0.5;
  mutable double observer_guess_[4] = {0.0, 1.6, 1.7, 0.5};  ///< the same four for evaluate_for_diagnostics
  mutable FittedDiagnostics diag_;
};

}  // namespace stc::sim
