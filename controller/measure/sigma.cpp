// The standard-deviation method (Eq 4.8–4.12, App H.3).
#include <algorithm>
#include <cmath>

#include "controller/measure/le_estimator.hpp"

namespace stc::control {

SigmaEstimator::SigmaEstimator(const MeasureConfig& c, const SigmaParams& p)
    : cfg_(c), p_(p), screen_(c.screen), name_("sigma") {
  validate(c);
  validate(p);
  ring_.assign(p.window * kStations, 0.0);
  reset();
}

void SigmaEstimator::reset() {
  screen_.reset();
  std::fill(ring_.begin(), ring_.end(), 0.0);
  pos_ = filled_ = since_refresh_ = 0;
  shift_.fill(0.0);
  sum_.fill(0.0);
  sum2_.fill(0.0);
  last_good_.fill(0.0);
  sigma_.fill(Sample::kMissing);
  good_run_.fill(0);
  state_ = {Sample::kMissing, Sample::kMissing};
  reset_output(cfg_.edges.no_crossing_in);
}

void SigmaEstimator::refresh_sums() {
  // Exact sums of the window about its own mean: no rounding carried over from earlier windows.
  const std::size_t w = filled_;
  for (std::size_t i = 0; i < kStations; ++i) {
    double m = 0.0;
    for (std::size_t k = 0; k < w; ++k) m += ring_[k * kStations + i];
    m /= static_cast<double>(w);
    shift_[i] = m;
    double s = 0.0, s2 = 0.0;
    for (std::size_t k = 0; k < w; ++k) {
      const double d = ring_[k * kStations + i] - m;
      s += d;
      s2 += d * d;
    }
    sum_[i] = s;
    sum2_[i] = s2;
  }
  since_refresh_ = 0;
}

double SigmaEstimator::update(const Sample& s) {
  const StationMask failed = screen_.update(s.p_psia);
  const std::size_t w = p_.window;
  const bool first = filled_ == 0;
  for (std::size_t i = 0; i < kStations; ++i) {
    double v;
    if (has_station(failed, i)) {
      good_run_[i] = 0;
      v = last_good_[i];  // a finite stand-in; the station stays inactive until it leaves the window
    } else {
      ++good_run_[i];
      v = last_good_[i] = s.p_psia[i];
    }
    if (first) shift_[i] = v;
    double& slot = ring_[pos_ * kStations + i];
    if (filled_ == w) {
      const double d = slot - shift_[i];
      sum_[i] -= d;
      sum2_[i] -= d * d;
    }
    const double d = v - shift_[i];
    sum_[i] += d;
    sum2_[i] += d * d;
    slot = v;
  }
  pos_ = pos_ + 1 == w ? 0 : pos_ + 1;
  if (filled_ < w) ++filled_;
  if (++since_refresh_ >= w) refresh_sums();

  // σ_i (Eq 4.9, N − 1 normalisation) for the stations whose whole window is good.
  StationMask active_mask = 0;
  const double nw = static_cast<double>(w);
  for (std::size_t i = 0; i < kStations; ++i) {
    sigma_[i] = Sample::kMissing;
    if (!has_station(cfg_.stations.used, i) || good_run_[i] < w) continue;
    const double var = (sum2_[i] - sum_[i] * sum_[i] / nw) / (nw - 1.0);
    sigma_[i] = std::sqrt(var > 0.0 ? var : 0.0);
    active_mask = static_cast<StationMask>(active_mask | (1u << i));
  }
  const StationMask excluded = static_cast<StationMask>(cfg_.stations.used & ~active_mask);
  std::array<std::size_t, kStations> act;
  const std::size_t n = active_stations(active_mask, 0, act);
  std::uint32_t fl = excluded ? kLeStationExcluded : kLeOk;
  if (filled_ < w) fl |= kLeWarmingUp;
  if (n < 2) return hold(fl | kLeTooFewStations, excluded);
  // Normalised by the first active station (station 1 when healthy): the thresholds are ratios.
  const double ref = sigma_[act[0]];
  if (!(ref > 0.0)) return hold(fl | kLeTooFewStations, excluded);
  std::array<double, kStations> ratio{};
  for (std::size_t j = 0; j < n; ++j) ratio[act[j]] = sigma_[act[j]] / ref;
  const Located r = sigma_locate(ratio, cfg_.stations.x_in, act, n, p_, cfg_.edges, state_);
  return finish(r.x_in, r.flags | fl, excluded);
}

}  // namespace stc::control
