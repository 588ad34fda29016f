#pragma once
// The ramp actuator advanced sample by sample outside CVODE: command delay + exact segments. After
// begin_sample(φ_cmd) at instant t_k it answers φ(t) and dφ/dt(t) for any t in [t_k, t_{k+1}] — the C¹ signal
// the flow solver integrates against — and the next begin_sample moves on from the segment's end state.
//
// Inside CVODE the lead uses the parts instead: CommandDelay::push at each t_k, v = setpoint_deg(delayed_deg()),
// RampActuator::rhs for the two states. Both ways solve the same ODE (tested against each other).
#include <cstdint>

#include "sim/actuator/actuator_segment.hpp"
#include "sim/actuator/command_delay.hpp"
#include "sim/actuator/ramp_actuator.hpp"

namespace stc::sim {

class DelayedRampActuator {
 public:
  /// Throws what RampActuator throws. The ramp starts at rest under command 0 at t = 0.
  explicit DelayedRampActuator(const RampActuatorParams& params);

  /// At rest under `command_deg`, held for ever before `t_s` (the history is full of it). Until the first
  /// begin_sample the current interval is [t_s − T, t_s], at rest.
  void reset(double t_s, double command_deg);

  /// The command issued at the next sample instant t_k = t_s + kT (k = 0 for the first call after reset):
  /// ends the current interval, pushes the command, builds the exact segment over [t_k, t_{k+1}].
  /// Throws InputError for a non-finite command. Never allocates.
  void begin_sample(double command_deg);

  /// φ, dφ/dt and the state at t in the current interval [interval_begin_s(), interval_end_s()]; a t outside
  /// by more than 1e-9 of a period is std::out_of_range (a programming error).
  double phi_deg(double t_s) const;
  double rate_deg_per_s(double t_s) const;
  ActuatorState state(double t_s) const;
  /// The angle sensor's reading at t in the current interval (the DAQ samples it at t_{k+1}, the interval's end,
  /// before the next begin_sample).
  double measured_deg(double t_s) const { return model_.measured_deg(state(t_s)); }

  double interval_begin_s() const;
  double interval_end_s() const { return interval_begin_s() + model_.params().sample_period_s; }
  std::int64_t sample_index() const { return k_; }  ///< k of the current interval (−1 before the first)
  double setpoint_deg() const { return segment_.setpoint_deg(); }
  const ActuatorSegment& segment() const { return segment_; }
  const RampActuator& model() const { return model_; }

 private:
  double local(double t_s) const;

  RampActuator model_;
  CommandDelay delay_;
  ActuatorSegment segment_;
  double t0_s_ = 0.0;
  std::int64_t k_ = -1;
};

}  // namespace stc::sim
