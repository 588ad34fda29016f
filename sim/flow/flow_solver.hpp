#pragma once
// The flow part of the plant behind one interface, so that the shock-capturing solver (the reference) and
// the shock-fitted one (docs/physics.md §8b) are interchangeable. The caller advances it between sample
// instants; the inputs (ramp angle, P0 set point, throat noise, hole) come from a FlowInputs it owns.
#include <vector>

#include "sim/flow/flow_inputs.hpp"
#include "sim/flow/flow_truth.hpp"
#include "sim/integrator/cvode_integrator.hpp"

namespace stc::sim {

struct OperatingPoint {
  double p0_psia = 23.64;  ///< regulator set point at the start (Table 5.1's high-Re runs)
  double t0_R = 520.0;
};

/// Everything needed to continue a run later or elsewhere (checkpoints, benchmarks from a settled state).
struct FlowSnapshot {
  OperatingPoint op;
  double t_s = 0;
  int outlet_mode = 0;
  std::vector<double> y;
};

class FlowSolver {
 public:
  virtual ~FlowSolver() = default;
  /// The started tare flow (ramp down, outlet supersonic), chamber at P0, at t = 0.
  virtual void reset(const OperatingPoint& op) = 0;
  /// Integrates to t_s exactly (a stop time); switches formation / swallow there. Throws IntegratorError.
  virtual void advance_to(double t_s) = 0;
  virtual void set_inputs(const FlowInputs* inputs) = 0;
  /// Restarts the integration from the current state: call after a discontinuous change of the inputs
  /// (a step of a constant input), so the integrator does not step across it.
  virtual void restart() = 0;
  virtual FlowSnapshot snapshot() const = 0;
  /// Continues from a snapshot of a solver of the same configuration.
  virtual void restore(const FlowSnapshot& snap) = 0;
  virtual FlowTruth truth() const = 0;
  virtual FlowProfile profile() const = 0;
  virtual double time_s() const = 0;
  virtual IntegratorStats stats() const = 0;
  virtual int cells() const = 0;
  virtual const char* name() const = 0;
};

}  // namespace stc::sim
