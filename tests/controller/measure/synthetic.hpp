#pragma once
// Synthetic wall-pressure profiles with a known leading edge, for the measurement tests.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "controller/measure/sample.hpp"

namespace stc::control::test {

inline double clamp01(double u) { return std::min(1.0, std::max(0.0, u)); }

/// p(x) = p_up + (p_dn − p_up) · clamp((x − x_le + a) / 2a): a linear rise of half-width a centred on x_le.
/// Where both stations around a level's crossing lie on the ramp (a ≥ 2 spacings does it for 25–75 %), linear
/// interpolation between stations is exact: the ξ crossing of the rise is at x_le − a + 2aξ when P_1 = p_up and
/// P_max = p_dn, i.e. x_le − a ≥ x_1 and x_le + a ≤ x_14.
struct RampProfile {
  double x_le_in;
  double half_width_in = 2.5;
  double p_up_psia = 4.0;
  double p_dn_psia = 14.0;
  double at(double x_in) const {
    return p_up_psia + (p_dn_psia - p_up_psia) * clamp01((x_in - x_le_in + half_width_in) / (2 * half_width_in));
  }
  Sample sample(const std::array<double, kStations>& x = kRigStationX_in) const {
    Sample s;
    for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = at(x[i]);
    return s;
  }
};

/// A non-uniform tare (the inlet's pressure bump at 3–5 in) for the ratio method.
inline std::array<double, kStations> bumpy_tare() {
  std::array<double, kStations> t{};
  for (std::size_t i = 0; i < kStations; ++i) {
    const double x = kRigStationX_in[i];
    t[i] = 4.1 + 0.6 * std::exp(-(x - 4.0) * (x - 4.0)) + 0.02 * static_cast<double>(i);
  }
  return t;
}

/// A deterministic uniform sequence on [−1, 1) (64-bit LCG, Knuth's MMIX constants).
struct Lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1.0p-52 - 1.0;
  }
};

}  // namespace stc::control::test
