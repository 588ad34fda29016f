// steepest_compression(), the captured LE of sim/flow/leading_edge.hpp: the face of largest dp/dx in the range, moved
// to the vertex of the parabola through its and its neighbours' gradients, by at most half a face spacing.
#include "sim/flow/leading_edge.hpp"

#include <algorithm>

namespace stc::sim {

double steepest_compression(const std::vector<double>& xc, const std::vector<double>& xf,
                            const std::vector<double>& p, int f_lo, int f_hi) {
  const int n = static_cast<int>(p.size());
  f_lo = std::max(f_lo, 1);
  f_hi = std::min(f_hi, n - 1);
  auto grad = [&](int f) {
    if (f < 1 || f > n - 1) return 0.0;
    const auto j = static_cast<std::size_t>(f);
    return (p[j] - p[j - 1]) / (xc[j] - xc[j - 1]);
  };
  int best = f_lo;
  for (int f = f_lo + 1; f <= f_hi; ++f)
    if (grad(f) > grad(best)) best = f;
  const double gl = grad(best - 1), g0 = grad(best), gr = grad(best + 1);
  const double curv = gl - 2.0 * g0 + gr;
  double delta = curv < 0.0 ? 0.5 * (gl - gr) / curv : 0.0;  // vertex of the parabola, in face spacings
  delta = std::clamp(delta, -0.5, 0.5);
  const auto b = static_cast<std::size_t>(best);
  const double h = delta < 0.0 ? xf[b] - xf[b - 1] : (b + 1 < xf.size() ? xf[b + 1] - xf[b] : 0.0);
  return xf[b] + delta * h;
}

}  // namespace stc::sim
