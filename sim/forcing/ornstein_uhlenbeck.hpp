#pragma once
// Smooth stochastic forcing for inside the ODE (docs/physics.md §6): an Ornstein–Uhlenbeck process generated as its
// exact AR(1) at knots every Δ and evaluated between knots by cubic Hermite interpolation, so that the forcing is
// C¹ in time (linearly interpolated noise raised BDF error-test failures 20× in the prototype).
//
// Knot k sits at t_k = t0 + kΔ, k = −1, 0, 1, …; the knot at t0 − Δ exists so that the slope at t0 has a left
// neighbour. The slope at knot k is the central difference m_k = (x_{k+1} − x_{k−1}) / (2Δ) (Catmull–Rom), so the
// interpolant through [t_k, t_{k+1}] needs knots k−1 … k+2. The process starts stationary (x_{−1} ~ N(0, σ²)).
//
// Knots are generated ahead in windows (generate_until) from the process's own RandomStream; a knot once
// generated never changes, and the sequence does not depend on how the windows were cut. value() and
// derivative_per_s() are const and pure on the generated window. The last `capacity_knots` knots are kept in
// a ring buffer allocated once: the integrator only looks back to its last accepted step.
//
// The knots carry the exact statistics; between knots the interpolant's variance dips slightly (mid-interval
// 0.95 σ² at τ = 5Δ, 0.99 σ² at τ = 20Δ, 0.64 σ² for uncorrelated knots), the price of smoothness.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/forcing/ar1.hpp"
#include "sim/forcing/random_stream.hpp"

namespace stc::sim {

struct OrnsteinUhlenbeckParams {
  double sigma = 0.0;            ///< stationary standard deviation, in the unit of the value (n_A: relative)
  double tau_s = 0.01;           ///< correlation time
  double knot_dt_s = 1e-3;       ///< Δ; 1 kHz knots cost the same as 10 kHz ones (docs/physics.md §6)
  double t0_s = 0.0;             ///< start of the evaluable window
  std::size_t capacity_knots = 4096;  ///< knots kept (≥ 4): the look-back is (capacity − 3) Δ
};

class OrnsteinUhlenbeck {
 public:
  /// Throws InputError for sigma < 0, tau_s ≤ 0, knot_dt_s ≤ 0, a non-finite t0_s or capacity_knots < 4.
  OrnsteinUhlenbeck(const OrnsteinUhlenbeckParams& params, std::uint64_t seed);

  /// Generates knots until value(t_s) may be called (nothing if that is already so). Never allocates.
  void generate_until(double t_s);

  /// The interpolant and its time derivative at t_s. Precondition: window_begin_s() ≤ t_s ≤ window_end_s();
  /// otherwise std::out_of_range (a programming error: generate ahead of the integrator's stop time).
  double value(double t_s) const;
  double derivative_per_s(double t_s) const;

  double window_begin_s() const;  ///< earliest evaluable time (t0, or later once old knots were dropped)
  double window_end_s() const;    ///< latest evaluable time (the last knot but one)

  std::int64_t first_knot() const { return first_; }  ///< oldest knot index kept
  std::int64_t last_knot() const { return last_; }    ///< newest knot index generated
  double knot_time_s(std::int64_t k) const;
  double knot_value(std::int64_t k) const;  ///< precondition: first_knot() ≤ k ≤ last_knot()
  const Ar1& ar1() const { return ar1_; }
  const OrnsteinUhlenbeckParams& params() const { return params_; }

 private:
  struct Local {  // interval [t_k, t_{k+1}] and the position s in it, 0 ≤ s ≤ 1
    std::int64_t k;
    double s;
  };
  Local locate(double t_s) const;
  double stored(std::int64_t k) const;
  std::int64_t interval_of(double t_s) const;

  OrnsteinUhlenbeckParams params_;
  Ar1 ar1_;
  RandomStream rng_;
  std::vector<double> ring_;  // knot k at ring_[(k + 1) mod capacity]
  std::int64_t first_ = -1;
  std::int64_t last_ = -1;
};

}  // namespace stc::sim
