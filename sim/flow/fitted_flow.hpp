#pragma once
// The shock-fitted quasi-1D solver (docs/physics.md §8b): FittedRhs integrated by CVODE (BDF ≤ 2, band Jacobian
// by difference quotients, a stop at every sample instant). Formation is switched between steps as in the
// captured solver; a swallow is a CVODE root (the shock reaching the hinge), after which the duct is
// supersonic to the hinge until the next formation.
#include <array>
#include <memory>
#include <vector>

#include "sim/flow/fitted_rhs.hpp"
#include "sim/flow/flow_solver.hpp"
#include "sim/flow/solver_support.hpp"

namespace stc::sim {

class FittedFlow final : public FlowSolver {
 public:
  explicit FittedFlow(const FlowConfig& config, const IntegratorOptions& options = default_options());
  ~FittedFlow() override;

  void reset(const OperatingPoint& op) override;
  using FlowSolver::advance_to;
  void advance_to(double t_s, double t_stop_s) override;
  void set_inputs(const FlowInputs* inputs) override;
  void restart() override;
  FlowSnapshot snapshot() const override;
  void restore(const FlowSnapshot& snap) override;
  FlowTruth truth() const override;
  FlowProfile profile() const override;
  double core_sample(std::span<const double, kStations> x_in, std::span<double, kStations> p_psia) const override;
  double time_s() const override;
  IntegratorStats stats() const override;
  int cells() const override { return rhs_.cells(); }
  const char* name() const override { return "fitted"; }

  OutletMode outlet_mode() const { return rhs_.outlet_mode(); }
  double swallow_area_ratio() const { return a_swallow_; }
  const FittedRhs& rhs() const { return rhs_; }

  /// BDF order 2, rtol 1e-4, set-up every 50 steps, Jacobian every 200 (as the captured solver).
  static IntegratorOptions default_options();

 private:
  void update_outlet_mode(double t_s);
  void restart_integrator(double t_nd, const std::vector<double>& y);
  void restart_here();  ///< re-initialise at the current state (a mode switch)

  FlowConfig cfg_;
  FittedRhs rhs_;
  IntegratorOptions opts_;
  FlowIntegration integration_;
  const FlowInputs* inputs_ = nullptr;
  OperatingPoint op_{};
  double a_swallow_ = 0.0;
  /// The diagnostics RHS of the current state, evaluated once however often truth() and profile() ask
  /// (the plant asks both every sample); any change of the state invalidates it.
  bool diagnose() const;
  void invalidate() { diag_valid_ = false; truth_valid_ = false; }
  mutable bool diag_valid_ = false, diag_ok_ = false, truth_valid_ = false;
  mutable FlowTruth truth_cache_{};
  /// The pressure at x (solver length) behind the shock, linear between the nodes: the post-jump state at
  /// x_s, the cell centres, the outlet at the hinge (never an interpolation across the jump); the end nodes'
  /// values beyond them. The two nodes around x are found from the uniform ξ grid, not by a search.
  double pressure_behind_shock(const double* y, double x) const;
  /// Warm starts of the upstream Mach number, one per station (truth) and per sampled position.
  mutable std::array<double, kStations> station_mach_{}, sample_mach_{};
};

}  // namespace stc::sim
