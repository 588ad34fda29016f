// The validate() overloads of controller/measure/measure_config.hpp, one per configuration block, each throwing
// stc::InputError with the parameter and its valid range; and active_stations(), the used stations not excluded, in
// upstream-to-downstream order.
#include "controller/measure/measure_config.hpp"

#include <bit>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {

void validate(const MeasureConfig& c) {
  const auto& st = c.stations;
  if ((st.used & ~kAllStations) != 0 || std::popcount(static_cast<unsigned>(st.used)) < 2)
    throw_out_of_range("stations_used", st.used, "a mask of at least 2 of the 14 stations (bits 0-13)");
  double prev = -INFINITY;
  for (std::size_t i = 0; i < kStations; ++i) {
    if (!std::isfinite(st.x_in[i]))
      throw_out_of_range("station_x_in", st.x_in[i], "a finite position (in) for every station");
    if (!has_station(st.used, i)) continue;
    if (!(st.x_in[i] > prev))
      throw_out_of_range("station_x_in", st.x_in[i],
                         "positions increasing from upstream to downstream over the used stations");
    prev = st.x_in[i];
  }
  require_param(st.back_pressure_station < kStations, "back_pressure_station",
                static_cast<double>(st.back_pressure_station), "a station index 0-13");
  for (std::size_t i = 0; i < kStations; ++i) {
    const double lo = c.screen.p_min_psia[i], hi = c.screen.p_max_psia[i];
    require_param(std::isfinite(lo), "p_min_psia", lo, "a finite pressure");
    require_param(std::isfinite(hi) && hi > lo, "p_max_psia", hi, "a finite pressure above p_min_psia");
  }
  require_param(c.screen.stuck_samples != 1, "stuck_samples", 1.0, "0 (off) or at least 2 samples");
  require_param(std::isfinite(c.edges.no_crossing_in), "no_crossing_in", c.edges.no_crossing_in, "a finite position");
  require_param(std::isfinite(c.edges.at_first_station_in), "at_first_station_in", c.edges.at_first_station_in,
                "a finite position");
  require_param(std::isfinite(c.edges.min_rise_ratio) && c.edges.min_rise_ratio >= 0, "min_rise_ratio",
                c.edges.min_rise_ratio, "a ratio >= 0 (0: off)");
  require_param(c.edges.subsonic_p1_over_p0 > 0 && c.edges.subsonic_p1_over_p0 < 1, "subsonic_p1_over_p0",
                c.edges.subsonic_p1_over_p0, "0 < ratio < 1");
  require_param(std::isfinite(c.sample_rate_hz) && c.sample_rate_hz > 0 && c.sample_rate_hz <= 1e6,
                "sample_rate_hz", c.sample_rate_hz, "0 < sample_rate_hz <= 1e6");
}

void validate(const RatioParams& p) {
  require_param(std::isfinite(p.pr_des) && p.pr_des > 0 && p.pr_des <= 100, "pr_des", p.pr_des, "0 < pr_des <= 100");
}

void validate(const RiseParams& p) {
  require_param(std::isfinite(p.xi) && p.xi > 0 && p.xi < 1, "xi", p.xi, "0 < xi < 1");
}

void validate(const SigmaParams& p) {
  require_param(p.window >= 3 && p.window <= (1u << 20), "sigma_window", static_cast<double>(p.window),
                "3 <= sigma_window <= 1048576 samples");
  require_param(std::isfinite(p.lower) && p.lower > 0, "sigma_lower", p.lower, "a positive ratio");
  require_param(std::isfinite(p.upper) && p.upper > p.lower, "sigma_upper", p.upper, "a ratio above sigma_lower");
  require_param(std::isfinite(p.sigma_des) && p.sigma_des > 0, "sigma_des", p.sigma_des, "a positive ratio");
}

void validate(const PsdParams& p) {
  require_param(p.window >= 18 && p.window <= (1u << 20), "psd_window", static_cast<double>(p.window),
                "18 <= psd_window <= 1048576 samples");
  require_param(std::isfinite(p.split) && p.split > 0, "psd_split", p.split, "a positive PSD RMS (psia^2/Hz)");
  require_param(std::isfinite(p.split_rate_hz) && p.split_rate_hz > 0, "psd_split_rate_hz", p.split_rate_hz,
                "a positive rate");
  require_param(std::isfinite(p.xi) && p.xi > 0 && p.xi < 1, "xi", p.xi, "0 < xi < 1");
}

void validate(const PolynomialParams& p) {
  require_param(p.degree <= 3, "degree", static_cast<double>(p.degree), "0 <= degree <= 3");
  for (std::size_t k = 0; k <= p.degree; ++k)
    require_param(std::isfinite(p.c[k]), "coefficients", p.c[k], "finite coefficients");
}

PolynomialParams polynomial_params(const std::vector<double>& ascending, const char* param) {
  require_param(!ascending.empty() && ascending.size() <= 4, param, static_cast<double>(ascending.size()),
                "1 to 4 coefficients, ascending powers");
  PolynomialParams p;
  p.degree = ascending.size() - 1;
  for (std::size_t k = 0; k < ascending.size(); ++k) {
    require_param(std::isfinite(ascending[k]), param, ascending[k], "finite coefficients");
    p.c[k] = ascending[k];
  }
  return p;
}

std::size_t active_stations(StationMask used, StationMask excluded, std::array<std::size_t, kStations>& out) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < kStations; ++i)
    if (has_station(used, i) && !has_station(excluded, i)) out[n++] = i;
  return n;
}

UsedSpan used_span(const StationConfig& stations) {
  UsedSpan span;
  bool any = false;
  for (std::size_t i = 0; i < kStations; ++i) {
    if (!has_station(stations.used, i)) continue;
    if (!any) span.first_in = stations.x_in[i];
    span.last_in = stations.x_in[i];
    any = true;
  }
  if (!any) throw InputError("stations", "no station is used; expected at least one");
  return span;
}

}  // namespace stc::control
