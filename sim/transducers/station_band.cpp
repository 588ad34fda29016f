// One band of station fluctuation (sim/transducers/station_band.hpp): the correlation's Cholesky factor in plain loops
// of fixed summation order, a stationary start y ~ N(0, σ²R), and each step one correlated drive through the AR(1).
#include "sim/transducers/station_band.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stc::sim {
namespace {

// Cholesky–Banachiewicz on a 14×14 symmetric positive-definite matrix, in plain loops (a fixed summation
// order: the factor, hence every sample, is the same whatever vector instructions the build uses).
std::array<double, kStations * kStations> cholesky_of(const std::array<double, kStations * kStations>& r) {
  std::array<double, kStations * kStations> l{};
  for (std::size_t i = 0; i < kStations; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      double s = r[i * kStations + j];
      for (std::size_t k = 0; k < j; ++k) s -= l[i * kStations + k] * l[j * kStations + k];
      if (i == j) {
        // exp(−|Δx|/L) at distinct points is positive definite; s ≤ 0 means a bug, not an input
        if (!(s > 0.0)) throw std::logic_error("StationBand: correlation matrix not positive definite");
        l[i * kStations + i] = std::sqrt(s);
      } else {
        l[i * kStations + j] = s / l[j * kStations + j];
      }
    }
  }
  return l;
}

}  // namespace

StationBand::StationBand(double sigma, double corner_hz, double corr_length_in, double sample_rate_hz,
                         RandomStream& rng)
    : ar1_(exact_ar1(sigma, 1.0 / (2.0 * std::numbers::pi * corner_hz), 1.0 / sample_rate_hz)) {
  std::array<double, kStations * kStations> r{};
  for (std::size_t i = 0; i < kStations; ++i)
    for (std::size_t j = 0; j < kStations; ++j) {
      const double dx = std::fabs(kStationX_in[i] - kStationX_in[j]);
      r[i * kStations + j] = i == j ? 1.0 : (corr_length_in > 0.0 ? std::exp(-dx / corr_length_in) : 0.0);
    }
  chol_ = cholesky_of(r);
  correlated_drive(rng, y_);
  for (double& y : y_) y *= sigma;  // stationary start: y ~ N(0, σ² R)
}

void StationBand::correlated_drive(RandomStream& rng, std::array<double, kStations>& out) const {
  std::array<double, kStations> w;
  rng.fill_normal(w.data(), w.size());
  for (std::size_t i = 0; i < kStations; ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j <= i; ++j) s += chol_[i * kStations + j] * w[j];
    out[i] = s;
  }
}

void StationBand::step(RandomStream& rng) {
  std::array<double, kStations> d;
  correlated_drive(rng, d);
  for (std::size_t i = 0; i < kStations; ++i) y_[i] = ar1_.step(y_[i], d[i]);
}

}  // namespace stc::sim
