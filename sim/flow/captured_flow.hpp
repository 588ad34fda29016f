#pragma once
// The shock-capturing quasi-1D solver: FlowRhs integrated by CVODE (BDF ≤ 2, band Jacobian by difference
// quotients, a stop at every sample instant). The formation switch and the swallow hysteresis act between
// steps, with a re-initialisation of CVODE (docs/physics.md §4).
#include <memory>
#include <vector>

#include "sim/flow/flow_rhs.hpp"
#include "sim/flow/flow_solver.hpp"
#include "sim/flow/solver_support.hpp"

namespace stc::sim {

class CapturedFlow final : public FlowSolver {
 public:
  explicit CapturedFlow(const FlowConfig& config, const IntegratorOptions& options = default_options());
  ~CapturedFlow() override;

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
  int cells() const override { return rhs_.geometry().cells(); }
  const char* name() const override { return "captured"; }

  /// A_t,eff/A above which a formed train is swallowed: the throat passes the flow behind a normal shock at
  /// the hinge, 1/(A/A*)(M2(M_hinge)), M_hinge from the tare Fanno flow.
  double swallow_area_ratio() const { return a_swallow_; }
  OutletMode outlet_mode() const { return rhs_.outlet_mode(); }
  /// Verification only: end the duct in a fixed static exit pressure (no ramp, no formation logic).
  void impose_exit_pressure(double p_psia);
  const FlowRhs& rhs() const { return rhs_; }

  /// docs/physics.md §8's measured knobs: BDF order 2, rtol 1e-4, no step cap, set-up every 50 steps,
  /// Jacobian every 200.
  static IntegratorOptions default_options();

 private:
  void update_outlet_mode(double t_s);
  void restart_integrator(double t_nd, const std::vector<double>& y);
  void restart_here();  ///< re-initialise at the current state (a mode switch)

  FlowConfig cfg_;
  FlowRhs rhs_;
  IntegratorOptions opts_;
  FlowIntegration integration_;
  const FlowInputs* inputs_ = nullptr;
  OperatingPoint op_{};
  double a_swallow_ = 0.0;
  mutable std::vector<double> scratch_;  // a ydot for diagnostics
};

}  // namespace stc::sim
