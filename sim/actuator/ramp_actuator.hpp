#pragma once
// The ramp actuator of Eq 3.1 (§3.3): G(s) = K/(s + a)² · e^(−T_d s), K = 27225 /s², a = 164.9 /s, T_d = 18 ms,
// as continuous states, with the hardware's limits and the measured angle's offset.
//
// Realisation: K/(s + a)² = g · a/(s + a) · a/(s + a) with g = K/a² (= 1.00121: Eq 3.1's DC gain is not exactly
// 1, and is kept as published). Two first-order lags in series,
//     lag' = a (v − lag),     φ' = clamp(a (lag − φ), −r, +r),
// where v = clamp(g · u_delayed, φ_min, φ_max) is the servo's set point. Why this pair of states rather than
// (position, rate):
//  - position limits are exact and smooth: a lag driven by a set point inside [φ_min, φ_max] from a state
//    inside stays inside, so clipping the set point keeps lag and φ within the stops without clamping a state
//    (a clamped state would give CVODE a discontinuous right-hand side);
//  - the rate limit r (the servo valve's flow limit) is a saturation of φ' itself, so the right-hand side stays
//    Lipschitz-continuous and φ(t) stays C¹ (the flow solver needs φ and φ' continuous);
//  - without saturation it is exactly Eq 3.1, so its zero-order-hold discretisation at 1 kHz is Eq 3.2.
// The transport delay acts on the command (CommandDelay): the rig's 18 ms are 18 samples at 1 kHz, 180 at
// 10 kHz; the delay must be a whole number of sample periods so that every change of v falls on a sample
// instant, where the integrator stops anyway (CVodeSetStopTime).
#include <cstddef>
#include <limits>
#include <span>

#include "sim/actuator/actuator_segment.hpp"

namespace stc::sim {

struct RampActuatorParams {
  double gain_per_s2 = 27225.0;  ///< K of Eq 3.1
  double pole_per_s = 164.9;     ///< a of Eq 3.1: the double pole at −a (26 Hz; −3 dB at 17 Hz; §3.3 says "10 Hz")
  double delay_s = 0.018;        ///< T_d of Eq 3.1: a whole number of sample periods
  double sample_period_s = 1e-3; ///< the DAQ's period: commands change only at its instants
  /// Travel of the ramp. 0 deg is the ramp lying flat (retracted for the tare, §3.2.1, and the safe state);
  /// 25 deg is past unstart (≈ 21–21.5°, docs/physics.md §7), so that the plant can be driven into it. The
  /// controller's narrower command range (9–21° in Ch VI's surrogate) is the controller's business.
  double phi_min_deg = 0.0;
  double phi_max_deg = 25.0;
  /// Slew-rate limit of the servo. The dissertation gives none; Eq 3.1 alone raises the ramp from flat to
  /// 17.5° with a 10–90 % rise of 20 ms — "approximately 20 ms" in §4 — so a binding limit would contradict the
  /// text: off by default (infinite), a parameter for studies.
  double rate_max_deg_per_s = std::numeric_limits<double>::infinity();
  /// φ_meas = φ + offset. §6.5: "approximately 0.2 deg. error" of φ_Ctl − φ_Meas (Fig 6.9), i.e. the measured
  /// angle reads low; modelled as a steady offset of the angle sensor, −0.2 deg (the sign is our reading).
  double meas_offset_deg = -0.2;
};

/// The model: parameters and const evaluations only. Its states live where the caller integrates them —
/// inside CVODE (derivative / rhs) or in DelayedRampActuator (exact segments).
class RampActuator {
 public:
  static constexpr std::size_t kStates = 2;  ///< [φ_deg, lag_deg], in this order in rhs()

  /// Throws InputError for non-positive or non-finite K, a, sample period; a negative delay or one that is not
  /// a whole number of periods; φ_min ≥ φ_max; a non-positive rate limit; |offset| > 5 deg.
  explicit RampActuator(const RampActuatorParams& params);

  const RampActuatorParams& params() const { return params_; }
  double dc_gain() const { return gain_; }                    ///< g = K/a²
  std::size_t delay_samples() const { return delay_samples_; }

  /// The servo set point v for the delayed command u (deg): clamp(g·u, φ_min, φ_max).
  double setpoint_deg(double delayed_command_deg) const;
  /// The state at rest under a command held for ever: φ = lag = setpoint_deg(command).
  ActuatorState rest_state(double command_deg) const;

  /// d/dt of the state (deg/s) at set point v.
  ActuatorState derivative(const ActuatorState& x, double setpoint_deg) const;
  /// The same for an ODE solver's arrays: x = [φ_deg, lag_deg], dxdt in deg/s.
  void rhs(std::span<const double, kStates> x, double setpoint_deg, std::span<double, kStates> dxdt) const;
  /// dφ/dt at state x (the rate limit applied).
  double rate_deg_per_s(const ActuatorState& x) const;
  /// What the angle sensor reads at state x.
  double measured_deg(const ActuatorState& x) const { return x.phi_deg + params_.meas_offset_deg; }

  /// The exact solution from x0 over [0, h_s] with set point v held (h_s defaults to one sample period).
  ActuatorSegment segment(const ActuatorState& x0, double setpoint_deg) const;
  ActuatorSegment segment(const ActuatorState& x0, double setpoint_deg, double h_s) const;

 private:
  RampActuatorParams params_;
  double gain_;
  std::size_t delay_samples_;
};

}  // namespace stc::sim
