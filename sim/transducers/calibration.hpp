#pragma once
// Table G.1 (Appendix G): the 15 Endevco 8530C-50 transducers on five Endevco 136 three-channel DC amplifiers,
// each calibrated as pressure = slope × volts + intercept (Eq G.1) — LabVIEW's conversion on the rig.
//
// Channel map (the dissertation does not give one; this is our convention): DAQ channel c (0-based) is row c + 1
// of Table G.1 in its printed order, amplifier ⌊c/3⌋ + 1, sensor c mod 3 + 1. Channels 0–13 are stations 1–14
// (station 14 = P_BP is amplifier 5 sensor 2), channel 14 (amplifier 5 sensor 3) measures P0: 15 transducers
// and 14 stations (App H) leave one, and the chamber needs a pressure transducer.
#include <array>
#include <cstddef>

namespace stc::sim {

struct ChannelCalibration {
  int amplifier;               ///< 1–5
  int sensor;                  ///< 1–3
  double slope_psia_per_volt;
  double intercept_psia;
};

inline constexpr std::size_t kCalibratedChannels = 15;
inline constexpr std::size_t kP0CalibrationRow = 14;  ///< 0-based row of Table G.1 used for P0

inline constexpr std::array<ChannelCalibration, kCalibratedChannels> kTableG1 = {{
    {1, 1, 4.7394, 0.0676},  {1, 2, 4.9021, -1.1905}, {1, 3, 5.7951, 1.9487},
    {2, 1, 4.3487, 1.2576},  {2, 2, 6.2412, -0.7847}, {2, 3, 5.1196, -0.6420},
    {3, 1, 3.5097, -0.3441}, {3, 2, 3.7868, -0.3241}, {3, 3, 3.8929, 0.9003},
    {4, 1, 4.2829, 0.2102},  {4, 2, 3.5510, 0.1951},  {4, 3, 6.3234, 2.7777},
    {5, 1, 4.6602, 0.7994},  {5, 2, 5.2613, 1.9285},  {5, 3, 5.6273, -1.2128},
}};

/// Eq G.1 and its inverse.
constexpr double psia_from_volts(const ChannelCalibration& c, double volts) {
  return c.slope_psia_per_volt * volts + c.intercept_psia;
}
constexpr double volts_from_psia(const ChannelCalibration& c, double p_psia) {
  return (p_psia - c.intercept_psia) / c.slope_psia_per_volt;
}

}  // namespace stc::sim
