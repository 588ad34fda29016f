#pragma once
// The ramp actuator advanced sample by sample outside CVODE: command delay + exact segments. After
// begin_sample(φ_cmd) at instant t_k it answers φ(t) and dφ/dt(t) for any t in [t_k, t_{k+1}] — the C¹ signal
// the flow solver integrates against — and the next begin_sample moves on from the segment's end state.
//
// The transport delay makes the future known: the command issued at t_k reaches the servo at t_{k+d}, so after
// begin_sample(u_k) the angle is determined up to the horizon t_{k+d+1}. The actuator keeps that window as a
// ring of d + 2 exact segments — interval j built from interval j − 1's end state under set point
// clamp(g·u_{j−d}), one slot spare so that a command may be pushed before its interval moves on — which lets
// the flow's integrator step across sample instants (CVODE's dense output) instead of stopping at each (a new
// command changes only φ'' at a sample instant, φ and φ' stay continuous), and a plant run ahead of its
// commands by up to d samples (push_command / next_interval).
//
// Inside CVODE the lead uses the parts instead: CommandDelay::push at each t_k, v = setpoint_deg(delayed_deg()),
// RampActuator::rhs for the two states. Both ways solve the same ODE (tested against each other).
#include <cstdint>
#include <vector>

#include "sim/actuator/actuator_segment.hpp"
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
  /// ends the current interval and builds the exact segment of interval k + d, the one this command acts on.
  /// The same as push_command(command_deg) then next_interval(). Throws InputError for a non-finite
  /// command. Never allocates.
  void begin_sample(double command_deg);

  /// The two halves, for a plant that runs ahead of its commands (hal's sim backend, up to the delay):
  /// push_command issues the next command in order (the p-th since reset builds interval p + d); it may run
  /// at most one ahead of next_interval (std::logic_error beyond: its slot would still be in use).
  void push_command(double command_deg);
  /// Moves on to the next interval; std::logic_error unless its segment is built (commands_pushed() ≥
  /// k + 1 − d for the new k).
  void next_interval();
  std::int64_t commands_pushed() const { return pushed_; }
  /// The last instant up to which the angle is known now: the end of the last segment built (t_{k+d+1}
  /// when the commands keep pace, begin_sample).
  double known_until_s() const { return instant_s(pushed_ + static_cast<std::int64_t>(delay_)); }

  /// φ, dφ/dt and the state at t in [interval_begin_s(), known_until_s()]: the current interval and the d ahead
  /// of it. A t outside by more than 1e-9 of a period is std::out_of_range (a programming error).
  double phi_deg(double t_s) const;
  double rate_deg_per_s(double t_s) const;
  ActuatorState state(double t_s) const;
  /// The angle sensor's reading at t (the DAQ samples it at t_{k+1}, the interval's end, before the next
  /// begin_sample).
  double measured_deg(double t_s) const { return model_.measured_deg(state(t_s)); }

  double interval_begin_s() const { return instant_s(k_); }
  /// t_k + T, as the plant has always computed its sample instants (a last-bit change of the stop times
  /// changes the stopping path's step count by tens of per cent: BENCHMARKS.md).
  double interval_end_s() const { return interval_begin_s() + model_.params().sample_period_s; }
  std::size_t delay_samples() const { return delay_; }
  std::int64_t sample_index() const { return k_; }  ///< k of the current interval (−1 before the first)
  double setpoint_deg() const { return segment_of(k_).setpoint_deg(); }  ///< the current interval's
  const ActuatorSegment& segment() const { return segment_of(k_); }      ///< the current interval's
  const RampActuator& model() const { return model_; }

 private:
  /// t_j from the integer j, not by accumulating T: no drift over a long run.
  double instant_s(std::int64_t j) const { return t0_s_ + static_cast<double>(j) * model_.params().sample_period_s; }
  std::size_t slot(std::int64_t j) const;  // interval j's place in ring_
  const ActuatorSegment& segment_of(std::int64_t j) const { return ring_[slot(j)]; }
  /// The interval holding t in the window and the time from its start.
  std::int64_t locate(double t_s, double* tau_s) const;

  RampActuator model_;
  std::size_t delay_;                   // d, in samples
  std::vector<ActuatorSegment> ring_;   // d + 2 segments; interval j at ring_[(j + 1) mod (d + 2)]
  double t0_s_ = 0.0;
  std::int64_t k_ = -1;
  std::int64_t pushed_ = 0;  // commands pushed since reset
};

}  // namespace stc::sim
