#pragma once
// The exact solution of the actuator's ODE over one sample interval with its set point held: the stepper for use
// outside CVODE, and φ(τ), dφ/dt(τ) anywhere inside the interval as a C¹ signal for the flow solver.
//
// With v held the lag is lag(τ) = v + (lag₀ − v) e^{−aτ}. While the rate limit is slack φ has the closed form
// φ(τ) = v + [(φ₀ − v) + a (lag₀ − v) τ] e^{−aτ} (Eq 3.1's zero-order hold exactly); while it binds,
// φ(τ) = φ₀ ± r τ. The switching instants are found by bisection on stretches where the switching function is
// monotone (its one extremum is known in closed form), so none is missed. A critically damped lag pair crosses
// into saturation at most twice per interval (after a reversal it cannot re-saturate), hence ≤ 5 pieces.
#include <array>
#include <cstddef>

namespace stc::sim {

/// The actuator's continuous state (both in deg): φ, the ramp angle, and the first lag's output
/// (RampActuator explains the realisation).
struct ActuatorState {
  double phi_deg;
  double lag_deg;
};

class ActuatorSegment {
 public:
  static constexpr std::size_t kMaxPieces = 8;

  /// a: pole (1/s), r: rate limit (deg/s, may be infinite), v: set point (deg), h: interval length (s).
  ActuatorSegment(const ActuatorState& x0, double setpoint_deg, double pole_per_s, double rate_max_deg_per_s,
                  double h_s);

  double length_s() const { return h_; }
  double setpoint_deg() const { return v_; }
  /// The state, φ and dφ/dt at τ in [0, length_s()] from the interval's start (τ is clamped into it).
  ActuatorState state(double tau_s) const;
  double phi_deg(double tau_s) const { return state(tau_s).phi_deg; }
  double rate_deg_per_s(double tau_s) const;
  ActuatorState end_state() const { return state(h_); }
  std::size_t pieces() const { return n_; }  ///< 1 unless the rate limit bound somewhere

 private:
  struct Piece {
    double tau0_s;  // start of the piece in the interval
    int mode;       // 0: linear; +1 / −1: rate limit binding upwards / downwards
    ActuatorState x0;
  };
  int mode_at(const ActuatorState& x) const;
  double lag_at(double tau_s) const;
  double linear_end(const Piece& p) const;     // where a linear piece saturates (or h)
  double saturated_end(const Piece& p) const;  // where a saturated piece lets go (or h)
  ActuatorState evolve(const Piece& p, double tau_s) const;
  const Piece& piece_at(double tau_s) const;

  double a_, r_, v_, h_, lag0_;
  std::array<Piece, kMaxPieces> pieces_{};
  std::size_t n_ = 0;
};

}  // namespace stc::sim
