// The LE template of controller/measure/le_template.hpp: its checks, the blend between operating points, and its
// identification from runs with a known LE (bin means of p/p_tare against ξ, the residual, the formation angle,
// the LE's dynamics by least squares, and the filter's two noise levels by a grid search).
#include "controller/measure/le_template.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "controller/measure/station_screen.hpp"
#include "controller/measure/template_estimator.hpp"
#include "core/error.hpp"

namespace stc::control {

namespace {

/// The two profiles around p0 and the weight of the second (clamped at the ends: one profile, weight 0).
struct Bracket {
  const LeTemplateProfile* a;
  const LeTemplateProfile* b;
  double w;
};

Bracket bracket(const std::vector<LeTemplateProfile>& profiles, double p0_psia) {
  const LeTemplateProfile* first = &profiles.front();
  if (profiles.size() == 1 || !(p0_psia > first->p0_psia)) return {first, first, 0.0};
  for (std::size_t k = 1; k < profiles.size(); ++k)
    if (p0_psia <= profiles[k].p0_psia) {
      const LeTemplateProfile* a = &profiles[k - 1];
      const LeTemplateProfile* b = &profiles[k];
      return {a, b, (p0_psia - a->p0_psia) / (b->p0_psia - a->p0_psia)};
    }
  return {&profiles.back(), &profiles.back(), 0.0};
}

}  // namespace

void LeTemplate::blend_into(double p0_psia, double* out) const {
  const Bracket br = bracket(profiles, p0_psia);
  for (std::size_t i = 0, size = table_size(); i < size; ++i)
    out[i] = br.a->ratio[i] + br.w * (br.b->ratio[i] - br.a->ratio[i]);
}

double LeTemplate::static_x_in(double phi_deg, double p0_psia) const {
  auto at = [phi_deg](const LeTemplateProfile& p) {
    const double ph = std::clamp(phi_deg, p.map_phi_lo_deg, p.map_phi_hi_deg);
    return p.map[0] + ph * (p.map[1] + ph * (p.map[2] + ph * p.map[3]));
  };
  const Bracket br = bracket(profiles, p0_psia);
  const double xa = at(*br.a);
  const double x = br.w == 0.0 ? xa : xa + br.w * (at(*br.b) - xa);
  // And never off the template's own grid of LE positions (a one-row template has no such grid).
  if (x_le_points < 2) return x;
  return std::clamp(x, x_le_min_in, x_le_min_in + x_le_step_in * static_cast<double>(x_le_points - 1));
}

void validate(const LeTemplate& t) {
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!std::isfinite(t.xi_min_in)) throw InputError("xi_min_in", "expected a finite number, in");
  if (!finite_pos(t.xi_step_in)) throw InputError("xi_step_in", "expected a positive step, in");
  if (t.profiles.empty()) throw InputError("profiles", "expected at least one profile");
  if (t.xi_points < 2) throw InputError("xi_points", "expected at least 2 points in xi");
  if (!finite_pos(t.x_le_step_in) || !std::isfinite(t.x_le_min_in))
    throw InputError("x_le_step_in", "expected a finite x_le_min_in and a positive step, in");
  if (t.x_le_points < 1) throw InputError("x_le_points", "expected at least 1 row");
  const std::size_t n = t.table_size();
  for (std::size_t k = 0; k < t.profiles.size(); ++k) {
    const LeTemplateProfile& p = t.profiles[k];
    const std::string where = "profiles[" + std::to_string(k) + "]";
    if (!finite_pos(p.p0_psia)) throw InputError(where + ".p0_psia", "expected a positive pressure, psia");
    if (k > 0 && !(p.p0_psia > t.profiles[k - 1].p0_psia))
      throw InputError(where + ".p0_psia", "expected the profiles at increasing P0");
    if (p.ratio.size() != n)
      throw InputError(where + ".ratio", "expected " + std::to_string(t.x_le_points) + " rows of " +
                                             std::to_string(t.xi_points) + " points");
    for (double v : p.ratio)
      if (!finite_pos(v)) throw InputError(where + ".ratio", "expected positive finite pressure ratios");
    for (double c : p.map)
      if (!std::isfinite(c)) throw InputError(where + ".map", "expected 4 finite coefficients");
    if (!(std::isfinite(p.map_phi_lo_deg) && std::isfinite(p.map_phi_hi_deg) && p.map_phi_lo_deg <= p.map_phi_hi_deg))
      throw InputError(where + ".map_phi_deg", "expected [lo, hi] with lo <= hi, deg");
  }
  for (double v : t.tare_p_over_p0)
    if (!finite_pos(v)) throw InputError("tare_p_over_p0", "expected 14 positive ratios");
  if (!finite_pos(t.residual_sigma)) throw InputError("residual_sigma", "expected a positive ratio");
  if (!std::isfinite(t.no_train_below_deg)) throw InputError("no_train_below_deg", "expected an angle, deg");
  const LeFilterParams& f = t.filter;
  if (!finite_pos(f.q_in_per_sqrt_s)) throw InputError("filter.q_in_per_sqrt_s", "expected a positive rate, in/sqrt(s)");
  if (!finite_pos(f.r_scale)) throw InputError("filter.r_scale", "expected a positive scale");
  if (!(std::isfinite(f.r_floor_in) && f.r_floor_in >= 0.0)) throw InputError("filter.r_floor_in", "expected >= 0 in");
  if (!(std::isfinite(f.tau_s) && f.tau_s >= 0.0)) throw InputError("filter.tau_s", "expected >= 0 s (0: no dynamics)");
  if (!(std::isfinite(f.wander_sigma_in) && f.wander_sigma_in >= 0.0))
    throw InputError("filter.wander_sigma_in", "expected >= 0 in");
  if (!(std::isfinite(f.variance_scale) && f.variance_scale > 0.0))
    throw InputError("filter.variance_scale", "expected a positive scale");
  if (!(std::isfinite(f.beyond_smoothing_s) && f.beyond_smoothing_s >= 0.0))
    throw InputError("filter.beyond_smoothing_s", "expected >= 0 s (0: no smoothing)");
}

namespace {

/// Mean P0 over a run's formed samples.
double formed_p0(const TemplateRun& r) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < r.samples.size(); ++k)
    if (r.formed[k] && std::isfinite(r.samples[k].p0_psia)) s += r.samples[k].p0_psia, ++n;
  return n ? s / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

/// Calls f(xi, x_le, ratio) for every good station of every formed sample of `r`.
template <class F>
void for_each_point(const TemplateRun& r, const MeasureConfig& c, F&& f) {
  StationScreen screen(c.screen);
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const Sample& s = r.samples[k];
    const StationMask failed = screen.update(s.p_psia);
    if (!r.formed[k] || !std::isfinite(r.x_true_in[k])) continue;
    for (std::size_t i = 0; i < kStations; ++i) {
      const double den = r.tare.p_psia[i];
      if (!has_station(c.stations.used, i) || has_station(failed, i) || !(std::isfinite(den) && den > 0.0)) continue;
      f(c.stations.x_in[i] - r.x_true_in[k], r.x_true_in[k], s.p_psia[i] / den);
    }
  }
}

/// Bin means, linear between known bins and flat beyond them; false when fewer than 2 bins are known.
bool fill_row(std::vector<double>& g) {
  std::vector<std::size_t> known;
  for (std::size_t j = 0; j < g.size(); ++j)
    if (std::isfinite(g[j])) known.push_back(j);
  if (known.size() < 2) return false;
  for (std::size_t j = 0; j < g.size(); ++j) {
    if (std::isfinite(g[j])) continue;
    const auto hi = std::lower_bound(known.begin(), known.end(), j);
    if (hi == known.begin()) g[j] = g[known.front()];
    else if (hi == known.end()) g[j] = g[known.back()];
    else {
      const std::size_t a = *(hi - 1), b = *hi;
      g[j] = g[a] + (g[b] - g[a]) * static_cast<double>(j - a) / static_cast<double>(b - a);
    }
  }
  return true;
}

/// One P0 group's table: the bin means over (x_LE row, ξ). Each row's bins outside its data (the LE at x_j
/// puts the stations only at ξ ∈ [x_1 − x_j, x_14 − x_j]) take the ξ-only profile, offset to meet the row's
/// nearest known bin; a row without data is the ξ-only profile.
std::vector<double> bin_table(const std::vector<const TemplateRun*>& group, const TemplateIdentifyOptions& o,
                              std::size_t n, std::size_t m) {
  std::vector<double> sum(n * m, 0.0), sum1(n, 0.0);
  std::vector<std::size_t> count(n * m, 0), count1(n, 0);
  for (const TemplateRun* r : group)
    for_each_point(*r, o.measure, [&](double xi, double x_le, double ratio) {
      const double u = std::floor((xi - o.xi_min_in) / o.xi_step_in + 0.5);
      if (u < 0.0 || u >= static_cast<double>(n)) return;
      const auto k = static_cast<std::size_t>(u);
      const double v = std::clamp(std::floor((x_le - o.x_le_min_in) / o.x_le_step_in + 0.5), 0.0, static_cast<double>(m - 1));
      const auto j = static_cast<std::size_t>(v);
      sum[j * n + k] += ratio, ++count[j * n + k];
      sum1[k] += ratio, ++count1[k];
    });
  std::vector<double> g1(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < n; ++k)
    if (count1[k] >= o.min_bin_samples) g1[k] = sum1[k] / static_cast<double>(count1[k]);
  if (!fill_row(g1)) throw InputError("runs", "too few formed samples to identify a template; expected runs with a shock train in the array");
  std::vector<double> table(n * m);
  for (std::size_t j = 0; j < m; ++j) {
    std::vector<double> row(n, std::numeric_limits<double>::quiet_NaN());
    std::size_t lo = n, hi = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (count[j * n + k] >= o.min_bin_samples) {
        row[k] = sum[j * n + k] / static_cast<double>(count[j * n + k]);
        lo = std::min(lo, k), hi = std::max(hi, k);
      }
    if (lo >= hi || !fill_row(row)) row = g1;
    else {
      for (std::size_t k = 0; k < lo; ++k) row[k] = g1[k] + (row[lo] - g1[lo]);
      for (std::size_t k = hi + 1; k < n; ++k) row[k] = g1[k] + (row[hi] - g1[hi]);
    }
    std::copy(row.begin(), row.end(), table.begin() + static_cast<std::ptrdiff_t>(j * n));
  }
  return table;
}

/// The profiles, one per group of runs whose formed-sample P0 agree within o.p0_group_psia.
/// The runs of each profile, in the profiles' order.
using Groups = std::vector<std::vector<const TemplateRun*>>;

Groups identify_profiles(const std::vector<TemplateRun>& runs, const TemplateIdentifyOptions& o, LeTemplate& t) {
  std::vector<std::pair<double, const TemplateRun*>> by_p0;
  for (const TemplateRun& r : runs) {
    const double p0 = formed_p0(r);
    if (std::isfinite(p0)) by_p0.emplace_back(p0, &r);
  }
  if (by_p0.empty()) throw InputError("runs", "no run has a formed shock train with P0 read; expected runs with a train");
  std::sort(by_p0.begin(), by_p0.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::size_t n = t.xi_points, m = t.x_le_points;
  Groups groups;
  for (std::size_t i = 0; i < by_p0.size();) {
    std::vector<const TemplateRun*> group;
    double p0_sum = 0.0;
    std::size_t j = i;
    for (; j < by_p0.size() && by_p0[j].first - by_p0[i].first <= o.p0_group_psia; ++j) {
      group.push_back(by_p0[j].second);
      p0_sum += by_p0[j].first;
    }
    t.profiles.push_back({p0_sum / static_cast<double>(j - i), bin_table(group, o, n, m), {}});
    groups.push_back(std::move(group));
    i = j;
  }
  return groups;
}

/// The stations' tare as p/P0 (mean over the runs), the residual σ and the lowest angle with a train.
void identify_levels(const std::vector<TemplateRun>& runs, const TemplateIdentifyOptions& o, LeTemplate& t) {
  std::array<double, kStations> tare_sum{};
  std::array<std::size_t, kStations> tare_n{};
  double sq = 0.0, phi_min = INFINITY;
  std::size_t n = 0;
  for (const TemplateRun& r : runs) {
    const double p0 = formed_p0(r);
    std::vector<double> table(t.table_size());
    t.blend_into(std::isfinite(p0) ? p0 : t.profiles.front().p0_psia, table.data());
    for_each_point(r, o.measure, [&](double xi, double x_le, double ratio) {
      const double d = ratio - table_ratio(t, table.data(), xi, x_le);
      sq += d * d;
      ++n;
    });
    for (std::size_t k = 0; k < r.samples.size(); ++k)
      if (r.formed[k] && std::isfinite(r.samples[k].phi_meas_deg)) phi_min = std::min(phi_min, r.samples[k].phi_meas_deg);
    if (!(r.tare_p0_psia > 0.0)) continue;
    for (std::size_t i = 0; i < kStations; ++i)
      if (std::isfinite(r.tare.p_psia[i])) tare_sum[i] += r.tare.p_psia[i] / r.tare_p0_psia, ++tare_n[i];
  }
  for (std::size_t i = 0; i < kStations; ++i) {
    if (tare_n[i] == 0)
      throw InputError("runs", "station " + std::to_string(i + 1) + " has no tare in any run; expected runs that start with a tare");
    t.tare_p_over_p0[i] = tare_sum[i] / static_cast<double>(tare_n[i]);
  }
  t.residual_sigma = n ? std::max(1e-3, std::sqrt(sq / static_cast<double>(n))) : 0.05;
  // Half a degree below the lowest angle seen with a train: the angle sensor's noise never calls a train gone.
  t.no_train_below_deg = std::isfinite(phi_min) ? phi_min - 0.5 : 0.0;
}

/// dx/dt = (x_s(φ) − x)/τ by least squares on consecutive formed samples inside the array: Δx = c·[1 u u² u³] − b x,
/// u = φ/20 (scaled for conditioning). One fit per profile's runs (the group its bins were made from): its
/// map c/b; τ = dt/b, the median over the profiles. Left at 0 (no dynamics) when no fit is a stable lag.
struct LagFit {
  double b = 0.0;
  std::array<double, 4> map{};
  double phi_lo = 0.0, phi_hi = 90.0;  ///< the angles of the rows fitted
};

bool fit_lag(const std::vector<const TemplateRun*>& runs, const TemplateIdentifyOptions& o, LagFit& out) {
  constexpr double kU = 20.0;
  const double x_lo = o.measure.stations.x_in.front(), x_hi = o.measure.stations.x_in.back();
  std::size_t rows = 0;
  for (const TemplateRun* r : runs) rows += r->samples.size();
  Eigen::MatrixXd a(static_cast<Eigen::Index>(rows), 5);
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows));
  Eigen::Index m = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const TemplateRun* r : runs)
    for (std::size_t k = 0; k + 1 < r->samples.size(); ++k) {
      const double x = r->x_true_in[k], ph = r->samples[k].phi_meas_deg;
      if (!r->formed[k] || !r->formed[k + 1] || !std::isfinite(ph) || !(x >= x_lo && x <= x_hi)) continue;
      const double u = ph / kU;
      a.row(m) << 1.0, u, u * u, u * u * u, -x;
      y(m++) = r->x_true_in[k + 1] - x;
      lo = std::min(lo, ph), hi = std::max(hi, ph);
    }
  if (m < 100) return false;
  const Eigen::VectorXd c = a.topRows(m).colPivHouseholderQr().solve(y.head(m));
  out.b = c(4);
  if (!(out.b > 0.0 && out.b < 1.0) || !std::isfinite(out.b)) return false;
  for (int k = 0; k < 4; ++k) out.map[static_cast<std::size_t>(k)] = c(k) / (out.b * std::pow(kU, k));
  out.phi_lo = lo;
  out.phi_hi = hi;
  return true;
}

void identify_dynamics(const Groups& groups, const TemplateIdentifyOptions& o, LeTemplate& t) {
  std::vector<double> taus;
  std::vector<LagFit> fits(t.profiles.size());
  std::vector<bool> ok(t.profiles.size(), false);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    ok[g] = fit_lag(groups[g], o, fits[g]);
    if (ok[g]) taus.push_back(1.0 / (groups[g].front()->sample_rate_hz * fits[g].b));
  }
  if (taus.empty()) return;
  std::sort(taus.begin(), taus.end());
  t.filter.tau_s = taus[taus.size() / 2];
  // A profile whose runs gave no usable lag takes its nearest neighbour's map.
  for (std::size_t g = 0; g < t.profiles.size(); ++g) {
    std::size_t src = g;
    for (std::size_t d = 0; !ok[src] && d < t.profiles.size(); ++d) {
      if (g >= d && ok[g - d]) src = g - d;
      else if (g + d < t.profiles.size() && ok[g + d]) src = g + d;
    }
    t.profiles[g].map = fits[src].map;
    t.profiles[g].map_phi_lo_deg = fits[src].phi_lo;
    t.profiles[g].map_phi_hi_deg = fits[src].phi_hi;
  }
}

/// The LE's rms distance from where the dynamics alone put it: dx/dt = (x_s(φ_meas, P0) − x)/τ run free over each
/// stretch of formed samples from the truth at its start, against the truth (0 without dynamics).
double wander_sigma(const std::vector<TemplateRun>& runs, const LeTemplate& t) {
  if (!(t.filter.tau_s > 0.0)) return 0.0;
  double sq = 0.0;
  std::size_t n = 0;
  for (const TemplateRun& r : runs) {
    const double a = std::min(1.0, 1.0 / (r.sample_rate_hz * t.filter.tau_s));
    bool on = false;
    double x = 0.0;
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      const Sample& s = r.samples[k];
      const bool known = std::isfinite(r.x_true_in[k]) && std::isfinite(s.phi_meas_deg) && std::isfinite(s.p0_psia);
      if (!r.formed[k] || !known) {
        on = false;
        continue;
      }
      if (!on) x = r.x_true_in[k], on = true;
      else x += a * (t.static_x_in(s.phi_meas_deg, s.p0_psia) - x);
      sq += (r.x_true_in[k] - x) * (r.x_true_in[k] - x);
      ++n;
    }
  }
  return n ? std::sqrt(sq / static_cast<double>(n)) : 0.0;
}

/// The runs' fits, computed once: the filter's grid search replays them.
struct Replay {
  std::vector<TemplateFit> fits;
  std::vector<double> truth;
  std::vector<std::uint8_t> formed, scored;
  double rate = 1000.0;
};

/// The filter with `p` over every replay, `visit(replay, k, filter)` after each sample's step.
template <class Visit>
void replay(const std::vector<Replay>& replays, const LeFilterParams& p, const UsedSpan& span, Visit&& visit) {
  for (const Replay& rp : replays) {
    TemplateFilter f(p, rp.rate);
    for (std::size_t k = 0; k < rp.fits.size(); ++k) {
      f.step(rp.fits[k], span);
      visit(rp, k, f);
    }
  }
}

/// How many formed samples the filter puts on the wrong side of the span's last station.
std::size_t beyond_errors(const std::vector<Replay>& replays, const LeFilterParams& p, const UsedSpan& span) {
  std::size_t wrong = 0;
  replay(replays, p, span, [&](const Replay& rp, std::size_t k, const TemplateFilter& f) {
    if (rp.formed[k] && (f.state() == LeState::beyond) != (rp.truth[k] > span.last_in)) ++wrong;
  });
  return wrong;
}

/// Over the scored samples a track covers: the sum of the squared errors and of their ratios to the filter's
/// variance, and their count.
struct ScoredErrors {
  double sq = 0.0, nees = 0.0;
  std::size_t n = 0, n_nees = 0;  ///< the samples, and those with a positive variance
};
ScoredErrors scored_errors(const std::vector<Replay>& replays, const LeFilterParams& p, const UsedSpan& span) {
  ScoredErrors s;
  replay(replays, p, span, [&](const Replay& rp, std::size_t k, const TemplateFilter& f) {
    if (!rp.scored[k] || !f.tracking()) return;
    const double e2 = (f.x_in() - rp.truth[k]) * (f.x_in() - rp.truth[k]);
    s.sq += e2;
    ++s.n;
    if (f.var_in2() > 0.0) s.nees += e2 / f.var_in2(), ++s.n_nees;
  });
  return s;
}

/// The mean of error² / the filter's variance over the scored samples a track covers (1 when there are none).
double variance_ratio(const std::vector<Replay>& replays, const LeFilterParams& p, const UsedSpan& span) {
  const ScoredErrors s = scored_errors(replays, p, span);
  return s.n_nees ? s.nees / static_cast<double>(s.n_nees) : 1.0;
}

double replay_rms(const std::vector<Replay>& replays, const LeFilterParams& p, const UsedSpan& span) {
  const ScoredErrors s = scored_errors(replays, p, span);
  return s.n ? std::sqrt(s.sq / static_cast<double>(s.n)) : std::numeric_limits<double>::infinity();
}

/// q and r_scale (and whether the dynamics help) by the e_RMS over the runs' formed, in-array samples.
void tune_filter(const std::vector<TemplateRun>& runs, const TemplateIdentifyOptions& o, LeTemplate& t) {
  auto shared = std::make_shared<const LeTemplate>(t);
  const double x_lo = o.measure.stations.x_in.front(), x_hi = o.measure.stations.x_in.back();
  std::vector<Replay> replays;
  for (const TemplateRun& r : runs) {
    MeasureConfig c = o.measure;
    c.sample_rate_hz = r.sample_rate_hz;
    TemplateEstimator est(c, shared, &r.tare);
    Replay rp;
    rp.rate = r.sample_rate_hz;
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      rp.fits.push_back(est.fit(r.samples[k]));
      rp.truth.push_back(r.x_true_in[k]);
      rp.formed.push_back(r.formed[k]);
      rp.scored.push_back(r.formed[k] && r.x_true_in[k] >= x_lo && r.x_true_in[k] <= x_hi ? 1 : 0);
    }
    replays.push_back(std::move(rp));
  }
  const UsedSpan span = used_span(o.measure.stations);
  LeFilterParams best = t.filter;
  double best_rms = INFINITY;
  for (bool dyn : {false, true}) {
    if (dyn && !(t.filter.tau_s > 0.0)) continue;
    for (double q : {0.0625, 0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0})
      for (double rs : {0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0}) {
        LeFilterParams p = t.filter;
        p.q_in_per_sqrt_s = q;
        p.r_scale = rs;
        if (!dyn) p.tau_s = 0.0;
        const double e = replay_rms(replays, p, span);
        if (e < best_rms) best_rms = e, best = p;
      }
  }
  // The beyond verdicts' smoothing, by the samples put on the wrong side of the last station (the shortest of
  // equals): it changes no position, so it is chosen after q and r_scale.
  std::size_t best_wrong = std::numeric_limits<std::size_t>::max();
  LeFilterParams chosen = best;
  for (double ts : {0.0, 0.1e-3, 0.2e-3, 0.5e-3, 1e-3, 2e-3, 5e-3}) {
    LeFilterParams p = best;
    p.beyond_smoothing_s = ts;
    const std::size_t w = beyond_errors(replays, p, span);
    if (w < best_wrong) best_wrong = w, chosen = p;
  }
  // And the reported variance's scale, with the filter as chosen (its own variance at scale 1).
  chosen.variance_scale = 1.0;
  chosen.variance_scale = variance_ratio(replays, chosen, span);
  t.filter = chosen;
}

}  // namespace

LeTemplate identify_le_template(const std::vector<TemplateRun>& runs, const TemplateIdentifyOptions& o) {
  if (runs.empty()) throw InputError("runs", "expected at least one run");
  for (const TemplateRun& r : runs)
    if (r.x_true_in.size() != r.samples.size() || r.formed.size() != r.samples.size())
      throw InputError("runs", "each run needs the LE and the formed flag at every sample");
  if (!(o.xi_step_in > 0.0 && o.xi_max_in > o.xi_min_in + o.xi_step_in))
    throw InputError("xi_step_in", "expected 0 < step and xi_min_in + step < xi_max_in");
  if (!(o.x_le_step_in > 0.0 && o.x_le_max_in >= o.x_le_min_in))
    throw InputError("x_le_step_in", "expected 0 < step and x_le_min_in <= x_le_max_in");
  LeTemplate t;
  t.xi_min_in = o.xi_min_in;
  t.xi_step_in = o.xi_step_in;
  t.xi_points = static_cast<std::size_t>(std::floor((o.xi_max_in - o.xi_min_in) / o.xi_step_in + 0.5)) + 1;
  t.x_le_min_in = o.x_le_min_in;
  t.x_le_step_in = o.x_le_step_in;
  t.x_le_points = static_cast<std::size_t>(std::floor((o.x_le_max_in - o.x_le_min_in) / o.x_le_step_in + 0.5)) + 1;
  t.identified_rate_hz = runs.front().sample_rate_hz;
  const Groups groups = identify_profiles(runs, o, t);
  identify_levels(runs, o, t);
  identify_dynamics(groups, o, t);
  if (o.tune_filter) tune_filter(runs, o, t);
  t.filter.wander_sigma_in = wander_sigma(runs, t);  // with the dynamics the tuning kept (none: 0)
  validate(t);
  return t;
}

}  // namespace stc::control
