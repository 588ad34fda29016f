// run_to_steady() and static_map() (sim/flow/steady.hpp holds the convergence test): each check's truth compared with
// the one a window earlier, kept in a short queue; the sweep restarts the solver at each angle from the last point.
#include "sim/flow/steady.hpp"

#include <chrono>
#include <cmath>
#include <deque>

namespace stc::sim {

SteadyResult run_to_steady(FlowSolver& solver, const SteadyCriteria& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double t_start = solver.time_s();
  const auto lag = static_cast<std::size_t>(std::lround(c.window_s / c.check_s));
  std::deque<FlowTruth> history;
  SteadyResult res;
  int k = 0;
  for (;;) {
    ++k;
    const double t = t_start + k * c.check_s;
    solver.advance_to(t);
    FlowTruth tr = solver.truth();
    history.push_back(tr);
    if (history.size() > lag + 1) history.pop_front();
    res.truth = tr;
    res.settle_time_s = t - t_start;
    if (res.settle_time_s >= c.min_time_s && history.size() == lag + 1) {
      const FlowTruth& old = history.front();
      const double p0 = tr.p0_psia;
      const bool still = std::fabs(tr.x_le_in - old.x_le_in) <= c.tol_x_in &&
                         std::fabs(tr.p_bp_psia - old.p_bp_psia) <= c.tol_p_rel * p0 &&
                         std::fabs(tr.p0_psia - old.p0_psia) <= c.tol_p_rel * p0;
      const double imbalance = tr.mdot_in_kg_s + tr.mdot_bleed_kg_s - tr.mdot_out_kg_s;
      const bool balanced = std::fabs(imbalance) <= c.tol_mdot_rel * tr.mdot_in_kg_s;
      if (still && balanced) {
        res.converged = true;
        break;
      }
    }
    if (res.settle_time_s >= c.max_time_s) break;
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

std::vector<SteadyResult> static_map(FlowSolver& solver, ConstantInputs& inputs, const OperatingPoint& op,
                                     const std::vector<double>& phi_deg, const SteadyCriteria& criteria) {
  inputs.set_p0_psia(op.p0_psia);
  inputs.set_phi_deg(0.0);
  solver.set_inputs(&inputs);
  solver.reset(op);
  std::vector<SteadyResult> out;
  for (double phi : phi_deg) {
    inputs.set_phi_deg(phi);
    solver.restart();
    out.push_back(run_to_steady(solver, criteria));
  }
  return out;
}

}  // namespace stc::sim
