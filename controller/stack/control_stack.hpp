#pragma once
// The per-sample control stack of Ch VI (Fig 6.1), one class:
//   the measurement (a Ch IV method on the 14 pressures) → x_Meas
//   the two deadbeat observers of Eq 6.31: the shock train driven by P[φ_meas] (the static map of the
//     measured angle), the ramp driven by the command delayed d samples and corrected by φ_meas
//   the integral loop u_I(k) = u_I(k−1) + K_I (x_Des − x_Meas), in u_NL units (inches of steady-state LE)
//   the deadbeat feedback −K_DB x̂ (variant `literal` only)
//   the inverse static map φ = P⁻¹(u), the command limits and rate limit with anti-windup (u_I is held inside
//     the range the limits can reach), commands issued in sets of N samples (Table 6.6)
//   unstart protection: the safe angle, latched until reset.
//
// Variants (docs/reference.md, Control, the caution): `rig` — the integral loop alone, the observers running and
// logged: what reproduces the rig's Tables 6.1 and 6.3 (the published deadbeat term cannot have acted: its
// loop gain closed through z⁻⁴⁵ without prediction is unstable, and Eq 6.13 feeds the ARX with the wrong sign
// of dP/dφ); `literal` — Fig 6.1 as written, u = u_I − K_DB x̂ on absolute states, documented as unstable.
// Beyond the rig (scheduled_feedback.hpp): `lqr` — delay-compensated LQR with integral action through the
// local gain of the scheduled static map, the LE corrected by a fixed-pole observer; `lqg` — the same LQR on a
// Kalman filter with the input disturbance state. In both the Ch VI observers still run and are logged.
//
// step() allocates nothing and throws nothing; the same inputs give bit-identical outputs.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "controller/measure/le_estimator.hpp"
#include "controller/measure/tare.hpp"
#include "controller/stack/scheduled_feedback.hpp"
#include "controller/stack/unstart_detector.hpp"
#include "controller/sysid/polynomial.hpp"

namespace stc::control {

enum class StackVariant { rig, literal, lqr, lqg };

const char* variant_name(StackVariant v) noexcept;

struct StackConfig {
  StackVariant variant = StackVariant::rig;
  std::string estimator = "rise_50";   ///< a make_estimator name (x_Meas is the 50 % rise, §4.3)
  MeasureConfig measure;
  /// The Hammerstein static map φ → u_NL and its separately regressed inverse: the dissertation's combined
  /// control nonlinearity Eq 5.19 and its inverse Eq 5.23 (ascending coefficients).
  StaticPolynomial forward{{-58.0210, 14.9685, -0.8990, 0.0152}};
  StaticPolynomial inverse{{20.6700, -0.3667, 0.0150, -0.0010}};
  /// The shock train's ARX on u_NL (Eq 5.26) and the ramp's (Eq 3.2), y(k) = Σ a_i y(k−i) + Σ b_j u(k−j).
  std::vector<double> shock_a = {0.6725, 0.3018}, shock_b = {0.2623, -0.2361};
  std::vector<double> ramp_a = {1.6958, -0.7189}, ramp_b = {0.012204, 0.0109};
  double ki = 0.0075;                  ///< per sample (Table 6.1)
  int delay_samples = 45;              ///< command → ramp model input, whole loop (docs/reference.md); ≥ 1 used
  int samples_per_set = 1;             ///< commands issued every N samples (Table 6.6: 20, 30, 40, 60)
  double phi_min_deg = 9.0, phi_max_deg = 21.0;
  double rate_max_deg_s = 0.0;         ///< 0: no rate limit
  double safe_deg = 0.0;               ///< the ramp retracted
  UnstartConfig unstart;
  /// Variants lqr and lqg: the loop model, weights, noise and schedule (feedback.kalman follows the variant).
  /// feedback.error.gain_scale also scales the rig variant's maps (the campaigns' static-gain error).
  FeedbackConfig feedback;
};

/// Bits of StackOutput::flags.
enum StackFlag : std::uint32_t {
  kStackClipped = 1u << 0,       ///< the command hit φ_min/φ_max
  kStackRateLimited = 1u << 1,
  kStackUnstart = 1u << 2,       ///< unstart latched: the safe angle is commanded
  kStackHeld = 1u << 3,          ///< between set boundaries: the command is the set's
  kStackWindup = 1u << 4,        ///< u_I was held at the reachable range
  kStackMeasureFlags = 1u << 5,  ///< the estimator raised a flag (a failed station, an edge rule)
  kStackGoverned = 1u << 6,      ///< the constraint layer held the reference away from x_Des (lqg, governor)
};

struct StackOutput {
  double phi_cmd_deg = 0;
  double x_meas_in = 0;
  double u_i = 0, u_db = 0;                   ///< integral and deadbeat parts of u (u_NL units)
  double x_ref_in = 0;                        ///< the reference the loop tracked: x_Des, or the governor's
  std::array<double, 2> xs_hat{}, xr_hat{};   ///< the observers' states
  double residual_x_in = 0, residual_phi_deg = 0;  ///< measurement − observer output
  std::uint32_t flags = 0;     ///< StackFlag bits
  std::uint32_t le_flags = 0;  ///< the estimator's own LeFlag bits for x_meas_in
};

class ControlStack {
 public:
  /// `tare` is needed by the ratio methods and the unstart detector's pressure test (may be null). Throws
  /// InputError for bad parameters; computes K_DB, L_s, L_r from the models (stc_design).
  ControlStack(const StackConfig& config, const Tare* tare);

  /// Engages the loop at the current command (bumpless): u_I = P[φ_cmd], the observers at the steady state
  /// of that input, the delay line filled with φ_cmd.
  void engage(double phi_cmd_deg) noexcept;
  StackOutput step(const Sample& s, double x_des_in) noexcept;
  void reset_unstart() noexcept { unstart_.reset(); }
  /// The tare from now on: the ratio methods' denominators and the unstart detector's station-1 test. For a
  /// stack built before its tare was measured (StackController); allocation-free.
  void set_tare(const Tare& tare) noexcept;

  const Eigen::RowVector4d& k_db() const { return k_db_; }
  const Eigen::Vector2d& l_s() const { return l_s_; }
  const Eigen::Vector2d& l_r() const { return l_r_; }
  const StackConfig& config() const { return cfg_; }

 private:
  EdgeInfo edge_info() const noexcept;  // what this sample's edge value of x_Meas says about the LE
  // lqr, lqg: engages the scheduled feedback at its first sample, updates it, fills its part of `out`; → φ wanted.
  double feedback_step(const Sample& s, double x_meas, double x_des_in, StackOutput& out) noexcept;
  StackConfig cfg_;
  std::unique_ptr<LeEstimator> estimator_;
  std::unique_ptr<ScheduledFeedback> feedback_;  // variants lqr, lqg
  BelievedMap forward_;                          // the rig variant's maps with the model's gain error
  double inverse(double u) const noexcept;
  UnstartDetector unstart_;
  Eigen::Matrix2d as_, ar_;
  Eigen::Vector2d bs_, br_;
  Eigen::RowVector2d cs_, cr_;
  Eigen::RowVector4d k_db_;
  Eigen::Vector2d l_s_, l_r_;
  double u_lo_ = 0, u_hi_ = 0;     // the u_I range the command limits can reach
  // State.
  Eigen::Vector2d xs_, xr_;
  double u_i_ = 0, phi_cmd_ = 0;
  std::vector<double> delay_;      // the command's delay line (sized once)
  std::size_t delay_head_ = 0;
  std::uint64_t k_ = 0;
  bool feedback_engaged_ = false;
};

}  // namespace stc::control
