// The open-loop and integral controllers behind the loop's Controller seam (controller/control/controller.hpp): the
// ramp program played tick by tick and clipped to the actuator's range, and the integral loop on x_Meas, which starts
// bumplessly from the program's command at start_s.
#include "controller/control/controller.hpp"

#include <cmath>

#include "core/error.hpp"

namespace stc::control {

std::uint64_t tick_of(double t_s, double period_s) noexcept {
  const double k = std::ceil(t_s / period_s - 1e-9);
  return k <= 0.0 ? 0u : static_cast<std::uint64_t>(k);
}

OpenLoopController::OpenLoopController(const OpenLoopConfig& config, std::unique_ptr<LeEstimator> estimator)
    : cfg_(config), estimator_(std::move(estimator)) {
  require_param(std::isfinite(cfg_.sample_period_s) && cfg_.sample_period_s > 0.0, "sample_period_s",
                cfg_.sample_period_s, "a positive period");
  require_param(cfg_.phi_min_deg < cfg_.phi_max_deg, "phi_max_deg", cfg_.phi_max_deg, "phi_max_deg > phi_min_deg");
  require_param(cfg_.safe_angle_deg >= cfg_.phi_min_deg && cfg_.safe_angle_deg <= cfg_.phi_max_deg,
                "safe_angle_deg", cfg_.safe_angle_deg, "an angle inside the actuator's range");
  if (cfg_.program.empty()) throw InputError("ramp_program", "is empty; expected at least one (time, deg) point");
  for (std::size_t i = 0; i < cfg_.program.size(); ++i) {
    const auto& [t, deg] = cfg_.program[i];
    if (!std::isfinite(t) || (i == 0 && t != 0.0) || (i > 0 && !(t > cfg_.program[i - 1].first)))
      throw InputError("ramp_program", "times must start at 0 and increase");
    require_param(std::isfinite(deg), "ramp_program", deg, "a finite angle, deg");
    start_tick_.push_back(tick_of(t, cfg_.sample_period_s));
  }
  reset();
}

void OpenLoopController::reset() noexcept {
  k_ = 0;
  seg_ = 0;
  est_ = Estimates{};
  if (estimator_) estimator_->reset();
}

Command OpenLoopController::step(const Sample& s, double /*x_des_in*/) noexcept {
  while (seg_ + 1 < start_tick_.size() && start_tick_[seg_ + 1] <= k_) ++seg_;
  ++k_;
  Command c;
  c.phi_cmd_deg = cfg_.program[seg_].second;
  if (c.phi_cmd_deg < cfg_.phi_min_deg) {
    c.phi_cmd_deg = cfg_.phi_min_deg;
    c.flags |= kCmdClipped;
  } else if (c.phi_cmd_deg > cfg_.phi_max_deg) {
    c.phi_cmd_deg = cfg_.phi_max_deg;
    c.flags |= kCmdClipped;
  }
  if (estimator_) {
    est_.x_meas_in = estimator_->update(s);
    est_.le_flags = estimator_->flags();
    if (est_.le_flags & kLeHeld) c.flags |= kCmdEstimateHeld;
  }
  return c;
}

Command OpenLoopController::safe_command() const noexcept {
  Command c;
  c.phi_cmd_deg = cfg_.safe_angle_deg;
  c.flags = kCmdSafe;
  return c;
}

IntegralController::IntegralController(const OpenLoopConfig& program, const IntegralConfig& integral,
                                       std::unique_ptr<LeEstimator> estimator)
    : open_(program), cfg_(integral), period_s_(program.sample_period_s),
      start_tick_(tick_of(integral.start_s, program.sample_period_s)), estimator_(std::move(estimator)) {
  if (!estimator_) throw InputError("measurement", "the integral controller needs a leading-edge estimator");
  require_param(std::isfinite(cfg_.ki_deg_per_in_s) && cfg_.ki_deg_per_in_s >= 0.0 && cfg_.ki_deg_per_in_s <= 100.0,
                "ki_deg_per_in_s", cfg_.ki_deg_per_in_s, "0 <= ki_deg_per_in_s <= 100");
  require_param(cfg_.phi_min_deg >= program.phi_min_deg && cfg_.phi_min_deg < cfg_.phi_max_deg &&
                    cfg_.phi_max_deg <= program.phi_max_deg,
                "phi_max_deg", cfg_.phi_max_deg, "phi_min_deg < phi_max_deg inside the actuator's range");
  require_param(std::isfinite(cfg_.start_s) && cfg_.start_s >= 0.0, "start_s", cfg_.start_s, "start_s >= 0");
  reset();
}

void IntegralController::reset() noexcept {
  open_.reset();
  estimator_->reset();
  k_ = 0;
  phi_deg_ = 0.0;
  est_ = Estimates{};
}

Command IntegralController::step(const Sample& s, double x_des_in) noexcept {
  Command c = open_.step(s, x_des_in);
  est_.x_meas_in = estimator_->update(s);
  est_.le_flags = estimator_->flags();
  if (est_.le_flags & kLeHeld) c.flags |= kCmdEstimateHeld;
  if (k_ < start_tick_) {
    phi_deg_ = c.phi_cmd_deg;  // bumpless: the integrator starts from the program's command
  } else if (std::isfinite(x_des_in) && std::isfinite(est_.x_meas_in)) {
    phi_deg_ += cfg_.ki_deg_per_in_s * period_s_ * (est_.x_meas_in - x_des_in);
    if (phi_deg_ < cfg_.phi_min_deg) phi_deg_ = cfg_.phi_min_deg;
    if (phi_deg_ > cfg_.phi_max_deg) phi_deg_ = cfg_.phi_max_deg;
    c.phi_cmd_deg = phi_deg_;
    c.flags &= ~static_cast<std::uint32_t>(kCmdClipped);
    if (phi_deg_ == cfg_.phi_min_deg || phi_deg_ == cfg_.phi_max_deg) c.flags |= kCmdClipped;
  } else {
    c.phi_cmd_deg = phi_deg_;
  }
  ++k_;
  return c;
}

}  // namespace stc::control
