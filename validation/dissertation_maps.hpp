#pragma once
// The dissertation's static maps that the plant is calibrated against (Hutzler 2011, Ch V; docs/reference.md).
// x in inches, φ in degrees, P_BP/P0 dimensionless.
#include <cmath>

namespace stc::validation {

/// One of Eq 5.16–5.18: x_LE = c3 φ³ + c2 φ² + c1 φ + c0 at one Reynolds number (Table 5.1 runs 5.3–5.8).
struct RampMap {
  const char* equation;
  double re_per_ft;
  double p0_psia, t0_R;  ///< the runs' operating point (Table 5.1, mean of the two runs)
  double c3, c2, c1, c0;
  double x_in(double phi_deg) const { return ((c3 * phi_deg + c2) * phi_deg + c1) * phi_deg + c0; }
};

inline constexpr RampMap kEq5_16{"5.16", 4.47e6, 14.855, 512.5, -0.0021, -0.0613, 1.4294, 13.067};
inline constexpr RampMap kEq5_17{"5.17", 5.97e6, 19.63, 511.0, 0.0129, -0.8111, 13.8224, -52.6362};
inline constexpr RampMap kEq5_18{"5.18", 7.24e6, 23.64, 511.5, -0.0031, -0.0762, 2.9557, 0.1990};
inline constexpr RampMap kRampMaps[] = {kEq5_16, kEq5_17, kEq5_18};

/// Eq 5.15: x_LE/D = −213.477 r² + 161.196 r − 22.972, r = P_BP/P0 (D = 2.5 in).
inline double eq5_15_x_in(double r) { return 2.5 * ((-213.477 * r + 161.196) * r - 22.972); }

/// Eq 5.15 inverted on its descending branch (r above the vertex 0.37755, x_LE below 18.65 in).
inline double eq5_15_p_ratio(double x_in) {
  const double a = -213.477, b = 161.196, c = -22.972 - x_in / 2.5;
  return (-b - std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
}

}  // namespace stc::validation
