#pragma once
// The flow part of the plant behind one interface, so that the shock-capturing solver (the reference) and
// the shock-fitted one (docs/physics.md §8b) are interchangeable. The caller advances it between sample
// instants; the inputs (ramp angle, P0 set point, throat noise, hole) come from a FlowInputs it owns.
#include <span>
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
  /// Integrates to t_s and switches formation / swallow there; the state is then the one at t_s. CVODE may
  /// step on to t_stop_s ≥ t_s, the last instant where the inputs are known and smooth, and answer t_s from
  /// its dense output (the plant's inputs are known an actuator delay ahead); t_stop_s = t_s stops there.
  /// The t_stop_s of successive calls must not decrease until the next restart. Throws IntegratorError.
  virtual void advance_to(double t_s, double t_stop_s) = 0;
  void advance_to(double t_s) { advance_to(t_s, t_s); }
  virtual void set_inputs(const FlowInputs* inputs) = 0;
  /// Restarts the integration from the current state: call after a discontinuous change of the inputs
  /// (a step of a constant input), so the integrator does not step across it.
  virtual void restart() = 0;
  virtual FlowSnapshot snapshot() const = 0;
  /// Continues from a snapshot of a solver of the same configuration.
  virtual void restore(const FlowSnapshot& snap) = 0;
  virtual FlowTruth truth() const = 0;
  virtual FlowProfile profile() const = 0;
  /// What the transducers sample, at the time of the state: the core (quasi-1D) pressure at the 14 positions
  /// x_in (ascending: the stations, moved together by the chain's jitter) into p_psia, and the returned
  /// q₁ = ½γpM² (psi) of the supersonic core just ahead of the leading edge. profile() gives the same
  /// pressures at a cost per sample that matters at 10 kHz; this reads only what is needed.
  virtual double core_sample(std::span<const double, kStations> x_in, std::span<double, kStations> p_psia) const = 0;
  virtual double time_s() const = 0;
  virtual IntegratorStats stats() const = 0;
  virtual int cells() const = 0;
  virtual const char* name() const = 0;
};

}  // namespace stc::sim
