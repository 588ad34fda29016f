// The PSD method (Eq 4.13–4.15, App H.4), sliding Welch.
#include <cmath>
#include <cstdio>

#include "controller/measure/le_estimator.hpp"

namespace stc::control {
namespace {

// Validated before the members that depend on them are built (the Welch layout, the FFT plan).
const MeasureConfig& checked(const MeasureConfig& c) {
  validate(c);
  return c;
}
const PsdParams& checked(const PsdParams& p) {
  validate(p);
  return p;
}

}  // namespace

PsdEstimator::PsdEstimator(const MeasureConfig& c, const PsdParams& p)
    : cfg_(checked(c)),
      p_(checked(p)),
      screen_(c.screen),
      layout_(WelchLayout::matlab_default(p.window)),
      window_(hamming_symmetric(layout_.segment)),
      split_(0.0),
      fft_(layout_.nfft) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "psd_%.0f", std::round(p.xi * 100.0));
  name_ = buf;
  split_ = p.split * p.split_rate_hz / c.sample_rate_hz;
  // The same scale factors as Welch (one object's worth of arithmetic, so the results are the same bits).
  const Welch ref(layout_.record, c.sample_rate_hz);
  bin_scale_.resize(layout_.bins);
  for (std::size_t k = 0; k < layout_.bins; ++k) bin_scale_[k] = ref.bin_scale(k);
  slots_ = layout_.record - layout_.segment + 1;
  history_.assign(kStations * layout_.segment, 0.0);
  pgram_.assign(kStations * slots_ * layout_.bins, 0.0);
  power_.assign(layout_.bins, 0.0);
  mean_.assign(layout_.bins, 0.0);
  reset();
}

void PsdEstimator::reset() {
  screen_.reset();
  std::fill(history_.begin(), history_.end(), 0.0);
  std::fill(pgram_.begin(), pgram_.end(), 0.0);
  t_ = 0;
  last_good_.fill(0.0);
  psi_.fill(Sample::kMissing);
  good_run_.fill(0);
  reset_output(cfg_.edges.no_crossing_in);
}

double PsdEstimator::update(const Sample& s) {
  const StationMask failed = screen_.update(s.p_psia);
  const std::size_t L = layout_.segment, N = layout_.record, K = layout_.segments, B = layout_.bins;
  const std::size_t h = t_;  // this sample's index since reset
  const std::size_t leftover = N - (K - 1) * layout_.step - L;  // samples after the last segment (0 for 512)
  StationMask active_mask = 0;
  double* in = fft_.input();
  for (std::size_t i = 0; i < kStations; ++i) {
    double v;
    if (has_station(failed, i)) {
      good_run_[i] = 0;
      v = last_good_[i];
    } else {
      ++good_run_[i];
      v = last_good_[i] = s.p_psia[i];
    }
    double* hist = &history_[i * L];
    hist[h % L] = v;
    psi_[i] = Sample::kMissing;
    if (!has_station(cfg_.stations.used, i) || good_run_[i] < L) continue;
    // The segment ending now: windowed, transformed, its one-segment density kept in slot h mod slots.
    for (std::size_t n = 0; n < L; ++n) in[n] = window_[n] * hist[(h + 1 + n) % L];
    fft_.power(power_.data());
    double* pg = &pgram_[(i * slots_ + h % slots_) * B];
    for (std::size_t k = 0; k < B; ++k) pg[k] = bin_scale_[k] * power_[k];
    if (good_run_[i] < N) continue;
    // Welch over the record [h − N + 1, h]: segment q ends at h − leftover − (K − 1 − q)·step.
    for (std::size_t k = 0; k < B; ++k) mean_[k] = 0.0;
    for (std::size_t q = 0; q < K; ++q) {
      const std::size_t end = h - leftover - (K - 1 - q) * layout_.step;
      const double* seg = &pgram_[(i * slots_ + end % slots_) * B];
      for (std::size_t k = 0; k < B; ++k) mean_[k] += seg[k];
    }
    const double inv_k = 1.0 / static_cast<double>(K);
    double s2 = 0.0;
    for (std::size_t k = 0; k < B; ++k) {
      const double m = mean_[k] * inv_k;
      s2 += m * m;
    }
    psi_[i] = std::sqrt(s2 / static_cast<double>(B));  // Eq 4.14
    active_mask = static_cast<StationMask>(active_mask | (1u << i));
  }
  ++t_;
  const StationMask excluded = static_cast<StationMask>(cfg_.stations.used & ~active_mask);
  std::array<std::size_t, kStations> act;
  const std::size_t n = active_stations(active_mask, 0, act);
  std::uint32_t fl = excluded ? kLeStationExcluded : kLeOk;
  if (t_ < N) fl |= kLeWarmingUp;
  if (n < 2) return hold(fl | kLeTooFewStations, excluded);
  const Located r = psd_locate(psi_, cfg_.stations.x_in, act, n, split_, p_.xi, cfg_.edges);
  return finish(r.x_in, r.flags | fl, excluded);
}

}  // namespace stc::control
