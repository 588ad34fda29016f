// The unstart detector of controller/stack/unstart_detector.hpp: station 1 above p1_over_tare times its tare (if it has
// one) or the measured LE upstream of x_le_min_in, `debounce` samples in a row, latches it; reset() clears it.
#include "controller/stack/unstart_detector.hpp"

#include <cmath>

#include "core/error.hpp"

namespace stc::control {

UnstartDetector::UnstartDetector(const UnstartConfig& c, double p1_tare_psia) : cfg_(c), p1_tare_(p1_tare_psia) {
  require_param(c.p1_over_tare > 1.0, "p1_over_tare", c.p1_over_tare, "> 1");
  require_param(c.debounce >= 1 && c.debounce <= 1000, "debounce", c.debounce, "1 <= debounce <= 1000");
  require_param(std::isfinite(c.x_le_min_in), "x_le_min_in", c.x_le_min_in, "a finite position");
}

bool UnstartDetector::update(const Sample& s, double x_meas_in) noexcept {
  if (latched_) return true;
  const double p1 = s.p_psia[0];
  const bool pressure = p1_tare_ > 0.0 && std::isfinite(p1) && p1 > cfg_.p1_over_tare * p1_tare_;
  const bool position = std::isfinite(x_meas_in) && x_meas_in < cfg_.x_le_min_in;
  count_ = (pressure || position) ? count_ + 1 : 0;
  if (count_ >= cfg_.debounce) latched_ = true;
  return latched_;
}

void UnstartDetector::reset() noexcept {
  count_ = 0;
  latched_ = false;
}

}  // namespace stc::control
