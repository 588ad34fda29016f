#pragma once
// The tare (§3.2.1, §4.1.1): each station's time-averaged pressure with flow established and the ramp down
// ("approximately two seconds of data"), the denominator of the pressure-ratio method. Readings the screen
// rejects are left out of the average; a station with too few good readings has no tare (NaN) and the ratio
// method excludes it.
#include <array>
#include <cstddef>

#include "controller/measure/measure_config.hpp"
#include "controller/measure/sample.hpp"
#include "controller/measure/station_screen.hpp"

namespace stc::control {

struct Tare {
  std::array<double, kStations> p_psia = Sample::filled(Sample::kMissing);  ///< NaN: no tare for the station
  std::array<std::size_t, kStations> samples{};                            ///< good readings averaged
  double p0_psia = Sample::kMissing;  ///< P0 over the same samples (NaN: too few readings): what the tare scales with
};

class TareEstimator {
 public:
  explicit TareEstimator(const ScreenConfig& screen);
  void add(const Sample& s);  ///< allocation-free
  /// The averages; a station needs at least `min_fraction` of the samples added to be good (default: half).
  Tare result(double min_fraction = 0.5) const;
  std::size_t samples() const { return n_; }
  void reset();

 private:
  StationScreen screen_;
  std::array<double, kStations> sum_{};
  std::array<std::size_t, kStations> good_{};
  std::size_t n_ = 0;
  double p0_sum_ = 0;
  std::size_t p0_good_ = 0;
};

}  // namespace stc::control
