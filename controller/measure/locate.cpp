// The location rules of controller/measure/locate.hpp on the active stations: the first crossing of a level (H.1/H.2,
// interpolated back to the previous active station), the σ method's three assumptions (H.3, the last pair carried over)
// and the PSD level between the upstream mean and the downstream maximum (H.4).
#include "controller/measure/locate.hpp"

#include <cmath>

namespace stc::control {

const char* to_string(LeState s) noexcept {
  switch (s) {
    case LeState::upstream: return "upstream";
    case LeState::beyond: return "beyond";
    case LeState::no_train: return "no_train";
    case LeState::in_array: break;
  }
  return "in_array";
}

Located first_crossing(const std::array<double, kStations>& v, const std::array<double, kStations>& x_in,
                       const std::array<std::size_t, kStations>& active, std::size_t n, double level,
                       const EdgeRule& edges) {
  // H.1/H.2: I = find(v >= level); isempty → 0; min(I) == 1 → 24; else interp1 between min(I) − 1 and min(I).
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = active[j];
    if (!(v[i] >= level)) continue;
    if (j == 0) return {edges.at_first_station_in, kLeFirstStation};
    const std::size_t h = active[j - 1];  // v[h] < level <= v[i]: the denominator is positive
    const double w = (level - v[h]) / (v[i] - v[h]);
    return {x_in[h] + w * (x_in[i] - x_in[h]), kLeOk};
  }
  return {edges.no_crossing_in, kLeNoCrossing};
}

Located sigma_locate(const std::array<double, kStations>& s, const std::array<double, kStations>& x_in,
                     const std::array<std::size_t, kStations>& active, std::size_t n, const SigmaParams& p,
                     const EdgeRule& edges, SigmaState& state) {
  // [MaxSamp, MaxInd] = max(StdDevArray): the first maximum.
  std::size_t jmax = 0;
  for (std::size_t j = 1; j < n; ++j)
    if (s[active[j]] > s[active[jmax]]) jmax = j;
  // H.3: MaxInd == 1 → 0, MaxInd == 14 → 24 (the same values as the ratio/rise edge rules).
  if (jmax == 0) return {edges.no_crossing_in, kLeFirstStation};
  if (jmax == n - 1) return {edges.at_first_station_in, kLeLastStation};
  const std::size_t i0 = active[jmax - 1], i1 = active[jmax], i2 = active[jmax + 1];
  const double x0 = x_in[i0], x1 = x_in[i1], x2 = x_in[i2];
  const double s0 = s[i0], s1 = s[i1];
  if (s1 >= p.upper) {  // assumption 1: the LE is over the maximum's station
    state = {x1, x2};
    return {x1, kLeOk};
  }
  if (s1 >= p.lower) {  // assumption 2: Eq 4.10–4.12, capped at x2 (H.3's min)
    state = {x1, x2};
    const double slope = (s1 - s0) / (x1 - x0);
    if (!(slope > 0)) return {x2, kLeProjected | kLeCapped};  // s1 = s0 (s1 is the maximum): (σ_Des − ·)/0 = +∞
    const double intercept = s1 - slope * x1;
    const double x = (p.sigma_des - intercept) / slope;
    return x < x2 ? Located{x, kLeProjected} : Located{x2, kLeProjected | kLeCapped};
  }
  // Assumption 3: midway between the previous sample's (x1, x2), which carry over.
  if (std::isnan(state.x1_in)) return {edges.no_crossing_in, kLeHeld};  // no previous pair (H.3 starts at 0)
  return {0.5 * (state.x1_in + state.x2_in), kLeHeld};
}

Located psd_locate(const std::array<double, kStations>& psi, const std::array<double, kStations>& x_in,
                   const std::array<std::size_t, kStations>& active, std::size_t n, double split, double xi,
                   const EdgeRule& edges) {
  double up_sum = 0.0, down_max = -INFINITY;
  std::size_t n_up = 0, n_down = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double v = psi[active[j]];
    if (v < split) {
      up_sum += v;
      ++n_up;
    } else {
      down_max = n_down == 0 || v > down_max ? v : down_max;
      ++n_down;
    }
  }
  if (n_down == 0) return {edges.no_crossing_in, kLeNoCrossing};
  if (n_up == 0) return {edges.at_first_station_in, kLeFirstStation};
  const double up_mean = up_sum / static_cast<double>(n_up);
  return first_crossing(psi, x_in, active, n, up_mean + xi * (down_max - up_mean), edges);
}

}  // namespace stc::control
