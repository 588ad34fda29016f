#pragma once
// One band of wall-pressure fluctuation at the 14 stations: a first-order low-pass of white noise (an OU
// process, sampled exactly as an AR(1) at the DAQ rate — sim/forcing/ar1.hpp) at every station, with the
// stations' drives correlated as exp(−|x_i − x_j| / L) (docs/physics.md §6: L = 0.5 D downstream of the LE).
// Because every station has the same AR(1) coefficient, the filtered outputs have exactly the drives'
// correlation, at every lag-0 instant. The correlation's Cholesky factor is computed once, at construction.
//
// Values are dimensionless (relative to the dynamic pressure); the chain scales them by q₁.
#include <array>
#include <cstddef>

#include "sim/forcing/ar1.hpp"
#include "sim/forcing/random_stream.hpp"
#include "sim/transducers/stations.hpp"

namespace stc::sim {

class StationBand {
 public:
  /// sigma: stationary standard deviation; corner_hz: the band's −3 dB frequency (τ = 1/(2π f_c));
  /// corr_length_in: L (0: independent stations). Starts from the stationary distribution (one draw per
  /// station from `rng`). Preconditions checked by the chain: sigma ≥ 0, corner_hz > 0, rate > 0, L ≥ 0.
  StationBand(double sigma, double corner_hz, double corr_length_in, double sample_rate_hz, RandomStream& rng);

  /// One sample: 14 draws from `rng`. Never allocates.
  void step(RandomStream& rng);

  double value(std::size_t station) const { return y_[station]; }
  const std::array<double, kStations>& values() const { return y_; }
  const Ar1& ar1() const { return ar1_; }
  /// The lower Cholesky factor of the correlation matrix, row-major (tests check L Lᵀ = R).
  const std::array<double, kStations * kStations>& cholesky() const { return chol_; }

 private:
  void correlated_drive(RandomStream& rng, std::array<double, kStations>& out) const;

  Ar1 ar1_;
  std::array<double, kStations * kStations> chol_{};
  std::array<double, kStations> y_{};
};

}  // namespace stc::sim
