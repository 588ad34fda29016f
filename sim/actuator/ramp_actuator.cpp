// The ramp actuator of sim/actuator/ramp_actuator.hpp: its parameters checked at construction (the delay a whole number
// of sample periods), the set point clamp(g·u), the rate clamp of the two-lag right-hand side, and its exact segments.
#include "sim/actuator/ramp_actuator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace stc::sim {
namespace {

const RampActuatorParams& checked(const RampActuatorParams& p) {
  require_param(std::isfinite(p.gain_per_s2) && p.gain_per_s2 > 0.0, "gain_per_s2", p.gain_per_s2,
          "a finite gain_per_s2 > 0 (Eq 3.1: 27225)");
  require_param(std::isfinite(p.pole_per_s) && p.pole_per_s > 0.0, "pole_per_s", p.pole_per_s,
          "a finite pole_per_s > 0 (Eq 3.1: 164.9)");
  require_param(std::isfinite(p.sample_period_s) && p.sample_period_s > 0.0 && p.sample_period_s <= 1.0,
          "sample_period_s", p.sample_period_s, "0 < sample_period_s <= 1");
  require_param(std::isfinite(p.delay_s) && p.delay_s >= 0.0 && p.delay_s <= 10.0, "delay_s", p.delay_s,
          "0 <= delay_s <= 10 (Eq 3.1: 0.018)");
  const double n = p.delay_s / p.sample_period_s;
  require_param(std::fabs(n - std::round(n)) <= 1e-6 * std::max(1.0, n), "delay_s", p.delay_s,
          "a whole number of sample periods (0.018 s is 18 at 1 kHz, 180 at 10 kHz)");
  require_param(std::isfinite(p.phi_min_deg) && p.phi_min_deg >= -90.0, "phi_min_deg", p.phi_min_deg,
          "-90 <= phi_min_deg < phi_max_deg");
  require_param(std::isfinite(p.phi_max_deg) && p.phi_max_deg > p.phi_min_deg && p.phi_max_deg <= 90.0,
          "phi_max_deg", p.phi_max_deg, "phi_min_deg < phi_max_deg <= 90");
  require_param(p.rate_max_deg_per_s > 0.0, "rate_max_deg_per_s", p.rate_max_deg_per_s,
          "rate_max_deg_per_s > 0 (infinite: no rate limit)");
  require_param(std::isfinite(p.meas_offset_deg) && std::fabs(p.meas_offset_deg) <= 5.0, "meas_offset_deg",
          p.meas_offset_deg, "|meas_offset_deg| <= 5");
  return p;
}

}  // namespace

RampActuator::RampActuator(const RampActuatorParams& params)
    : params_(checked(params)),
      gain_(params.gain_per_s2 / (params.pole_per_s * params.pole_per_s)),
      delay_samples_(static_cast<std::size_t>(std::llround(params.delay_s / params.sample_period_s))) {}

double RampActuator::setpoint_deg(double delayed_command_deg) const {
  return std::clamp(gain_ * delayed_command_deg, params_.phi_min_deg, params_.phi_max_deg);
}

ActuatorState RampActuator::rest_state(double command_deg) const {
  const double v = setpoint_deg(command_deg);
  return {v, v};
}

double RampActuator::rate_deg_per_s(const ActuatorState& x) const {
  const double r = params_.rate_max_deg_per_s;
  return std::clamp(params_.pole_per_s * (x.lag_deg - x.phi_deg), -r, r);
}

ActuatorState RampActuator::derivative(const ActuatorState& x, double setpoint_deg) const {
  return {rate_deg_per_s(x), params_.pole_per_s * (setpoint_deg - x.lag_deg)};
}

void RampActuator::rhs(std::span<const double, kStates> x, double setpoint_deg,
                       std::span<double, kStates> dxdt) const {
  const ActuatorState d = derivative({x[0], x[1]}, setpoint_deg);
  dxdt[0] = d.phi_deg;
  dxdt[1] = d.lag_deg;
}

ActuatorSegment RampActuator::segment(const ActuatorState& x0, double setpoint_deg) const {
  return segment(x0, setpoint_deg, params_.sample_period_s);
}

ActuatorSegment RampActuator::segment(const ActuatorState& x0, double setpoint_deg, double h_s) const {
  return ActuatorSegment(x0, setpoint_deg, params_.pole_per_s, params_.rate_max_deg_per_s, h_s);
}

}  // namespace stc::sim
