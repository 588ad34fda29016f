#pragma once
// The controller's input, one per sample (docs/design.md, "The data flow"): the 14 wall pressures already converted
// to psia (hal/ does the volts → psia of Table G.1), P0, T0 and the measured ramp angle. A reading that did
// not arrive is NaN; the measurement screens every station (station_screen.hpp) before using it.
//
// The default station positions are the rig's (docs/reference.md, "Transducer stations"): x_i = 2.566 + 1.188 (i − 1)
// in, i = 1 … 14; 1–13 on the floor centreline, 14 the back-pressure transducer P_BP on the side wall. The
// controller may not include sim/ (docs/design.md, "which way the arrows run"), so the numbers are repeated here and
// app/cmd_measure.cpp static_asserts that they equal sim::kStationX_in. Indices are 0-based.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace stc::control {

inline constexpr std::size_t kStations = 14;
inline constexpr std::size_t kBackPressureStation = 13;  ///< P_BP (station 14), 0-based

/// The rig's station positions, in.
inline constexpr std::array<double, kStations> kRigStationX_in = [] {
  std::array<double, kStations> x{};
  for (std::size_t i = 0; i < kStations; ++i) x[i] = 2.566 + 1.188 * static_cast<double>(i);
  return x;
}();

struct Sample {
  static constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
  double t_s = 0.0;
  std::array<double, kStations> p_psia = filled(kMissing);  ///< stations 1–14 (14 = P_BP); NaN: no reading
  double p0_psia = kMissing;
  double t0_R = kMissing;
  double phi_meas_deg = kMissing;

  static constexpr std::array<double, kStations> filled(double v) {
    std::array<double, kStations> a{};
    a.fill(v);
    return a;
  }
};

/// A set of stations as bits: bit i is station i + 1.
using StationMask = std::uint16_t;
inline constexpr StationMask kAllStations = (1u << kStations) - 1u;
constexpr bool has_station(StationMask m, std::size_t i) { return (m >> i) & 1u; }

}  // namespace stc::control
