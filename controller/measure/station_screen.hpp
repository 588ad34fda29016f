#pragma once
// Failed-station detection: a NaN, an out-of-range or a stuck reading marks the station failed for
// that sample. Every estimator owns one screen (14 compares per sample: cheaper than sharing state).
#include <array>
#include <cstddef>
#include <cstdint>

#include "controller/measure/measure_config.hpp"
#include "controller/measure/sample.hpp"

namespace stc::control {

enum class StationFault : std::uint8_t { none, missing, out_of_range, stuck };

class StationScreen {
 public:
  explicit StationScreen(const ScreenConfig& config);  ///< validates it (InputError)

  /// Screens one sample; returns the failed stations. Allocation-free.
  StationMask update(const std::array<double, kStations>& p_psia);
  StationFault fault(std::size_t station) const { return fault_[station]; }
  StationMask failed() const { return failed_; }
  void reset();

 private:
  ScreenConfig cfg_;
  std::array<double, kStations> last_{};
  std::array<std::size_t, kStations> repeats_{};  ///< consecutive samples equal to `last_`, the first included
  std::array<StationFault, kStations> fault_{};
  StationMask failed_ = 0;
};

}  // namespace stc::control
