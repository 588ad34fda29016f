// wall_pressure() (sim/transducers/wall_pressure.hpp): the exponential kernel integrated exactly over the
// piecewise-linear profile, each half walked out from the point to 20 kernel lengths, the end values held past the
// profile.
#include "sim/transducers/wall_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/flow/interpolate.hpp"

namespace stc::sim {
namespace {

constexpr double kReach = 20.0;  // kernel lengths beyond which the rest (e^{-20} = 2e-9 of the weight) is held

}  // namespace

double wall_pressure(const std::vector<double>& x, const std::vector<double>& p, double at, double ell) {
  const std::size_t n = x.size();
  if (n == 0 || p.size() != n) throw std::invalid_argument("wall_pressure: empty or mismatched profile");
  if (!(ell > 0.0)) return interpolate_linear(x, p, at);
  if (n == 1) return p[0];
  // Downstream half: ∫_at^∞ p(x') e^{−(x'−at)/ℓ}/ℓ dx'. On a segment [a, b] with slope m it is
  // p_a E_a − p_b E_b + m ℓ (E_a − E_b), E = e^{−(x'−at)/ℓ}; past the last node the end value holds.
  double down = 0.0, up = 0.0;
  const double far = kReach * ell;
  // The segment that holds `at`: the halves start there and walk outwards until the kernel has died away.
  const auto mid = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  auto e_down = [&](double xx) { return std::exp(-(xx - at) / ell); };
  auto e_up = [&](double xx) { return std::exp(-(at - xx) / ell); };
  bool reached_end = true;
  if (at < x[0]) down += p[0] * (1.0 - e_down(x[0]));  // ahead of the profile its first value holds
  for (std::size_t k = mid > 0 ? mid - 1 : 0; k + 1 < n; ++k) {
    double a = x[k], b = x[k + 1];
    if (b <= at || b <= a) continue;
    double pa = p[k], pb = p[k + 1];
    const double m = (pb - pa) / (b - a);
    if (a < at) {
      pa = pa + m * (at - a);
      a = at;
    }
    if (a - at > far) {  // the rest of the kernel's weight at this value
      down += pa * e_down(a);
      reached_end = false;
      break;
    }
    const double ea = e_down(a), eb = e_down(b);
    down += pa * ea - pb * eb + m * ell * (ea - eb);
  }
  if (reached_end) down += p[n - 1] * e_down(std::max(x[n - 1], at));
  // Upstream half: ∫_−∞^at p(x') e^{−(at−x')/ℓ}/ℓ dx' = Σ p_b F_b − p_a F_a − m ℓ (F_b − F_a), F = e^{−(at−x')/ℓ};
  // before the first node the first value holds.
  reached_end = true;
  if (at > x[n - 1]) up += p[n - 1] * (1.0 - e_up(x[n - 1]));  // past the profile its last value holds
  for (std::size_t k = std::min(mid + 1, n - 1); k > 0; --k) {
    double a = x[k - 1], b = x[k];
    if (a >= at || b <= a) continue;
    double pa = p[k - 1], pb = p[k];
    const double m = (pb - pa) / (b - a);
    if (b > at) {
      pb = pa + m * (at - a);
      b = at;
    }
    if (at - b > far) {
      up += pb * e_up(b);
      reached_end = false;
      break;
    }
    const double fa = e_up(a), fb = e_up(b);
    up += pb * fb - pa * fa - m * ell * (fb - fa);
  }
  if (reached_end) up += p[0] * e_up(std::min(x[0], at));
  return 0.5 * (down + up);
}

}  // namespace stc::sim
