#include "sim/actuator/delayed_ramp_actuator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace stc::sim {

DelayedRampActuator::DelayedRampActuator(const RampActuatorParams& params)
    : model_(params),
      delay_(model_.delay_samples(), 0.0),
      segment_(model_.segment(model_.rest_state(0.0), model_.setpoint_deg(0.0))) {}

void DelayedRampActuator::reset(double t_s, double command_deg) {
  if (!std::isfinite(t_s)) throw InputError("t_s", "the reset time must be finite");
  if (!std::isfinite(command_deg)) throw InputError("command_deg", "the held command must be finite");
  delay_.reset(command_deg);
  const double v = model_.setpoint_deg(command_deg);
  segment_ = model_.segment(model_.rest_state(command_deg), v);
  t0_s_ = t_s;
  k_ = -1;
}

void DelayedRampActuator::begin_sample(double command_deg) {
  if (!std::isfinite(command_deg))
    throw InputError("phi_cmd_deg", std::to_string(command_deg) + " is not a finite ramp command");
  const ActuatorState x = segment_.end_state();
  delay_.push(command_deg);
  segment_ = model_.segment(x, model_.setpoint_deg(delay_.delayed_deg()));
  ++k_;
}

double DelayedRampActuator::interval_begin_s() const {
  // t_k from the integer k, not by accumulating T: no drift over a long run.
  return t0_s_ + static_cast<double>(k_) * model_.params().sample_period_s;
}

double DelayedRampActuator::local(double t_s) const {
  const double period = model_.params().sample_period_s;
  const double tau = t_s - interval_begin_s();
  if (!(tau >= -1e-9 * period && tau <= period * (1.0 + 1e-9)))
    throw std::out_of_range("DelayedRampActuator: time outside the current sample interval");
  return tau;
}

double DelayedRampActuator::phi_deg(double t_s) const { return segment_.phi_deg(local(t_s)); }
double DelayedRampActuator::rate_deg_per_s(double t_s) const { return segment_.rate_deg_per_s(local(t_s)); }
ActuatorState DelayedRampActuator::state(double t_s) const { return segment_.state(local(t_s)); }

}  // namespace stc::sim
