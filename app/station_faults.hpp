#pragma once
// Broken stations for `stc measure`, as a rig has them: a dead channel (its reading NaN in every sample), a
// stuck one (its reading frozen, bit for bit, from one sample on, which the screen's stuck test must catch)
// and a gain drift (its pressure times G, over the whole run or from one sample on, after the tare). They act on
// the psia the estimators and the tare see, never on the truth the frames are scored against.
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "controller/measure/sample.hpp"

namespace stc::app {

struct StationFaults {
  control::StationMask dead = 0;
  control::StationMask stuck = 0;
  std::array<double, control::kStations> gain = control::Sample::filled(1.0);
  std::size_t gain_from_k = 0;  ///< the first sample the gains act on (0: the whole run, the tare included)
  /// Set by freeze(): the first stuck sample and the stuck stations' values from it on.
  std::size_t stuck_from_k = std::numeric_limits<std::size_t>::max();
  std::array<double, control::kStations> stuck_psia = control::Sample::filled(control::Sample::kMissing);

  /// The stuck stations hold, from sample `k` on, what they read in `at_k` (sample k with the gains applied).
  void freeze(std::size_t k, const control::Sample& at_k);
  /// Sample `k` as the broken stations give it: the gains, then the stuck values, then the dead NaNs.
  void apply(control::Sample& s, std::size_t k) const;
};

/// The options' text: `dead` and `stuck` station numbers 1–14, `gain` N:G with G > 0 finite (one gain per
/// station). A bad item is InputError naming its option (dead_station, stuck_station, gain_station).
StationFaults parse_station_faults(const std::vector<std::string>& dead, const std::vector<std::string>& stuck,
                                   const std::vector<std::string>& gain);

/// 1-based station numbers, comma-separated ("3,7"), or "none".
std::string stations_text(control::StationMask m);
/// The gains other than 1 as N:G, comma-separated ("3:1.1"), or "none".
std::string gains_text(const StationFaults& f);

}  // namespace stc::app
