// The failed-station screen of controller/measure/station_screen.hpp, per station and sample: NaN is missing, a reading
// outside (p_min, p_max) is out of range, and `stuck_samples` bit-identical readings in a row are stuck.
#include "controller/measure/station_screen.hpp"

#include <cmath>

namespace stc::control {

StationScreen::StationScreen(const ScreenConfig& config) : cfg_(config) {
  MeasureConfig c;
  c.screen = config;
  validate(c);
  reset();
}

void StationScreen::reset() {
  last_.fill(Sample::kMissing);
  repeats_.fill(0);
  fault_.fill(StationFault::none);
  failed_ = 0;
}

StationMask StationScreen::update(const std::array<double, kStations>& p) {
  StationMask failed = 0;
  for (std::size_t i = 0; i < kStations; ++i) {
    const double v = p[i];
    StationFault f = StationFault::none;
    if (std::isnan(v)) {
      f = StationFault::missing;
      repeats_[i] = 0;
    } else {
      // Bit-for-bit equal to the previous reading: one more repeat (a railed channel is caught by the range).
      repeats_[i] = (v == last_[i]) ? repeats_[i] + 1 : 1;
      if (!(v > cfg_.p_min_psia[i] && v < cfg_.p_max_psia[i]))
        f = StationFault::out_of_range;
      else if (cfg_.stuck_samples != 0 && repeats_[i] >= cfg_.stuck_samples)
        f = StationFault::stuck;
    }
    last_[i] = v;
    fault_[i] = f;
    if (f != StationFault::none) failed = static_cast<StationMask>(failed | (1u << i));
  }
  failed_ = failed;
  return failed;
}

}  // namespace stc::control
