// The run metrics of hal/run_metrics.hpp, one pass each: e_rms over the finite pairs, the step responses (settling
// taken from the last sample whose moving mean is outside the band), the rising edges of a flag, and score_run()
// that takes them all over one stated set of samples.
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

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool any_finite(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
double finite_at(const std::vector<double>& v, std::size_t k) { return k < v.size() ? v[k] : kNaN; }

/// The largest |mean(x − x_des)| over the last 20 % of each constant stretch of x_des that lies after `from_k`.
double steady_error(const std::vector<double>& x_des, const std::vector<double>& x, std::size_t from_k) {
  double worst = kNaN;
  std::size_t i = 0;
  while (i < x_des.size()) {
    std::size_t j = i;
    while (j < x_des.size() && (x_des[j] == x_des[i] || (std::isnan(x_des[j]) && std::isnan(x_des[i])))) ++j;
    const std::size_t len = j - i, a = j - len / 5;
    if (std::isfinite(x_des[i]) && len >= 5 && a >= from_k) {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t k = a; k < j; ++k)
        if (std::isfinite(finite_at(x, k))) {
          sum += x[k] - x_des[k];
          ++n;
        }
      if (n) {
        const double e = std::fabs(sum / static_cast<double>(n));
        if (!(worst >= e)) worst = e;
      }
    }
    i = j;
  }
  return worst;
}

/// e_RMS of a − b over the samples of `mask`.
double e_rms_masked(const std::vector<double>& a, const std::vector<double>& b, const std::vector<char>& mask) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < mask.size(); ++k)
    if (mask[k]) {
      const double e = a[k] - b[k];
      sum += e * e;
      ++n;
    }
  return n ? std::sqrt(sum / static_cast<double>(n)) : kNaN;
}
}  // namespace

RunScore score_run(const RunSignals& s, std::size_t from_k, double period_s, const StepOptions& o) {
  RunScore r;
  const std::size_t n = s.x_des_in.size();
  r.from_k = std::min(from_k, n);
  const bool has_meas = any_finite(s.x_meas_in), has_true = any_finite(s.x_true_in);
  // One mask for the three e_RMS: a sample counts when x_Des and every signal the run has are finite there.
  std::vector<char> mask(n, 0);
  for (std::size_t k = r.from_k; k < n; ++k) {
    if (!std::isfinite(s.x_des_in[k])) continue;
    const bool meas_ok = std::isfinite(finite_at(s.x_meas_in, k));
    if (has_meas && !meas_ok) ++r.samples_without_estimate;
    mask[k] = (!has_meas || meas_ok) && (!has_true || std::isfinite(finite_at(s.x_true_in, k)));
    r.samples_scored += mask[k] ? 1 : 0;
  }
  r.e_rms_truth_vs_des_in = has_true ? e_rms_masked(s.x_true_in, s.x_des_in, mask) : kNaN;
  r.e_rms_meas_vs_des_in = has_meas ? e_rms_masked(s.x_meas_in, s.x_des_in, mask) : kNaN;
  r.e_rms_meas_vs_truth_in = has_meas && has_true ? e_rms_masked(s.x_meas_in, s.x_true_in, mask) : kNaN;

  const std::vector<double>& resp = has_meas ? s.x_meas_in : s.x_true_in;
  // The steps that land in the window: from the sample before it, so that a step at from_k itself is seen.
  const std::size_t first = r.from_k > 0 ? r.from_k - 1 : 0;
  const auto tail = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(std::min(first, v.size())), v.end());
  };
  r.steps = step_responses(tail(s.x_des_in), tail(resp), period_s, o);
  for (auto& st : r.steps) st.index += first;
  r.overshoot_max_pct = r.steps.empty() ? kNaN : 0.0;
  r.settling_max_s = r.steps.empty() ? kNaN : 0.0;
  for (const auto& st : r.steps) {
    r.overshoot_max_pct = std::max(r.overshoot_max_pct, 100.0 * st.overshoot);
    r.settling_max_s = std::isfinite(st.settling_s) && std::isfinite(r.settling_max_s)
                           ? std::max(r.settling_max_s, st.settling_s) : kNaN;
  }
  r.steady_error_in = steady_error(s.x_des_in, resp, r.from_k);
  r.unstarts = rising_edges(s.unstarted);
  r.x_le_final_in = s.x_true_in.empty() ? kNaN : s.x_true_in.back();
  r.phi_cmd_final_deg = s.phi_cmd_deg.empty() ? kNaN : s.phi_cmd_deg.back();
  return r;
}

}  // namespace stc::hal
