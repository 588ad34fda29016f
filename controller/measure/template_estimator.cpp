// The template method of controller/measure/template_estimator.hpp: the screened stations as ratios to their
// tare, the least-squares LE over a coarse then a fine scan with a parabola through the minimum, and the scalar
// Kalman filter that fuses the fits with the LE's first-order dynamics.
#include "controller/measure/template_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.hpp"

namespace stc::control {

namespace {

constexpr double kCoarseStep_in = 0.4;  // under half the stations' 1.19 in spacing: the basin is never stepped over
constexpr double kFineStep_in = 0.04;
constexpr int kFineHalf = 10;  // the fine scan spans ± one coarse step
// The scan reaches this far outside the active stations: upstream, the LE may sit in the duct's first 2.5 in
// ahead of station 1 (further and it has left the duct); downstream, far enough that "no station sees the LE"
// is a minimum of its own.
constexpr double kUpstreamReach_in = 3.0;
constexpr double kDownstreamReach_in = 2.0;

double sum_of_squares(const LeTemplate& t, const double* table, const double* xs, const double* r, std::size_t m,
                      double x_in) {
  double s = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double d = r[i] - table_ratio(t, table, xs[i] - x_in, x_in);
    s += d * d;
  }
  return s;
}

constexpr double kBlendStep_psia = 0.05;

}  // namespace

TemplateFilter::TemplateFilter(const LeFilterParams& p, double sample_rate_hz)
    : p_(p),
      dt_s_(1.0 / sample_rate_hz),
      beyond_gain_(p.beyond_smoothing_s > 0.0 ? 1.0 - std::exp(-dt_s_ / p.beyond_smoothing_s) : 1.0) {}

void TemplateFilter::reset() {
  tracking_ = false;
  beyond_ = 0.0;
}

void TemplateFilter::predict(const TemplateFit& fit) {
  if (p_.tau_s > 0.0 && std::isfinite(fit.x_static_in)) {
    const double a = std::min(1.0, dt_s_ / p_.tau_s);
    x_ += a * (fit.x_static_in - x_);
    var_ *= (1.0 - a) * (1.0 - a);
  }
  var_ += p_.q_in_per_sqrt_s * p_.q_in_per_sqrt_s * dt_s_;
}

void TemplateFilter::update(double z_in, double r_in2) {
  const double k = var_ / (var_ + r_in2);
  x_ += k * (z_in - x_);
  var_ *= 1.0 - k;
}

void TemplateFilter::step(const TemplateFit& fit, const UsedSpan& span) {
  if (!fit.valid) return;
  if (fit.state == LeState::no_train) {
    reset();  // nothing to track: the next fit in view starts the track afresh
    state_ = fit.state;
    return;
  }
  const double r_floor = p_.r_floor_in * p_.r_floor_in;
  if (fit.past_active) {
    // No station sees the LE: it is at least as far as the last active station, by how much the readings cannot
    // say. Where that is the span's last, the track is held at it, the nearest place they allow (an LE that only
    // flickers past the station as the foot jitters keeps its track). With the span's last station out, the
    // stretch between the two is blind: the track runs on the dynamics alone and blind() places the LE.
    if (tracking_) {
      predict(fit);
      if (fit.last_active_in < span.last_in) {
        blind(fit.last_active_in, span);
        return;
      }
      update(fit.last_active_in, r_floor);
    }
  } else if (!tracking_) {
    x_ = fit.x_in;
    var_ = std::max(p_.r_scale * fit.var_in2, r_floor);
    tracking_ = true;
  } else {
    predict(fit);
    update(fit.x_in, std::max(p_.r_scale * fit.var_in2, r_floor));
  }
  out_ = x_;
  out_var_ = p_.variance_scale * var_;
  decide(fit.past_active, span);
}

// A fit at the last station is its jump seen or not, and the shock foot's jitter turns that on and off while the
// LE sits there: the verdicts are smoothed over beyond_smoothing_s, beyond while more than half say so.
void TemplateFilter::decide(bool beyond_fit, const UsedSpan& span) {
  beyond_ += beyond_gain_ * ((beyond_fit ? 1.0 : 0.0) - beyond_);
  if (beyond_ > 0.5 || !tracking_) state_ = LeState::beyond;
  else state_ = out_ < span.first_in ? LeState::upstream : LeState::in_array;
}

void TemplateFilter::blind(double c_in, const UsedSpan& span) {
  const double last_in = span.last_in;
  // Where the dynamics put the LE, m = x_, with the LE's spread about them σ: given the readings' "past c",
  // the LE is N(m, σ²) cut at c. Reported: that distribution's mean m + σλ and variance σ²(1 + αλ − λ²),
  // α = (c − m)/σ, λ = φ(α)/Q(α), Q the upper tail; beyond the span when more than half of it lies past the
  // span's last station, Q((last − m)/σ) > Q(α)/2.
  const double sig = p_.wander_sigma_in;
  const double m = x_;
  bool beyond = m > last_in;
  out_ = std::max(m, c_in);
  out_var_ = p_.variance_scale * var_;
  if (sig > 0.0) {
    constexpr double kInvSqrt2 = 0.70710678118654752440, kInvSqrt2Pi = 0.39894228040143267794;
    const double a = (c_in - m) / sig;
    const double qa = 0.5 * std::erfc(a * kInvSqrt2);
    if (qa > 1e-300) {
      const double lambda = kInvSqrt2Pi * std::exp(-0.5 * a * a) / qa;
      out_ = m + sig * lambda;
      out_var_ = sig * sig * std::max(1.0 + a * lambda - lambda * lambda, 0.0);
      beyond = 0.5 * std::erfc((last_in - m) / sig * kInvSqrt2) > 0.5 * qa;
    } else {
      out_ = c_in;  // far in the tail the cut distribution sits on its edge
      beyond = false;
    }
  }
  decide(beyond, span);
}

TemplateEstimator::TemplateEstimator(const MeasureConfig& c, std::shared_ptr<const LeTemplate> t, const Tare* tare)
    : cfg_(c), t_(std::move(t)), screen_(c.screen), filter_(LeFilterParams{}, c.sample_rate_hz) {
  validate(cfg_);
  span_ = used_span(cfg_.stations);
  if (!t_) throw InputError("template", "the template method needs an LE template file; expected measurement.template");
  validate(*t_);
  filter_ = TemplateFilter(t_->filter, cfg_.sample_rate_hz);
  table_.assign(t_->table_size(), 0.0);
  if (tare) set_tare(*tare);
  reset();
}

void TemplateEstimator::set_tare(const Tare& tare) noexcept {
  tare_psia_ = tare.p_psia;
  tare_p0_psia_ = tare.p0_psia;
}

void TemplateEstimator::reset() {
  screen_.reset();
  filter_.reset();
  fit_ = TemplateFit{};
  reset_output(cfg_.edges.no_crossing_in);
}

TemplateFit TemplateEstimator::fit(const Sample& s) {
  TemplateFit f;
  const StationMask failed = screen_.update(s.p_psia);
  if (std::isfinite(s.phi_meas_deg) && s.phi_meas_deg < t_->no_train_below_deg) {
    f.valid = true;
    f.state = LeState::no_train;
    return f;
  }
  std::array<double, kStations> xs{}, r{};
  std::size_t m = 0;
  const double p0_scale = std::isfinite(tare_p0_psia_) && std::isfinite(s.p0_psia) && s.p0_psia > 0.0
                              ? s.p0_psia / tare_p0_psia_
                              : 1.0;
  for (std::size_t i = 0; i < kStations; ++i) {
    if (!has_station(cfg_.stations.used, i)) continue;
    // The tare scaled to this sample's P0: the duct's pressures scale with P0, so a P0 that falls during the run
    // (the regulator's Disturbance II) does not read as the LE moving. Without a P0 for either, the tare as taken.
    double den = tare_psia_[i] * p0_scale;
    if (!std::isfinite(den)) den = t_->tare_p_over_p0[i] * s.p0_psia;
    if (has_station(failed, i) || !(std::isfinite(den) && den > 0.0)) {
      f.excluded = static_cast<StationMask>(f.excluded | (1u << i));
      continue;
    }
    xs[m] = cfg_.stations.x_in[i];
    r[m] = s.p_psia[i] / den;
    ++m;
  }
  if (m < 2) return f;
  const LeTemplate& t = *t_;
  const double p0 = std::isfinite(s.p0_psia) ? s.p0_psia : t.profiles.front().p0_psia;
  const long long key = std::llround(p0 / kBlendStep_psia);
  if (!table_valid_ || key != table_key_) {
    t.blend_into(static_cast<double>(key) * kBlendStep_psia, table_.data());
    table_key_ = key;
    table_valid_ = true;
  }
  const double* table = table_.data();
  const double lo = xs[0] - kUpstreamReach_in, hi = xs[m - 1] + kDownstreamReach_in;
  const auto coarse = static_cast<int>((hi - lo) / kCoarseStep_in);
  double best = INFINITY, center = lo;
  for (int j = 0; j <= coarse; ++j) {
    const double x = lo + kCoarseStep_in * j;
    const double v = sum_of_squares(t, table, xs.data(), r.data(), m, x);
    if (v < best) best = v, center = x;
  }
  std::array<double, 2 * kFineHalf + 1> fine{};
  for (int k = -kFineHalf; k <= kFineHalf; ++k)
    fine[k + kFineHalf] = sum_of_squares(t, table, xs.data(), r.data(), m, center + kFineStep_in * k);
  int kb = 0;  // the fine minimum, over the whole scan (the first of equals)
  for (int k = 1; k <= 2 * kFineHalf; ++k)
    if (fine[k] < fine[kb]) kb = k;
  double x = center + kFineStep_in * (kb - kFineHalf), curv = 0.0;
  if (kb > 0 && kb < 2 * kFineHalf) {
    // Through a minimum and its two neighbours the parabola's vertex lies within half a step of it.
    const double sm = fine[kb - 1], s0 = fine[kb], sp = fine[kb + 1];
    curv = (sp - 2.0 * s0 + sm) / (kFineStep_in * kFineStep_in);
    if (curv > 0.0) x += std::clamp(0.5 * (sm - sp) / (sp - 2.0 * s0 + sm), -0.5, 0.5) * kFineStep_in;
  }
  f.valid = true;
  f.x_in = x;
  f.last_active_in = xs[m - 1];
  f.past_active = x > xs[m - 1];
  f.x_static_in = t.filter.tau_s > 0.0 && std::isfinite(s.phi_meas_deg)
                      ? t.static_x_in(s.phi_meas_deg, p0)
                      : std::numeric_limits<double>::quiet_NaN();
  // A flat minimum (no station near the LE) is no measurement: its variance is the duct's length squared.
  f.var_in2 = curv > 0.0 ? 2.0 * t.residual_sigma * t.residual_sigma / curv : 576.0;
  f.state = x > span_.last_in ? LeState::beyond : (x < span_.first_in ? LeState::upstream : LeState::in_array);
  return f;
}

double TemplateEstimator::update(const Sample& s) {
  fit_ = fit(s);
  const std::uint32_t excl = fit_.excluded ? kLeStationExcluded : kLeOk;
  if (!fit_.valid) return hold(excl | kLeTooFewStations, fit_.excluded);
  filter_.step(fit_, span_);
  switch (filter_.state()) {
    case LeState::no_train: return finish(cfg_.edges.no_crossing_in, excl | kLeNoCrossing | kLeNoTrain, fit_.excluded);
    // No station sees it: the LE is at least as far as the last used station, the nearest place the readings allow
    // (an LE just past it, called beyond, then errs by inches, not by the whole array as App H's 0 would), or the
    // configured no_crossing_in where that lies further downstream (a closed loop's "just past the P_BP port").
    case LeState::beyond:
      return finish(std::max(span_.last_in, cfg_.edges.no_crossing_in), excl | kLeNoCrossing, fit_.excluded);
    case LeState::upstream: return finish(filter_.x_in(), excl | kLeOutsideArray, fit_.excluded);
    case LeState::in_array: break;
  }
  return finish(filter_.x_in(), excl, fit_.excluded);
}

}  // namespace stc::control
