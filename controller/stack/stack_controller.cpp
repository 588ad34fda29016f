// StackController (controller/stack/stack_controller.hpp): the open-loop program before start_s, the tare averaged over
// the tare phase's last second (its last half when shorter than 2 s), then the stack, built at construction, given
// that tare and engaged at the last command.
#include "controller/stack/stack_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"

namespace stc::control {

StackController::StackController(const OpenLoopConfig& program, const StackConfig& stack, double start_s,
                                 double tare_end_s, double open_s)
    : open_(program), cfg_(stack), start_tick_(tick_of(start_s, program.sample_period_s)),
      tare_begin_tick_(tick_of(std::max(0.0, tare_end_s - std::min(1.0, 0.5 * tare_end_s)), program.sample_period_s)),
      tare_end_tick_(tick_of(tare_end_s, program.sample_period_s)),
      open_tick_(std::isfinite(open_s) ? tick_of(open_s, program.sample_period_s) : UINT64_MAX),
      tare_est_(stack.measure.screen) {
  require_param(start_s >= tare_end_s, "start_s", start_s, "at or after the end of the tare");
  require_param(!(open_s < start_s), "open_s", open_s, "at or after start_s");
  // Every design and buffer now: bad parameters are refused here, and the engagement tick allocates nothing.
  stack_ = std::make_unique<ControlStack>(cfg_, tare_end_tick_ > 0 ? &tare_ : nullptr);
}

void StackController::reset() noexcept {
  open_.reset();
  tare_est_.reset();
  engaged_ = false;
  k_ = 0;
  last_ = {};
  est_ = {};
}

Command StackController::step(const Sample& s, double x_des_in) noexcept {
  Command c;
  if (k_ >= tare_begin_tick_ && k_ < tare_end_tick_) tare_est_.add(s);
  if (k_ < start_tick_) {
    c = open_.step(s, x_des_in);
  } else {
    if (!engaged_) {  // the engagement tick: the stack as if built now on this tare
      tare_ = tare_est_.result();
      if (tare_end_tick_ > 0) stack_->set_tare(tare_);
      stack_->reset_unstart();
      stack_->engage(last_cmd_deg_);
      engaged_ = true;
    }
    last_ = stack_->step(s, x_des_in);
    c.phi_cmd_deg = k_ >= open_tick_ ? last_cmd_deg_ : last_.phi_cmd_deg;  // open loop: held
    if (last_.flags & kStackClipped) c.flags |= kCmdClipped;
    if (last_.flags & kStackUnstart) c.flags |= kCmdSafe;
    est_.x_meas_in = last_.x_meas_in;
    est_.le_flags = last_.le_flags;
    est_.stack_flags = last_.flags;
    est_.residual_x_in = last_.residual_x_in;
    est_.residual_phi_deg = last_.residual_phi_deg;
    est_.u_i = last_.u_i;
    est_.x_ref_in = last_.x_ref_in;
  }
  last_cmd_deg_ = c.phi_cmd_deg;
  ++k_;
  return c;
}

}  // namespace stc::control
