// The Ch VI control stack (controller/stack/control_stack.hpp): at construction the deadbeat gain and observers from
// the second-order ARX models and the u_I range the limits can reach, sampled from the map; per sample the observers,
// the integral loop or the scheduled feedback, the command at set boundaries, and the delay line of issued commands.
#include "controller/stack/control_stack.hpp"

#include <algorithm>
#include <cmath>

#include "controller/design/pole_placement.hpp"
#include "controller/design/state_space.hpp"
#include "core/error.hpp"

namespace stc::control {
namespace {

double p1_tare_of(const Tare* tare) { return tare != nullptr ? tare->p_psia[0] : 0.0; }

/// Edge values and held estimates are not measurements of the LE: the Kalman filter skips them.
constexpr std::uint32_t kNotAMeasurement = kLeNoCrossing | kLeFirstStation | kLeLastStation | kLeHeld |
                                           kLeWarmingUp | kLeTooFewStations;

}  // namespace

const char* variant_name(StackVariant v) noexcept {
  switch (v) {
    case StackVariant::rig: return "rig";
    case StackVariant::literal: return "literal";
    case StackVariant::lqr: return "lqr";
    case StackVariant::lqg: return "lqg";
  }
  return "rig";
}

double ControlStack::inverse(double u) const noexcept {
  return cfg_.inverse(forward_.unscale(u));
}

ControlStack::ControlStack(const StackConfig& c, const Tare* tare)
    : cfg_(c), estimator_(make_estimator(c.estimator, c.measure, tare)), unstart_(c.unstart, p1_tare_of(tare)) {
  require_param(c.ki >= 0.0 && c.ki < 1.0, "ki", c.ki, "0 <= ki < 1 (per sample)");
  require_param(c.delay_samples >= 0 && c.delay_samples <= 1000, "delay_samples", c.delay_samples, "0..1000");
  require_param(c.samples_per_set >= 1 && c.samples_per_set <= 1000, "samples_per_set", c.samples_per_set, "1..1000");
  require_param(c.phi_min_deg < c.phi_max_deg, "phi_max_deg", c.phi_max_deg, "> phi_min_deg");
  require_param(c.rate_max_deg_s >= 0.0, "rate_max_deg_s", c.rate_max_deg_s, ">= 0 (0: none)");
  if (c.shock_a.size() > 2 || c.shock_b.size() > 2 || c.ramp_a.size() > 2 || c.ramp_b.size() > 2)
    throw InputError("model", "the Ch VI stack takes second-order ARX models (Eq 3.2, 5.24-5.26); expected na, nb <= 2");
  forward_ = BelievedMap::about_middle(cfg_.forward, c.phi_min_deg, c.phi_max_deg, c.feedback.error.gain_scale);
  require_param(forward_.gain > 0.0 && forward_.gain <= 10.0, "gain_scale", forward_.gain, "0 < scale <= 10");
  if (c.variant == StackVariant::lqr || c.variant == StackVariant::lqg) {
    FeedbackConfig fc = c.feedback;
    fc.kalman = c.variant == StackVariant::lqg;
    fc.model.sample_period_s = 1.0 / c.measure.sample_rate_hz;
    feedback_ = std::make_unique<ScheduledFeedback>(fc);
  }
  const StateSpace shock = companion_from_arx(c.shock_a, c.shock_b);
  const StateSpace ramp = companion_from_arx(c.ramp_a, c.ramp_b);
  if (shock.order() != 2 || ramp.order() != 2)
    throw InputError("model", "expected second-order shock-train and ramp models");
  as_ = shock.a;
  bs_ = shock.b;
  cs_ = shock.c;
  ar_ = ramp.a;
  br_ = ramp.b;
  cr_ = ramp.c;
  k_db_ = ackermann(series(ramp, shock));  // Eq 6.30
  l_s_ = observer_gain(shock);              // Eq 6.31–6.32
  l_r_ = observer_gain(ramp);
  // The u_I range the command limits can reach (the map need not be monotone: sample it).
  u_lo_ = u_hi_ = forward_(c.phi_min_deg);
  for (int i = 1; i <= 400; ++i) {
    const double u = forward_(c.phi_min_deg + (c.phi_max_deg - c.phi_min_deg) * i / 400.0);
    u_lo_ = std::min(u_lo_, u);
    u_hi_ = std::max(u_hi_, u);
  }
  // The ramp observer's input v(k − d): the command issued d samples ago (d ≥ 1: the command computed at
  // sample k acts from k + 1 at the earliest).
  delay_.assign(static_cast<std::size_t>(std::max(c.delay_samples, 1)), c.safe_deg);
  engage(c.safe_deg);
}

void ControlStack::set_tare(const Tare& tare) noexcept {
  estimator_->set_tare(tare);
  unstart_.set_p1_tare(p1_tare_of(&tare));
}

void ControlStack::engage(double phi_cmd_deg) noexcept {
  phi_cmd_ = phi_cmd_deg;
  u_i_ = std::clamp(forward_(phi_cmd_deg), u_lo_, u_hi_);
  // Observers at the steady state of a constant input, x = (I − A)⁻¹ B u.
  const Eigen::Vector2d xs = (Eigen::Matrix2d::Identity() - as_).fullPivLu().solve(bs_ * forward_(phi_cmd_deg));
  const Eigen::Vector2d xr = (Eigen::Matrix2d::Identity() - ar_).fullPivLu().solve(br_ * phi_cmd_deg);
  xs_ = xs.allFinite() ? xs : Eigen::Vector2d::Zero();
  xr_ = xr.allFinite() ? xr : Eigen::Vector2d::Zero();
  std::fill(delay_.begin(), delay_.end(), phi_cmd_deg);
  delay_head_ = 0;
  k_ = 0;
  estimator_->reset();
  if (feedback_) feedback_engaged_ = false;  // engaged at the first sample, on its readings
}

EdgeInfo ControlStack::edge_info() const noexcept {
  // An edge value bounds the LE at the first or last station still in use.
  EdgeInfo edge;
  const LeState state = estimator_->state();
  if (state != LeState::beyond && state != LeState::upstream) return edge;
  std::array<std::size_t, kStations> act{};
  const std::size_t n = active_stations(cfg_.measure.stations.used, estimator_->excluded(), act);
  if (n == 0) return edge;
  edge.side = state == LeState::beyond ? 1 : -1;
  edge.bound_in = cfg_.measure.stations.x_in[act[edge.side > 0 ? n - 1 : 0]];
  return edge;
}

double ControlStack::feedback_step(const Sample& s, double x_meas, double x_des_in, StackOutput& out) noexcept {
  if (!feedback_engaged_) {
    feedback_->engage(phi_cmd_, x_meas, s.p0_psia);
    feedback_engaged_ = true;
  }
  const bool valid = (estimator_->flags() & kNotAMeasurement) == 0;
  const double phi =
      feedback_->update(x_meas, valid, s.phi_meas_deg, s.p0_psia, x_des_in, valid ? EdgeInfo{} : edge_info());
  out.x_ref_in = feedback_->x_ref_in();
  if (feedback_->governed()) out.flags |= kStackGoverned;
  out.u_i = feedback_->u_i();
  out.u_db = feedback_->v() - feedback_->u_i();
  return phi;
}

StackOutput ControlStack::step(const Sample& s, double x_des_in) noexcept {
  StackOutput out;
  const double x_meas = estimator_->update(s);
  out.le_flags = estimator_->flags();
  if (out.le_flags != 0) out.flags |= kStackMeasureFlags;
  out.x_meas_in = x_meas;
  const double phi_meas = s.phi_meas_deg;

  // Observers (Eq 6.31), one step with this sample's measurements.
  const double v_delayed = delay_[delay_head_];  // the command issued delay_samples ago
  const double u_nl_meas = std::isfinite(phi_meas) ? forward_(phi_meas) : forward_(v_delayed);
  out.residual_x_in = x_meas - cs_ * xs_;
  out.residual_phi_deg = (std::isfinite(phi_meas) ? phi_meas : cr_ * xr_) - cr_ * xr_;
  xs_ = as_ * xs_ + bs_ * u_nl_meas + l_s_ * out.residual_x_in;
  xr_ = ar_ * xr_ + br_ * v_delayed + l_r_ * out.residual_phi_deg;
  out.xs_hat = {xs_(0), xs_(1)};
  out.xr_hat = {xr_(0), xr_(1)};

  double phi_wanted = 0.0;
  if (!feedback_) {
    // Integral loop in u_NL units, held inside what the limits can reach (anti-windup).
    u_i_ += cfg_.ki * (x_des_in - x_meas);
    if (u_i_ < u_lo_ || u_i_ > u_hi_) {
      u_i_ = std::clamp(u_i_, u_lo_, u_hi_);
      out.flags |= kStackWindup;
    }
    out.u_i = u_i_;
    out.x_ref_in = x_des_in;
    if (cfg_.variant == StackVariant::literal) {
      Eigen::Vector4d x;
      x << xs_, xr_;
      out.u_db = -(k_db_ * x)(0);
    }
  } else {  // lqr, lqg: the scheduled feedback computes the command
    phi_wanted = feedback_step(s, x_meas, x_des_in, out);
  }

  // The command: inverse map, limits, rate limit; issued at set boundaries, held between them.
  double phi = phi_cmd_;
  const bool boundary = k_ % static_cast<std::uint64_t>(cfg_.samples_per_set) == 0;
  if (boundary) {
    phi = feedback_ ? phi_wanted : inverse(out.u_i + out.u_db);
    if (!std::isfinite(phi)) phi = phi_cmd_;
    if (feedback_ && (phi <= feedback_->phi_min_deg() || phi >= feedback_->phi_max_deg())) out.flags |= kStackClipped;
    if (cfg_.rate_max_deg_s > 0.0) {
      const double dt = static_cast<double>(cfg_.samples_per_set) / cfg_.measure.sample_rate_hz;
      const double step_max = cfg_.rate_max_deg_s * dt;
      if (std::fabs(phi - phi_cmd_) > step_max) {
        phi = phi_cmd_ + std::copysign(step_max, phi - phi_cmd_);
        out.flags |= kStackRateLimited;
      }
    }
    if (phi < cfg_.phi_min_deg || phi > cfg_.phi_max_deg) {
      phi = std::clamp(phi, cfg_.phi_min_deg, cfg_.phi_max_deg);
      out.flags |= kStackClipped;
    }
  } else {
    out.flags |= kStackHeld;
  }
  if (unstart_.update(s, x_meas)) {
    phi = cfg_.safe_deg;
    out.flags |= kStackUnstart;
  }
  phi_cmd_ = phi;
  out.phi_cmd_deg = phi;
  if (feedback_) feedback_->commit(phi);
  // The delay line: the slot just read (v(k − d)) takes this command, read again as v at step k + d.
  delay_[delay_head_] = phi;
  delay_head_ = (delay_head_ + 1) % delay_.size();
  ++k_;
  return out;
}

}  // namespace stc::control
