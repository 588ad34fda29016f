#pragma once
// Argument checks for the gas-dynamics functions. Each failure is an InputError that names the parameter
// (as the command line spells it) and its valid range, so a bad value never becomes a NaN downstream.
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::sim::gas {

/// The largest Mach number accepted. Far beyond where a calorically perfect gas means anything, but it keeps
/// every relation finite in double precision.
inline constexpr double kMachMax = 100.0;
/// Ratios of specific heats accepted: 1 < γ ≤ 1.7 (a monatomic gas is 5/3).
inline constexpr double kGammaMax = 1.7;

using stc::throw_out_of_range;  // core/error.hpp

inline void require_gamma(double gamma) {
  if (!(std::isfinite(gamma) && gamma > 1.0 && gamma <= kGammaMax))
    throw_out_of_range("gamma", gamma, "1 < gamma <= 1.7");
}
inline void require_mach(double mach) {
  if (!(std::isfinite(mach) && mach > 0.0 && mach <= kMachMax))
    throw_out_of_range("mach", mach, "0 < mach <= 100");
}
inline void require_supersonic(double mach) {
  if (!(std::isfinite(mach) && mach > 1.0 && mach <= kMachMax))
    throw_out_of_range("mach", mach, "a supersonic Mach number, 1 < mach <= 100");
}

}  // namespace stc::sim::gas
