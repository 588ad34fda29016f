// The run metrics of hal/run_metrics.hpp, one pass each: e_rms over the finite pairs, the step responses (settling
// taken from the last sample whose moving mean is outside the band), and the rising edges of a flag.
#include "hal/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stc::hal {

double e_rms(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  double s = 0.0;
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    const double e = a[i] - b[i];
    s += e * e;
    ++m;
  }
  return m ? std::sqrt(s / static_cast<double>(m)) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<StepResponse> step_responses(const std::vector<double>& x_des, const std::vector<double>& x,
                                         double period_s, const StepOptions& o) {
  std::vector<StepResponse> out;
  const std::size_t n = std::min(x_des.size(), x.size());
  std::vector<std::size_t> starts;
  for (std::size_t i = 1; i < n; ++i)
    if (std::isfinite(x_des[i]) && std::isfinite(x_des[i - 1]) && std::fabs(x_des[i] - x_des[i - 1]) > o.min_step_in)
      starts.push_back(i);
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const std::size_t i0 = starts[s], i1 = s + 1 < starts.size() ? starts[s + 1] : n;
    StepResponse r;
    r.index = i0;
    r.from_in = x_des[i0 - 1];
    r.to_in = x_des[i0];
    const double span = std::fabs(r.to_in - r.from_in), dir = r.to_in > r.from_in ? 1.0 : -1.0;
    double peak = 0.0;
    for (std::size_t i = i0; i < i1; ++i)
      if (std::isfinite(x[i])) peak = std::max(peak, dir * (x[i] - r.to_in));
    r.overshoot = peak / span;
    const double band = std::max(o.band_fraction * span, o.band_min_in);
    const std::size_t w = std::max<std::size_t>(o.smooth, 1);
    // The last sample whose moving mean (over the w samples ending there) is outside the band.
    std::size_t last_out = i0;
    bool any_in = false;
    double sum = 0.0;
    std::size_t cnt = 0;
    for (std::size_t i = i0; i < i1; ++i) {
      sum += std::isfinite(x[i]) ? x[i] : 0.0;
      cnt += std::isfinite(x[i]) ? 1 : 0;
      if (i >= i0 + w) {
        sum -= std::isfinite(x[i - w]) ? x[i - w] : 0.0;
        cnt -= std::isfinite(x[i - w]) ? 1 : 0;
      }
      const bool inside = cnt > 0 && std::fabs(sum / static_cast<double>(cnt) - r.to_in) <= band;
      if (!inside) {
        last_out = i + 1;
        any_in = false;
      } else {
        any_in = true;
      }
    }
    r.settling_s = any_in && last_out < i1 ? static_cast<double>(last_out - i0) * period_s
                                           : std::numeric_limits<double>::quiet_NaN();
    out.push_back(r);
  }
  return out;
}

std::size_t rising_edges(const std::vector<double>& flag) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < flag.size(); ++i)
    if (flag[i] > 0.5 && (i == 0 || !(flag[i - 1] > 0.5))) ++n;
  return n;
}

}  // namespace stc::hal
