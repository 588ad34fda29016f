#pragma once
// The seam between the fixed-rate loop (hal/run_loop.hpp) and the control stack (docs/design.md, "Key interfaces").
// The loop hands the controller one Sample per tick and the desired leading-edge position; the controller
// returns one Command. step() is noexcept and allocation-free after construction (the loop's real-time
// path); a controller that cannot go on says so through Command::request_safe and the loop retracts the ramp.
//
// Three controllers sit behind it: OpenLoopController plays the scenario's ramp program, optionally running one
// of the Ch IV leading-edge estimators so that the run log carries x_Meas beside the truth; IntegralController
// is a plain integral loop on x_Meas; and the Ch VI control stack (measure → observe → deadbeat + integral →
// inversion) is StackController, controller/stack/stack_controller.hpp.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controller/measure/le_estimator.hpp"
#include "controller/measure/sample.hpp"

namespace stc::control {

/// Bits of Command::flags (logged as control/flags).
enum CommandFlag : std::uint32_t {
  kCmdOk = 0,
  kCmdClipped = 1u << 0,      ///< the command was limited to the controller's range
  kCmdSafe = 1u << 1,         ///< this is the safe command (ramp retracted)
  kCmdEstimateHeld = 1u << 2, ///< the LE estimate was held (the estimator found no edge this sample)
};

struct Command {
  double phi_cmd_deg = 0.0;    ///< the ramp command, deg
  std::uint32_t flags = kCmdOk;
  bool request_safe = false;   ///< the controller asks the loop for the safe state (e.g. it detected unstart)
};

/// What the controller estimated at the last step (NaN when it does not estimate that quantity).
struct Estimates {
  double x_meas_in = std::numeric_limits<double>::quiet_NaN();  ///< the measured leading edge (Ch IV)
  std::uint32_t le_flags = 0;                                     ///< LeEstimator::flags() of that estimate
  std::uint32_t stack_flags = 0;  ///< the control stack's StackFlag bits (StackController only; 0 otherwise)
  double residual_x_in = std::numeric_limits<double>::quiet_NaN();     ///< x_Meas − the observer's (stack)
  double residual_phi_deg = std::numeric_limits<double>::quiet_NaN();  ///< φ_meas − the ramp observer's (stack)
  double u_i = std::numeric_limits<double>::quiet_NaN();               ///< the integral state, u_NL units (stack)
  double x_ref_in = std::numeric_limits<double>::quiet_NaN();  ///< the reference the stack tracked (x_Des or governed)
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string_view name() const noexcept = 0;
  /// Back to the state right after construction (the next step is tick 0).
  virtual void reset() noexcept = 0;
  /// One tick. Deterministic: the same Samples and set points give bit-identical Commands.
  virtual Command step(const Sample& s, double x_des_in) noexcept = 0;
  /// The command of the safe state: the ramp retracted (docs/design.md, "a safe state (ramp retracted)").
  virtual Command safe_command() const noexcept = 0;
  virtual const Estimates& estimates() const noexcept = 0;
};

/// A step program: the command is `points[i].second` from `points[i].first` seconds (t = 0 at the first tick)
/// until the next point; times strictly increasing, the first at 0.
using RampProgram = std::vector<std::pair<double, double>>;

struct OpenLoopConfig {
  RampProgram program;          ///< (time s, deg); validated by the constructor
  double sample_period_s = 1e-3;
  double safe_angle_deg = 0.0;  ///< the ramp flat (retracted)
  double phi_min_deg = 0.0;     ///< commands are clipped to [phi_min, phi_max] (the actuator's travel)
  double phi_max_deg = 25.0;
};

/// Plays the program by tick count (tick k is t = k·T, so no floating-point time accumulates); the program's
/// times are turned into tick indices once, at construction (round to nearest). With an estimator it also
/// measures the LE every tick (for the log; the command does not depend on it).
class OpenLoopController final : public Controller {
 public:
  /// Throws InputError for an empty or unordered program, a non-positive period or a safe angle outside the
  /// range. `estimator` may be null.
  OpenLoopController(const OpenLoopConfig& config, std::unique_ptr<LeEstimator> estimator = nullptr);
  std::string_view name() const noexcept override { return "open_loop"; }
  void reset() noexcept override;
  Command step(const Sample& s, double x_des_in) noexcept override;
  Command safe_command() const noexcept override;
  const Estimates& estimates() const noexcept override { return est_; }
  std::uint64_t ticks() const noexcept { return k_; }

 private:
  OpenLoopConfig cfg_;
  std::vector<std::uint64_t> start_tick_;  // per program point
  std::unique_ptr<LeEstimator> estimator_;
  std::uint64_t k_ = 0;
  std::size_t seg_ = 0;
  Estimates est_{};
};

struct IntegralConfig {
  double ki_deg_per_in_s = 1.5;  ///< dφ/dt = ki · (x_Meas − x_Des): raising the ramp moves the LE upstream
  double phi_min_deg = 9.0;      ///< command limits (Ch VI surrogate: 9–21 deg); the integrator stops there
  double phi_max_deg = 21.0;
  double start_s = 0.0;          ///< before this the open-loop program plays (tare, deployment)
};

/// The `integral` controller mode, a closed loop without the control stack: a pure integral on the measured LE,
///   φ(k) = clip(φ(k−1) + ki·T·(x_Meas(k) − x_Des(k)), φ_min, φ_max),
/// engaged at `start_s` from the command the program gave then (bumpless), with the integrator clamped at
/// the limits (no wind-up). It needs an estimator. Dissertation K_I values act on the inverse-map input,
/// not on degrees: the scenario library scales them (see scenarios/library/6.1.yaml).
class IntegralController final : public Controller {
 public:
  IntegralController(const OpenLoopConfig& program, const IntegralConfig& integral,
                     std::unique_ptr<LeEstimator> estimator);
  std::string_view name() const noexcept override { return "integral"; }
  void reset() noexcept override;
  Command step(const Sample& s, double x_des_in) noexcept override;
  Command safe_command() const noexcept override { return open_.safe_command(); }
  const Estimates& estimates() const noexcept override { return est_; }

 private:
  OpenLoopController open_;
  IntegralConfig cfg_;
  double period_s_;
  std::uint64_t start_tick_;
  std::unique_ptr<LeEstimator> estimator_;
  std::uint64_t k_ = 0;
  double phi_deg_ = 0.0;
  Estimates est_{};
};

/// The first tick at or after `t_s` on a grid of `period_s` (round to nearest, within 1e-9 of a period).
std::uint64_t tick_of(double t_s, double period_s) noexcept;

}  // namespace stc::control
