// The actuator's exact segment over one sample interval (sim/actuator/actuator_segment.hpp holds the method): pieces
// built in order, each ended at the next switching instant by bisection on a monotone stretch; a state on the rate
// limit is classified by where it is heading, within a 1e-12 relative slack.
#include "sim/actuator/actuator_segment.hpp"

#include <cmath>
#include <stdexcept>

namespace stc::sim {
namespace {

// Relative slack on the rate limit when deciding a piece's mode, so that a state sitting on the limit
// (a switching instant found by bisection) is classified by where it is heading, not by rounding.
constexpr double kRateSlack = 1e-12;

// Bisection for a function that is monotone on [lo, hi] with f(lo) ≤ 0 < f(hi): returns a point at most a few
// ulp past the crossing (f ≥ 0 there), so that the state handed to the next piece is on the far side.
template <class F>
double crossing(F&& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (f(mid) >= 0.0) hi = mid; else lo = mid;
  }
  return hi;
}

}  // namespace

ActuatorSegment::ActuatorSegment(const ActuatorState& x0, double setpoint_deg, double pole_per_s,
                                 double rate_max_deg_per_s, double h_s)
    : a_(pole_per_s), r_(rate_max_deg_per_s), v_(setpoint_deg), h_(h_s), lag0_(x0.lag_deg) {
  Piece p{0.0, mode_at(x0), x0};
  for (;;) {
    if (n_ == kMaxPieces) throw std::logic_error("ActuatorSegment: more switching instants than possible");
    pieces_[n_++] = p;
    const double end = p.mode == 0 ? linear_end(p) : saturated_end(p);
    if (end >= h_) break;
    const ActuatorState x = evolve(p, end);
    int mode = mode_at(x);
    if (mode == p.mode) mode = p.mode == 0 ? (x.lag_deg > x.phi_deg ? 1 : -1) : 0;  // the crossing was real
    p = Piece{end, mode, x};
  }
}

double ActuatorSegment::lag_at(double tau_s) const {
  return v_ + (lag0_ - v_) * std::exp(-a_ * tau_s);
}

int ActuatorSegment::mode_at(const ActuatorState& x) const {
  if (!std::isfinite(r_)) return 0;
  const double w = a_ * (x.lag_deg - x.phi_deg);  // the rate the linear law asks for
  const double lag_rate = a_ * (v_ - x.lag_deg);
  if (w > r_ * (1.0 + kRateSlack)) return 1;
  if (w < -r_ * (1.0 + kRateSlack)) return -1;
  // On the limit: saturated if the demanded rate keeps growing past it while φ' = ±r, i.e. d/dt a(lag − φ) > 0.
  if (w >= r_ * (1.0 - kRateSlack)) return lag_rate - r_ > 0.0 ? 1 : 0;
  if (w <= -r_ * (1.0 - kRateSlack)) return lag_rate + r_ < 0.0 ? -1 : 0;
  return 0;
}

ActuatorState ActuatorSegment::evolve(const Piece& p, double tau_s) const {
  const double t = tau_s - p.tau0_s;
  const double lag = lag_at(tau_s);
  if (p.mode != 0) return {p.x0.phi_deg + static_cast<double>(p.mode) * r_ * t, lag};
  const double e = p.x0.lag_deg - v_;
  return {v_ + ((p.x0.phi_deg - v_) + a_ * e * t) * std::exp(-a_ * t), lag};
}

// Linear piece: ω(t) = a (d − a e t) e^{−at} with d = lag₀ − φ₀, e = lag₀ − v; one extremum at t* = (d + e)/(a e).
double ActuatorSegment::linear_end(const Piece& p) const {
  const double span = h_ - p.tau0_s;
  if (!std::isfinite(r_)) return h_;
  const double d = p.x0.lag_deg - p.x0.phi_deg, e = p.x0.lag_deg - v_;
  auto omega = [&](double t) { return a_ * (d - a_ * e * t) * std::exp(-a_ * t); };
  double splits[3] = {0.0, span, span};
  std::size_t n = 2;
  if (e != 0.0) {
    const double t_star = (d + e) / (a_ * e);
    if (t_star > 0.0 && t_star < span) {
      splits[1] = t_star;
      n = 3;
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double lo = splits[i], hi = splits[i + 1];
    if (omega(hi) > r_) return p.tau0_s + crossing([&](double t) { return omega(t) - r_; }, lo, hi);
    if (omega(hi) < -r_) return p.tau0_s + crossing([&](double t) { return -omega(t) - r_; }, lo, hi);
  }
  return h_;
}

// Saturated piece (sign σ): the slack s(t) = σ a (lag − φ) − r falls below 0 where the limit lets go.
// s'(t) = a (σ a (v − lag₀') e^{−at} − r) is monotone, so s has at most one extremum, at t_e below.
double ActuatorSegment::saturated_end(const Piece& p) const {
  const double span = h_ - p.tau0_s;
  const double sg = static_cast<double>(p.mode);
  auto slack = [&](double t) {
    const ActuatorState x = evolve(p, p.tau0_s + t);
    return sg * a_ * (x.lag_deg - x.phi_deg) - r_;
  };
  double splits[3] = {0.0, span, span};
  std::size_t n = 2;
  const double pull = sg * a_ * (v_ - p.x0.lag_deg);  // σ · lag' at the piece's start
  if (pull > r_) {
    const double t_e = std::log(pull / r_) / a_;
    if (t_e > 0.0 && t_e < span) {
      splits[1] = t_e;
      n = 3;
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double lo = splits[i], hi = splits[i + 1];
    if (slack(hi) < 0.0) return p.tau0_s + crossing([&](double t) { return -slack(t); }, lo, hi);
  }
  return h_;
}

const ActuatorSegment::Piece& ActuatorSegment::piece_at(double tau_s) const {
  std::size_t i = 0;
  while (i + 1 < n_ && pieces_[i + 1].tau0_s <= tau_s) ++i;
  return pieces_[i];
}

ActuatorState ActuatorSegment::state(double tau_s) const {
  const double t = tau_s < 0.0 ? 0.0 : (tau_s > h_ ? h_ : tau_s);
  return evolve(piece_at(t), t);
}

double ActuatorSegment::rate_deg_per_s(double tau_s) const {
  const double t = tau_s < 0.0 ? 0.0 : (tau_s > h_ ? h_ : tau_s);
  const Piece& p = piece_at(t);
  if (p.mode != 0) return static_cast<double>(p.mode) * r_;
  const ActuatorState x = evolve(p, t);
  return a_ * (x.lag_deg - x.phi_deg);
}

}  // namespace stc::sim
