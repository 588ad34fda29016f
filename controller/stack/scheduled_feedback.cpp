// The scheduled LQR/LQG feedback of controller/stack/scheduled_feedback.hpp: one design per (P0 point, LE knot) made at
// construction, blended every sample by hat weights on the filtered P0 and LE, the map inverted by Newton safeguarded
// by bisection, and the integral frozen while a limit holds the command back against the error.
#include "controller/stack/scheduled_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {
namespace {

/// Linear interpolation weights of `x` on ascending knots (clamped at the ends), written into `w`.
void hat_weights(const std::vector<double>& knots, double x, double* w) {
  const std::size_t n = knots.size();
  for (std::size_t i = 0; i < n; ++i) w[i] = 0.0;
  if (n == 1 || !(x > knots.front())) {
    w[0] = 1.0;
    return;
  }
  if (x >= knots.back()) {
    w[n - 1] = 1.0;
    return;
  }
  std::size_t i = 0;
  while (knots[i + 1] < x) ++i;
  const double lam = (x - knots[i]) / (knots[i + 1] - knots[i]);
  w[i] = 1.0 - lam;
  w[i + 1] = lam;
}

constexpr std::size_t kMaxKnots = 16;

}  // namespace

void check_point(const SchedulePoint& p) {
  require_param(p.phi_min_deg < p.phi_max_deg, "phi_max_deg", p.phi_max_deg, "> phi_min_deg");
  if (p.le_x_in.empty() || p.le_x_in.size() > kMaxKnots) throw InputError("le_x_in", "expected 1 to 16 knots");
  if (p.le_tau_s.size() != p.le_x_in.size()) throw InputError("le_tau_s", "expected one tau per le_x_in knot");
  for (std::size_t j = 0; j < p.le_x_in.size(); ++j) {
    if (j > 0 && !(p.le_x_in[j] > p.le_x_in[j - 1])) throw InputError("le_x_in", "the knots must increase");
    require_param(p.le_tau_s[j] > 0.0 && p.le_tau_s[j] <= 10.0, "le_tau_s", p.le_tau_s[j], "0 < tau <= 10 s");
  }
  // The command is the map's inverse on the branch: the map must be strictly monotone there.
  const double sgn = p.forward(p.phi_max_deg) > p.forward(p.phi_min_deg) ? 1.0 : -1.0;
  double prev = p.forward(p.phi_min_deg);
  for (int k = 1; k <= 400; ++k) {
    const double phi = p.phi_min_deg + (p.phi_max_deg - p.phi_min_deg) * k / 400.0;
    const double u = p.forward(phi);
    if (!(sgn * (u - prev) > 0.0))
      throw InputError("static_map", "not strictly monotone on [phi_min_deg, phi_max_deg] (it turns near " +
                                         std::to_string(phi) + " deg); expected the map's monotone branch");
    prev = u;
  }
}

ScheduledFeedback::ScheduledFeedback(const FeedbackConfig& c) : cfg_(c) {
  if (c.schedule.empty()) throw InputError("schedule", "no schedule points; expected at least one {p0_psia, static_map, ...}");
  if (c.schedule.size() > kMaxKnots) throw InputError("schedule", "more than 16 schedule points");
  require_param(c.schedule_tau_s > 0.0 && c.schedule_tau_s <= 10.0, "schedule_tau_s", c.schedule_tau_s, "0 < tau <= 10 s");
  require_param(c.windup_in >= 0.0, "windup_in", c.windup_in, ">= 0 (u_NL units)");
  require_param(c.error.gain_scale > 0.0 && c.error.gain_scale <= 10.0, "gain_scale", c.error.gain_scale, "0 < scale <= 10");
  require_param(c.error.tau_scale > 0.0 && c.error.tau_scale <= 10.0, "tau_scale", c.error.tau_scale, "0 < scale <= 10");
  for (std::size_t i = 0; i < c.schedule.size(); ++i) {
    const SchedulePoint& p = c.schedule[i];
    if (i > 0 && !(p.p0_psia > c.schedule[i - 1].p0_psia))
      throw InputError("schedule", "the points' p0_psia do not increase; expected ascending p0_psia");
    check_point(p);
  }
  if (c.governor.enabled && !c.kalman)
    throw InputError("governor.enabled",
                     "the constraint layer needs a Kalman filter's covariance; expected variant lqg");
  if (c.governor.enabled) z_eps_ = upper_normal_quantile(c.governor.probability);
  // Designs: one per (point, knot), all with the model's delay, servo and forcing.
  LoopModel lm = c.model;
  lm.delay_samples += c.error.delay_offset_samples;
  require_param(lm.delay_samples >= 0, "delay_offset_samples", c.error.delay_offset_samples, "a model delay >= 0");
  for (const SchedulePoint& p : c.schedule) {
    std::vector<Design> row;
    for (double tau : p.le_tau_s) {
      lm.le_tau_s = tau * c.error.tau_scale;
      Design d;
      d.model = augment(lm);
      d.fb = design_lqr(d.model, c.weights);
      if (c.kalman) {
        NoiseModel nm = c.noise;
        nm.dist_sigma_u = p.dist_sigma_u;
        const KalmanFilter kf = kalman_filter(d.model, nm);
        d.m = kf.m;
        if (c.governor.enabled) {
          d.gov = design_governor(d.model, d.fb, kf, c.governor);
          gov_g_nonnegative_ = gov_g_nonnegative_ && (d.gov.g.array() >= 0.0).all();
        }
      } else {
        d.m = le_observer_gain(d.model, c.observer_pole);
        d.fb.k(d.model.k_w()) = d.fb.k(d.model.k_ws()) = 0.0;  // no disturbance states to feed forward
      }
      row.push_back(std::move(d));
    }
    designs_.push_back(std::move(row));
  }
  for (const SchedulePoint& p : cfg_.schedule)
    maps_.push_back(BelievedMap::about_middle(p.forward, p.phi_min_deg, p.phi_max_deg, c.error.gain_scale));
  const AugmentedModel& m0 = designs_[0][0].model;
  const int n = m0.n();
  a_ = m0.a;
  b_ = m0.b;
  steady_ = m0.steady;
  servo_c_ = m0.c.row(1).segment(1, m0.n_servo()).transpose();
  xi_ = xi_prior_ = Eigen::VectorXd::Zero(n);
  k_ = Eigen::RowVectorXd::Zero(n);
  m_ = Eigen::MatrixXd::Zero(n, 2);
  wp_.assign(cfg_.schedule.size(), 0.0);
  for (const SchedulePoint& p : cfg_.schedule) p0_knots_.push_back(p.p0_psia);
  alpha_ = 1.0 - std::exp(-c.model.sample_period_s / c.schedule_tau_s);
  z_ = Eigen::VectorXd::Zero(n + 1);
  const Eigen::Index rows = designs_[0][0].gov.g.size();  // every design has the same rows (delay, horizon)
  gov_f_ = gov_g_ = gov_s_ = gov_a_ = gov_b_ = Eigen::VectorXd::Zero(rows);
  blend(cfg_.schedule[0].p0_psia, cfg_.schedule[0].le_x_in[0]);
}

void ScheduledFeedback::blend(double p0, double x) noexcept {
  double wpt[kMaxKnots], wk[kMaxKnots];
  hat_weights(p0_knots_, p0, wpt);
  k_.setZero();
  m_.setZero();
  k_i_ = a_le_ = phi_lo_ = phi_hi_ = 0.0;
  n_active_ = 0;
  for (std::size_t i = 0; i < cfg_.schedule.size(); ++i) {
    wp_[i] = wpt[i];
    if (wpt[i] == 0.0) continue;
    const SchedulePoint& p = cfg_.schedule[i];
    hat_weights(p.le_x_in, x, wk);
    phi_lo_ += wpt[i] * p.phi_min_deg;
    phi_hi_ += wpt[i] * p.phi_max_deg;
    for (std::size_t j = 0; j < p.le_x_in.size(); ++j) {
      const double w = wpt[i] * wk[j];
      if (w == 0.0) continue;
      const Design& d = designs_[i][j];
      k_ += w * d.fb.k;
      m_ += w * d.m;
      k_i_ += w * d.fb.k_i;
      a_le_ += w * d.model.a_le;
      if (n_active_ < kMaxActive) {  // hat weights on two axes: at most 2 × 2 non-zero
        active_[n_active_] = &d;
        active_w_[n_active_++] = w;
      }
    }
  }
}

double ScheduledFeedback::map(double phi) const noexcept {
  double u = 0.0;
  for (std::size_t i = 0; i < maps_.size(); ++i)
    if (wp_[i] != 0.0) u += wp_[i] * maps_[i](phi);
  return u;
}

double ScheduledFeedback::invert(double v) const noexcept {
  double lo = phi_lo_, hi = phi_hi_;
  const double f_lo = map(lo) - v, f_hi = map(hi) - v;
  if (!std::isfinite(v)) return 0.5 * (lo + hi);
  if (f_lo * f_hi >= 0.0) return std::fabs(f_lo) <= std::fabs(f_hi) ? lo : hi;  // v beyond the branch: its end
  const bool rising = f_hi > f_lo;
  double phi = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    const double f = map(phi) - v;
    if (std::fabs(f) < 1e-10) break;
    if ((f > 0.0) == rising) hi = phi; else lo = phi;
    double slope = 0.0;
    for (std::size_t i = 0; i < maps_.size(); ++i)
      if (wp_[i] != 0.0) slope += wp_[i] * maps_[i].derivative(phi);
    double next = slope != 0.0 ? phi - f / slope : 0.5 * (lo + hi);  // Newton on the local gain P'(φ)
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);          // safeguard: bisect
    if (hi - lo < 1e-12) break;
    phi = next;
  }
  return phi;
}

void ScheduledFeedback::engage(double phi_cmd_deg, double x_meas_in, double p0_psia) noexcept {
  p0_f_ = std::isfinite(p0_psia) ? p0_psia : cfg_.schedule.back().p0_psia;
  x_f_ = std::isfinite(x_meas_in) ? x_meas_in : cfg_.schedule.back().le_x_in.back();
  blend(p0_f_, x_f_);
  const double phi = std::clamp(phi_cmd_deg, phi_lo_, phi_hi_);
  const double v0 = map(phi);
  const double x0 = std::isfinite(x_meas_in) ? x_meas_in : v0;
  xi_prior_ = v0 * steady_;
  xi_prior_(0) = x0;
  if (cfg_.kalman) xi_prior_(designs_[0][0].model.k_ws()) = x0 - v0;  // a steady offset: the slow disturbance
  xi_ = xi_prior_;
  // u_I so that v = v0 at x_Des = x0: v = x_Des − K (ξ − x_Des ξ_ss) + u_I.
  u_i_ = v0 - x0 + k_.dot(xi_ - x0 * steady_);
  v_ = v0;
  r_ = x0;  // the reference starts where the LE is and is governed toward x_Des from there
  governed_ = false;
  e_ = 0.0;
  engaged_ = true;
}

double ScheduledFeedback::update(double x_meas_in, bool x_valid, double phi_meas_deg, double p0_psia,
                                 double x_des_in, EdgeInfo edge) noexcept {
  if (std::isfinite(p0_psia)) p0_f_ += alpha_ * (p0_psia - p0_f_);
  x_f_ += alpha_ * (xi_prior_(0) - x_f_);
  blend(p0_f_, x_f_);
  // Measurement update (the filter form: this sample's readings act on this sample's command).
  const bool xv = x_valid && std::isfinite(x_meas_in);
  double nu_x = xv ? x_meas_in - xi_prior_(0) : 0.0;
  // A censored reading: only what contradicts the estimate is information, and the station is its nearest value.
  if (!xv && std::isfinite(edge.bound_in) && edge.side * (edge.bound_in - xi_prior_(0)) > 0.0)
    nu_x = edge.bound_in - xi_prior_(0);
  const double s_prior = servo_c_.dot(xi_prior_.segment(1, servo_c_.size()));
  const double nu_s = std::isfinite(phi_meas_deg) ? map(std::clamp(phi_meas_deg, phi_lo_, phi_hi_)) - s_prior : 0.0;
  xi_ = xi_prior_;
  xi_.noalias() += m_.col(0) * nu_x;
  xi_.noalias() += m_.col(1) * nu_s;
  const double r = govern(x_des_in);
  // The error the integral sees: the measurement, an edge value as read (as Table 6.3's e takes it: the integral
  // then zeroes the mean of x_Meas − x_Des also where the LE crosses the first or last station now and then), or
  // the estimate while the reading is held.
  const bool edge_read = edge.side != 0 && std::isfinite(x_meas_in);
  e_ = r - (xv || edge_read ? x_meas_in : xi_(0));
  const double dev = k_.dot(xi_) - r * k_.dot(steady_);
  v_ = r - dev + u_i_;
  return invert(v_);
}

double ScheduledFeedback::govern(double x_des_in) noexcept {
  governed_ = false;
  if (!cfg_.governor.enabled || !std::isfinite(x_des_in)) return r_ = x_des_in;
  if (!std::isfinite(r_)) r_ = x_des_in;
  // Toward downstream (or staying), with every row's step response g_i ≥ 0: no row's slack falls with κ, so κ = 1
  // without looking (the common case costs nothing).
  if (gov_g_nonnegative_ && x_des_in >= r_) return r_ = x_des_in;
  // The blended rows at this state: x̄_i = f_i + g_i r, the bound x_min + z_ε s_i.
  z_.head(xi_.size()) = xi_;
  z_(xi_.size()) = u_i_;
  gov_f_.setZero();
  gov_g_.setZero();
  gov_s_.setZero();
  for (int i = 0; i < n_active_; ++i) {
    const GovernorDesign& g = active_[i]->gov;
    gov_f_.noalias() += active_w_[i] * (g.h * z_);
    gov_g_.noalias() += active_w_[i] * g.g;
    gov_s_.noalias() += active_w_[i] * g.s;
  }
  // Each row's slack at κ = 0 and its change per unit κ.
  const double d = x_des_in - r_;
  gov_a_ = gov_f_ + gov_g_ * r_ - (cfg_.governor.x_min_in + z_eps_ * gov_s_.array()).matrix();
  gov_b_ = gov_g_ * d;
  const double kappa = governor_kappa(gov_a_.data(), gov_b_.data(), static_cast<int>(gov_a_.size()));
  r_ = kappa >= 1.0 ? x_des_in : r_ + kappa * d;
  governed_ = kappa < 1.0;
  return r_;
}

void ScheduledFeedback::commit(double phi_issued_deg) noexcept {
  const double phi = std::isfinite(phi_issued_deg) ? std::clamp(phi_issued_deg, phi_lo_, phi_hi_) : phi_lo_;
  const double v_app = map(phi);
  // Conditional integration: frozen while a limit holds the command back, in the direction the error pushes, by
  // more than windup_in. A clip shallower than that is the noise's (the forcing's cancellation swings v by inches):
  // integrating through it keeps the mean error at zero near a branch end, where freezing at every clip would
  // skip one side's errors only.
  const bool at_limit = phi <= phi_lo_ + 1e-9 || phi >= phi_hi_ - 1e-9;
  const double held_back = v_ - v_app;
  if (!(at_limit && held_back * e_ > 0.0 && std::fabs(held_back) > cfg_.windup_in)) u_i_ += k_i_ * e_;
  // Time update with the blended LE pole: row 0 of A is a x + (1 − a)(C_s x_s + w).
  const Eigen::Index n = a_.rows();
  a_(0, 0) = a_le_;
  a_.block(0, 1, 1, n - 3) = (1.0 - a_le_) * servo_c_.transpose();
  a_(0, n - 2) = a_(0, n - 1) = 1.0 - a_le_;
  xi_prior_.noalias() = a_ * xi_;
  xi_prior_.noalias() += b_ * v_app;
}

}  // namespace stc::control
