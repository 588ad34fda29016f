// The two interpolation methods: pressure ratio against the tare (Eq 4.3–4.4, H.1) and pressure rise
// (Eq 4.5–4.7, H.2).
#include <cmath>
#include <cstdio>

#include "controller/measure/le_estimator.hpp"

namespace stc::control {
namespace {

std::string level_name(const char* family, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s_%.0f", family, std::round(v * 100.0));
  return buf;
}

}  // namespace

RatioEstimator::RatioEstimator(const MeasureConfig& c, const RatioParams& p, const Tare& tare)
    : cfg_(c), p_(p), screen_(c.screen), name_(level_name("ratio", p.pr_des)) {
  validate(c);
  validate(p);
  set_tare(tare);
  reset();
}

void RatioEstimator::set_tare(const Tare& tare) noexcept {
  no_tare_ = 0;
  for (std::size_t i = 0; i < kStations; ++i) {
    const double t = tare.p_psia[i];
    if (std::isfinite(t) && t > 0) {
      tare_psia_[i] = t;
    } else {
      tare_psia_[i] = 1.0;  // never used: the station is always excluded
      no_tare_ = static_cast<StationMask>(no_tare_ | (1u << i));
    }
  }
}

void RatioEstimator::reset() {
  screen_.reset();
  reset_output(cfg_.edges.no_crossing_in);
}

double RatioEstimator::update(const Sample& s) {
  const StationMask excluded = static_cast<StationMask>((screen_.update(s.p_psia) | no_tare_) & cfg_.stations.used);
  std::array<std::size_t, kStations> act;
  const std::size_t n = active_stations(cfg_.stations.used, excluded, act);
  const std::uint32_t ex_flag = excluded ? kLeStationExcluded : kLeOk;
  if (n < 2) return hold(ex_flag | kLeTooFewStations, excluded);
  // Eq 4.3: PR_i = P_i / P_tare,i.
  std::array<double, kStations> pr{};
  for (std::size_t j = 0; j < n; ++j) pr[act[j]] = s.p_psia[act[j]] / tare_psia_[act[j]];
  const Located r = first_crossing(pr, cfg_.stations.x_in, act, n, p_.pr_des, cfg_.edges);
  return finish(r.x_in, r.flags | ex_flag, excluded);
}

RiseEstimator::RiseEstimator(const MeasureConfig& c, const RiseParams& p)
    : cfg_(c), p_(p), screen_(c.screen), name_(level_name("rise", p.xi)) {
  validate(c);
  validate(p);
  reset();
}

void RiseEstimator::reset() {
  screen_.reset();
  reset_output(cfg_.edges.no_crossing_in);
}

double RiseEstimator::update(const Sample& s) {
  const StationMask excluded = static_cast<StationMask>(screen_.update(s.p_psia) & cfg_.stations.used);
  std::array<std::size_t, kStations> act;
  const std::size_t n = active_stations(cfg_.stations.used, excluded, act);
  const std::uint32_t ex_flag = excluded ? kLeStationExcluded : kLeOk;
  if (n < 2) return hold(ex_flag | kLeTooFewStations, excluded);
  // Eq 4.6: P_des = P_1 + ξ (P_max − P_1), P_1 the first active station.
  const double p1 = s.p_psia[act[0]];
  double pmax = p1;
  for (std::size_t j = 1; j < n; ++j) pmax = std::max(pmax, s.p_psia[act[j]]);
  // No shock in view (EdgeRule::min_rise_ratio): the rise over the array is the supersonic one.
  if (pmax < cfg_.edges.min_rise_ratio * p1) {
    if (std::isfinite(s.p0_psia) && s.p0_psia > 0 && p1 > cfg_.edges.subsonic_p1_over_p0 * s.p0_psia)
      return finish(cfg_.edges.at_first_station_in, kLeFirstStation | ex_flag, excluded);  // all subsonic
    return finish(cfg_.edges.no_crossing_in, kLeNoCrossing | ex_flag, excluded);
  }
  const double level = p1 + p_.xi * (pmax - p1);
  const Located r = first_crossing(s.p_psia, cfg_.stations.x_in, act, n, level, cfg_.edges);
  return finish(r.x_in, r.flags | ex_flag, excluded);
}

}  // namespace stc::control
