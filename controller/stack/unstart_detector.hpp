#pragma once
// Unstart protection (docs/physics.md §7): the duct has unstarted when the shock train's leading edge reaches the
// test-section entry — station 1's pressure rises far above its tare (the supersonic core is gone there) or
// the measured LE sits at the upstream end of the array. Either for `debounce` consecutive samples trips the
// detector, which latches until reset(): the stack then commands the safe angle.
#include <cstddef>

#include "controller/measure/sample.hpp"

namespace stc::control {

struct UnstartConfig {
  double p1_over_tare = 1.5;  ///< station 1 above this × its tare: a conservative trip (the LE ahead of station 1, still in the duct)
  double x_le_min_in = 0.5;   ///< a measured LE upstream of this (App H's "no crossing" gives 0)
  /// Consecutive samples: 250 ms at 1 kHz. The LE wanders ±D, so a set point near 4 in puts station 1 (2.57 in)
  /// behind it now and then: on the plant at Re 4.5e6/ft (run 6.10) a 50-sample debounce tripped on such an
  /// excursion within 0.5 s of engaging, with the duct started. An unstart persists (the ramp must come down far
  /// below its angle to restart, docs/physics.md §7), so waiting 250 ms costs nothing but the latency of the retract.
  int debounce = 250;
};

class UnstartDetector {
 public:
  /// `p1_tare_psia` ≤ 0 or NaN disables the pressure test.
  UnstartDetector(const UnstartConfig& c, double p1_tare_psia);
  /// One sample; returns true once tripped (and stays true until reset).
  bool update(const Sample& s, double x_meas_in) noexcept;
  bool tripped() const noexcept { return latched_; }
  void reset() noexcept;
  /// Station 1's tare from now on (≤ 0 or NaN: no pressure test).
  void set_p1_tare(double p1_tare_psia) noexcept { p1_tare_ = p1_tare_psia; }

 private:
  UnstartConfig cfg_;
  double p1_tare_;
  int count_ = 0;
  bool latched_ = false;
};

}  // namespace stc::control
