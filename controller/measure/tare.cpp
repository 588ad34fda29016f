// The tare's average (controller/measure/tare.hpp): readings the station screen fails are skipped, and a station gets a
// tare only when its good readings are at least `min_fraction` of the samples added.
#include "controller/measure/tare.hpp"

#include <cmath>

#include "core/error.hpp"

namespace stc::control {

TareEstimator::TareEstimator(const ScreenConfig& screen) : screen_(screen) { reset(); }

void TareEstimator::reset() {
  screen_.reset();
  sum_.fill(0.0);
  good_.fill(0);
  n_ = 0;
  p0_sum_ = 0.0;
  p0_good_ = 0;
}

void TareEstimator::add(const Sample& s) {
  const StationMask failed = screen_.update(s.p_psia);
  ++n_;
  if (std::isfinite(s.p0_psia) && s.p0_psia > 0.0) {
    p0_sum_ += s.p0_psia;
    ++p0_good_;
  }
  for (std::size_t i = 0; i < kStations; ++i) {
    if (has_station(failed, i)) continue;
    sum_[i] += s.p_psia[i];
    ++good_[i];
  }
}

Tare TareEstimator::result(double min_fraction) const {
  // The message is built only on failure: a stack calls result() on its engagement tick, which must not allocate.
  if (!(std::isfinite(min_fraction) && min_fraction > 0 && min_fraction <= 1))
    throw_out_of_range("min_fraction", min_fraction, "0 < min_fraction <= 1");
  Tare t;
  for (std::size_t i = 0; i < kStations; ++i) {
    t.samples[i] = good_[i];
    if (good_[i] > 0 && static_cast<double>(good_[i]) >= min_fraction * static_cast<double>(n_))
      t.p_psia[i] = sum_[i] / static_cast<double>(good_[i]);
  }
  if (p0_good_ > 0 && static_cast<double>(p0_good_) >= min_fraction * static_cast<double>(n_))
    t.p0_psia = p0_sum_ / static_cast<double>(p0_good_);
  return t;
}

}  // namespace stc::control
