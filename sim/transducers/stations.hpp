#pragma once
// The rig's 14 transducer stations (docs/reference.md, "Transducer stations"): x_i = 2.566 + 1.188 (i − 1) in,
// i = 1 … 14 (2.566 … 18.010 in); 1–13 on the floor centreline, 14 the back-pressure transducer P_BP on the
// side wall (§4.4). The spacing is 1.188 in = 47.6 % of D (§4.2). Indices here are 0-based.
#include <array>
#include <cstddef>

namespace stc::sim {

inline constexpr std::size_t kStations = 14;
inline constexpr std::size_t kBackPressureStation = 13;  ///< P_BP, 0-based
inline constexpr double kDuctHeight_in = 2.5;           ///< D (§1.5)
inline constexpr double kStationSpacing_in = 1.188;

constexpr double station_x_in(std::size_t i) { return 2.566 + kStationSpacing_in * static_cast<double>(i); }

inline constexpr std::array<double, kStations> kStationX_in = [] {
  std::array<double, kStations> x{};
  for (std::size_t i = 0; i < kStations; ++i) x[i] = station_x_in(i);
  return x;
}();

}  // namespace stc::sim
