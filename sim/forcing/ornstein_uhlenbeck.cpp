// The smooth OU forcing (sim/forcing/ornstein_uhlenbeck.hpp holds the construction): knots advanced by the exact AR(1)
// into the ring buffer, a time mapped to the interval whose computed knot times bracket it, and the Catmull–Rom Hermite
// cubic and its derivative evaluated there.
#include "sim/forcing/ornstein_uhlenbeck.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace stc::sim {
namespace {

const OrnsteinUhlenbeckParams& checked(const OrnsteinUhlenbeckParams& p) {
  require_param(std::isfinite(p.sigma) && p.sigma >= 0.0, "sigma", p.sigma, "a finite sigma >= 0");
  require_param(std::isfinite(p.tau_s) && p.tau_s > 0.0, "tau_s", p.tau_s, "a finite tau_s > 0");
  require_param(std::isfinite(p.knot_dt_s) && p.knot_dt_s > 0.0, "knot_dt_s", p.knot_dt_s,
          "a finite knot_dt_s > 0");
  require_param(std::isfinite(p.t0_s), "t0_s", p.t0_s, "a finite start time");
  require_param(p.capacity_knots >= 4, "capacity_knots", static_cast<double>(p.capacity_knots),
          "capacity_knots >= 4 (one interval needs four knots)");
  return p;
}

// Cubic Hermite on [0, 1] with end values x0, x1 and end slopes d0, d1 per unit s (i.e. slope·Δ).
double hermite(double x0, double x1, double d0, double d1, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2.0 * s3 - 3.0 * s2 + 1.0) * x0 + (s3 - 2.0 * s2 + s) * d0 + (-2.0 * s3 + 3.0 * s2) * x1 +
         (s3 - s2) * d1;
}
double hermite_ds(double x0, double x1, double d0, double d1, double s) {
  const double s2 = s * s;
  return (6.0 * s2 - 6.0 * s) * x0 + (3.0 * s2 - 4.0 * s + 1.0) * d0 + (-6.0 * s2 + 6.0 * s) * x1 +
         (3.0 * s2 - 2.0 * s) * d1;
}

}  // namespace

OrnsteinUhlenbeck::OrnsteinUhlenbeck(const OrnsteinUhlenbeckParams& params, std::uint64_t seed)
    : params_(checked(params)),
      ar1_(exact_ar1(params.sigma, params.tau_s, params.knot_dt_s)),
      rng_(seed),
      ring_(params.capacity_knots, 0.0) {
  ring_[0] = params_.sigma * rng_.normal();  // knot −1, drawn from the stationary distribution
}

double OrnsteinUhlenbeck::knot_time_s(std::int64_t k) const {
  return params_.t0_s + static_cast<double>(k) * params_.knot_dt_s;
}

double OrnsteinUhlenbeck::stored(std::int64_t k) const {
  return ring_[static_cast<std::size_t>(k + 1) % ring_.size()];
}

double OrnsteinUhlenbeck::knot_value(std::int64_t k) const {
  if (k < first_ || k > last_) throw std::out_of_range("OrnsteinUhlenbeck::knot_value: knot not kept");
  return stored(k);
}

// The interval [t_k, t_{k+1}] holding t. Computed the same way by generate_until and value, so that a time
// generate_until(t) prepared is always evaluable.
std::int64_t OrnsteinUhlenbeck::interval_of(double t_s) const {
  auto k = static_cast<std::int64_t>(std::floor((t_s - params_.t0_s) / params_.knot_dt_s));
  // The division can round across a knot; settle on the interval whose knot times bracket t as computed.
  if (knot_time_s(k + 1) <= t_s) ++k;
  else if (knot_time_s(k) > t_s) --k;
  return k;
}

void OrnsteinUhlenbeck::generate_until(double t_s) {
  if (!(std::isfinite(t_s) && std::fabs(t_s - params_.t0_s) < 1e15 * params_.knot_dt_s))
    throw std::out_of_range("OrnsteinUhlenbeck::generate_until: time not finite or absurdly far");
  const std::int64_t need = interval_of(t_s) + 2;  // the interval's right neighbour, for the last slope
  const auto cap = static_cast<std::int64_t>(ring_.size());
  while (last_ < need) {
    const double next = ar1_.step(stored(last_), rng_.normal());
    ++last_;
    ring_[static_cast<std::size_t>(last_ + 1) % ring_.size()] = next;
    if (last_ - first_ + 1 > cap) ++first_;
  }
}

double OrnsteinUhlenbeck::window_begin_s() const {
  return knot_time_s(first_ + 1);
}
double OrnsteinUhlenbeck::window_end_s() const {
  return knot_time_s(last_ - 1);
}

OrnsteinUhlenbeck::Local OrnsteinUhlenbeck::locate(double t_s) const {
  if (!(t_s >= window_begin_s() && t_s <= window_end_s()))  // also refuses NaN
    throw std::out_of_range("OrnsteinUhlenbeck: time outside the generated window");
  std::int64_t k = interval_of(t_s);
  if (k == last_ - 1) k = last_ - 2;  // t on the window's last knot: the end of the previous interval
  const double s = (t_s - knot_time_s(k)) / params_.knot_dt_s;
  return {k, s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s)};  // rounding of t − t_k can step a hair outside [0, 1]
}

double OrnsteinUhlenbeck::value(double t_s) const {
  const Local l = locate(t_s);
  const double xm = stored(l.k - 1), x0 = stored(l.k), x1 = stored(l.k + 1), x2 = stored(l.k + 2);
  return hermite(x0, x1, 0.5 * (x1 - xm), 0.5 * (x2 - x0), l.s);
}

double OrnsteinUhlenbeck::derivative_per_s(double t_s) const {
  const Local l = locate(t_s);
  const double xm = stored(l.k - 1), x0 = stored(l.k), x1 = stored(l.k + 1), x2 = stored(l.k + 2);
  return hermite_ds(x0, x1, 0.5 * (x1 - xm), 0.5 * (x2 - x0), l.s) / params_.knot_dt_s;
}

}  // namespace stc::sim
