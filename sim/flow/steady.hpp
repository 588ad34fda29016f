#pragma once
// Steady solutions by time marching (the transient run to rest), and the static map x_LE(φ), P_BP(φ) as a
// quasi-static sweep — the ramp raised in steps as in runs 5.3–5.8, each point started from the last.
//
// Convergence test (docs/cli/plant.md, `stc plant steady`): every `check_s` of simulated time the LE position,
// P_BP/P0 and the chamber P0 are compared with their values one `window_s` earlier; the state is steady when
// |Δx_LE| ≤ tol_x_in, |ΔP_BP|/P0 ≤ tol_p_rel and |ΔP0|/P0 ≤ tol_p_rel over the window and the mass flows
// balance, |ṁ_in − ṁ_out − ṁ_bleed| ≤ tol_mdot_rel ṁ_in.
#include <vector>

#include "sim/flow/flow_solver.hpp"

namespace stc::sim {

struct SteadyCriteria {
  double check_s = 0.01;
  double window_s = 0.05;
  double tol_x_in = 0.005;
  double tol_p_rel = 2e-5;
  double tol_mdot_rel = 1e-4;
  double min_time_s = 0.1;
  double max_time_s = 5.0;
};

struct SteadyResult {
  FlowTruth truth;
  bool converged = false;
  double settle_time_s = 0;  ///< simulated time this point took
  double wall_s = 0;         ///< wall-clock time this point took
};

/// Runs `solver` at constant inputs from its current state until steady (or max_time_s). The inputs must be
/// the ConstantInputs the solver was given.
SteadyResult run_to_steady(FlowSolver& solver, const SteadyCriteria& criteria = {});

/// The static map over the given angles (ascending for a raise, as on the rig), from the tare state at `op`.
std::vector<SteadyResult> static_map(FlowSolver& solver, ConstantInputs& inputs, const OperatingPoint& op,
                                     const std::vector<double>& phi_deg, const SteadyCriteria& criteria = {});

}  // namespace stc::sim
