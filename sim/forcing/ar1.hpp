#pragma once
// Exact discretisation of an Ornstein–Uhlenbeck process (a first-order low-pass of white noise):
// dx = −x/τ dt + σ sqrt(2/τ) dW sampled every Δ is exactly the AR(1)
//   x_{k+1} = φ x_k + σ sqrt(1 − φ²) w_k,   φ = e^{−Δ/τ},   w_k ~ N(0, 1),
// whose stationary variance is σ² and lag-1 autocorrelation φ, whatever Δ/τ (no discretisation error, so the
// statistics do not depend on the sampling rate). A first-order band with corner f_c is the case τ = 1/(2π f_c).
#include <cmath>

namespace stc::sim {

struct Ar1 {
  double phi;    ///< e^{−Δ/τ}: the lag-1 autocorrelation
  double drive;  ///< σ sqrt(1 − φ²): the standard deviation of the innovation

  double step(double x, double w) const { return phi * x + drive * w; }
};

/// The exact AR(1) of an OU process with stationary standard deviation `sigma` and time constant `tau_s`,
/// sampled every `dt_s`. 1 − φ² is computed as −expm1(−2Δ/τ) to keep its digits when Δ ≪ τ.
/// Preconditions (checked by the callers, which name their own parameters): sigma ≥ 0, tau_s > 0, dt_s > 0.
inline Ar1 exact_ar1(double sigma, double tau_s, double dt_s) {
  return Ar1{std::exp(-dt_s / tau_s), sigma * std::sqrt(-std::expm1(-2.0 * dt_s / tau_s))};
}

}  // namespace stc::sim
