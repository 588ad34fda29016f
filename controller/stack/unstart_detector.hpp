#pragma once
// Unstart protection (PHYSICS.md §7): the duct has unstarted when the shock train's leading edge reaches the
// test-section entry — station 1's pressure rises far above its tare (the supersonic core is gone there) or
// the measured LE sits at the upstream end of the array. Either for `debounce` consecutive samples trips the
// detector, which latches until reset(): the stack then commands the safe angle.
#include <cstddef>

#include "controller/measure/sample.hpp"

namespace stc::control {

struct UnstartConfig {
  double p1_over_tare = 1.5;  ///< station 1 above this × its tare (PHYSICS.md §7, as the plant's truth flag)
  double x_le_min_in = 0.5;   ///< a measured LE upstream of this (App H's "no crossing" gives 0)
  int debounce = 50;          ///< consecutive samples: 50 ms at 1 kHz. The LE wanders ±D, so a set point near 4 in
                              ///< puts station 1 (2.57 in) behind it for tens of ms; an unstart persists
};

class UnstartDetector {
 public:
  /// `p1_tare_psia` ≤ 0 or NaN disables the pressure test.
  UnstartDetector(const UnstartConfig& c, double p1_tare_psia);
  /// One sample; returns true once tripped (and stays true until reset).
  bool update(const Sample& s, double x_meas_in) noexcept;
  bool tripped() const noexcept { return latched_; }
  void reset() noexcept;

 private:
  UnstartConfig cfg_;
  double p1_tare_;
  int count_ = 0;
  bool latched_ = false;
};

}  // namespace stc::control
