#pragma once
// Synthetic identification data with known coefficients (tests only): an APRBS-like multi-level input
// through a known difference equation, with optional white equation noise (ARX noise model), seeded.
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "controller/sysid/aprbs.hpp"
#include "controller/sysid/narx.hpp"

namespace stc::control::testdata {

/// The App D APRBS (levels 16–20 deg, hold `hold` samples) through a first-order smoothing (pole 0.85), as a
/// measured ramp angle is; `n` samples.
inline std::vector<double> ramp_like_input(std::size_t n, std::size_t hold = 100, std::vector<int> state = {1, 0, 0, 0}) {
  AprbsParams p;
  p.initial_state = std::move(state);
  const auto lv = Aprbs(p).levels(n / hold + 1);
  std::vector<double> u(n);
  double s = lv[0];
  for (std::size_t k = 0; k < n; ++k) {
    s = 0.85 * s + 0.15 * lv[k / hold];
    u[k] = s;
  }
  return u;
}

/// Uniform white input in [lo, hi].
inline std::vector<double> white_input(std::size_t n, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> u(n);
  for (auto& v : u) v = d(g);
  return u;
}

/// y(k) = model(y, u, k) + e(k), e ~ N(0, sigma²) (equation noise), y(0 … lag−1) = y0.
inline std::vector<double> simulate_with_noise(const NarxModel& m, const std::vector<double>& u, double y0,
                                               double sigma, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(0.0, 1.0);
  std::vector<double> y(u.size(), y0);
  for (std::size_t k = static_cast<std::size_t>(m.max_lag()); k < u.size(); ++k)
    y[k] = m.predict_at(y, u, k) + sigma * d(g);
  return y;
}

}  // namespace stc::control::testdata
