#pragma once
// The Ch VI control stack behind the loop's Controller seam (controller/control/controller.hpp). Before
// `start_s` it plays the scenario's open-loop program (tare, deployment) and averages the tare over the last
// second of the tare phase; at start_s it hands that tare to the stack and engages it at the current command,
// bumplessly. The stack (its designs: for lqg one LQR and one Kalman filter per schedule point and knot, its
// buffers, the estimator's FFT plans) is built at construction, so a design that fails is an InputError
// there, and the step, at start_s as at any other tick, only switches state: it never allocates.
// An unstart latches the stack's safe angle; the run goes on so that the restart is logged. From `open_s` on
// the loop is open (§6.7's "control off" runs): the command is held at its value then, the stack goes on
// measuring and observing for the log.
#include <cstdint>
#include <limits>
#include <memory>

#include "controller/control/controller.hpp"
#include "controller/measure/tare.hpp"
#include "controller/stack/control_stack.hpp"

namespace stc::control {

class StackController final : public Controller {
 public:
  /// `tare_end_s`: the end of the tare phase (0: none; the ratio methods then cannot be used).
  StackController(const OpenLoopConfig& program, const StackConfig& stack, double start_s, double tare_end_s,
                  double open_s = std::numeric_limits<double>::infinity());
  std::string_view name() const noexcept override { return "stack"; }
  void reset() noexcept override;
  Command step(const Sample& s, double x_des_in) noexcept override;
  Command safe_command() const noexcept override { return open_.safe_command(); }
  const Estimates& estimates() const noexcept override { return est_; }

 private:
  OpenLoopController open_;
  StackConfig cfg_;
  std::uint64_t start_tick_, tare_begin_tick_, tare_end_tick_, open_tick_;
  TareEstimator tare_est_;
  Tare tare_{};
  std::unique_ptr<ControlStack> stack_;  // built at construction, engaged at start_tick_
  bool engaged_ = false;
  std::uint64_t k_ = 0;
  double last_cmd_deg_ = 0.0;
  StackOutput last_{};
  Estimates est_{};
};

}  // namespace stc::control
