// The delayed ramp actuator (sim/actuator/delayed_ramp_actuator.hpp holds the window): a pushed command builds the
// segment of the interval d samples on from its predecessor's end state, and a time maps to its interval closed on the
// right (within 1e-9 of a period), so a plant run ahead of its commands gives the same bits.
#include "sim/actuator/delayed_ramp_actuator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace stc::sim {

DelayedRampActuator::DelayedRampActuator(const RampActuatorParams& params)
    : model_(params),
      delay_(model_.delay_samples()),
      ring_(delay_ + 2, model_.segment(model_.rest_state(0.0), model_.setpoint_deg(0.0))) {}

void DelayedRampActuator::reset(double t_s, double command_deg) {
  if (!std::isfinite(t_s)) throw InputError("t_s", "the reset time must be finite");
  if (!std::isfinite(command_deg)) throw InputError("command_deg", "the held command must be finite");
  // The history full of the held command: every interval of the window at rest under it.
  const ActuatorSegment rest = model_.segment(model_.rest_state(command_deg), model_.setpoint_deg(command_deg));
  for (auto& seg : ring_) seg = rest;
  t0_s_ = t_s;
  k_ = -1;
  pushed_ = 0;
}

std::size_t DelayedRampActuator::slot(std::int64_t j) const {
  const auto n = static_cast<std::int64_t>(ring_.size());
  return static_cast<std::size_t>(((j + 1) % n + n) % n);
}

void DelayedRampActuator::begin_sample(double command_deg) {
  push_command(command_deg);
  next_interval();
}

void DelayedRampActuator::push_command(double command_deg) {
  if (!std::isfinite(command_deg))
    throw InputError("phi_cmd_deg", std::to_string(command_deg) + " is not a finite ramp command");
  if (pushed_ > k_ + 1) throw std::logic_error("DelayedRampActuator::push_command: more than one ahead of the intervals");
  const std::int64_t j = pushed_ + static_cast<std::int64_t>(delay_);  // the interval this command acts on
  const ActuatorState x = segment_of(j - 1).end_state();
  // Interval j takes the ring slot of interval j − d − 2, which the window has left.
  ring_[slot(j)] = model_.segment(x, model_.setpoint_deg(command_deg));
  ++pushed_;
}

void DelayedRampActuator::next_interval() {
  if (k_ + 1 > pushed_ - 1 + static_cast<std::int64_t>(delay_))
    throw std::logic_error("DelayedRampActuator::next_interval: its command has not been pushed");
  ++k_;
}

std::int64_t DelayedRampActuator::locate(double t_s, double* tau_s) const {
  const double period = model_.params().sample_period_s;
  const double t_begin = interval_begin_s(), t_end = known_until_s();
  if (!(t_s >= t_begin - 1e-9 * period && t_s <= t_end + 1e-9 * period))
    throw std::out_of_range("DelayedRampActuator: time outside the known window [t_k, t_{k+d+1}]");
  // Intervals closed on the right, (t_j, t_{j+1}], and a boundary within 1e-9 of a period belongs to the
  // earlier one: φ(t_{k+1}) is interval k's end, never interval k + 1's start, whether or not k + 1 is built
  // yet (the same bits either way: a plant running ahead of its commands gives the same run).
  std::int64_t j = k_ + static_cast<std::int64_t>(std::ceil((t_s - t_begin) / period - 1e-9)) - 1;
  if (j < k_) j = k_;
  const auto last = pushed_ - 1 + static_cast<std::int64_t>(delay_);
  if (j > last) j = last;
  *tau_s = t_s - instant_s(j);
  return j;
}

double DelayedRampActuator::phi_deg(double t_s) const {
  double tau = 0.0;
  const std::int64_t j = locate(t_s, &tau);
  return segment_of(j).phi_deg(tau);
}

double DelayedRampActuator::rate_deg_per_s(double t_s) const {
  double tau = 0.0;
  const std::int64_t j = locate(t_s, &tau);
  return segment_of(j).rate_deg_per_s(tau);
}

ActuatorState DelayedRampActuator::state(double t_s) const {
  double tau = 0.0;
  const std::int64_t j = locate(t_s, &tau);
  return segment_of(j).state(tau);
}

}  // namespace stc::sim
