#pragma once
// The delay-compensated, gain-consistent controllers beyond the rig (docs/results/beyond-the-rig.md), variants `lqr`
// and `lqg` of the control stack:
//   - the loop in u_NL units: v (inches of steady-state LE) → φ_cmd = P⁻¹(v) by safeguarded Newton on the static
//     map P, whose derivative P'(φ) (the local gain, sign included) is what makes the command consistent with the
//     plant; the map's monotone branch is the command range (anti-windup: the model is driven by the command
//     actually issued, and the integral is frozen while the limit holds it back);
//   - the delay-augmented model of controller/design/delay_lqg.hpp, state feedback by discrete LQR with integral
//     action (the gains on the delay registers are the predictor);
//   - the state: `lqr` predicts the servo and the registers from the commands and corrects only the LE, with a
//     fixed observer pole; `lqg` runs the steady-state Kalman filter of the same model with the input disturbance
//     state, tuned from the measured noise of x_Meas and of the angle, and feeds the disturbance estimate forward;
//   - the constraint layer (lqg, `governor`): the reference the loop tracks is x_Des moved no faster than keeps the
//     predicted LE downstream of governor.x_min_in with the stated probability (controller/design/
//     reference_governor.hpp); the integral tracks that reference, so holding a safe point does not wind it up;
//   - scheduling: one design per (P0, LE position) point, identified on the plant; the maps, limits and gains are
//     interpolated (linearly in the filtered P0 reading, and in the filtered LE estimate) every sample. The states
//     are shared by every design and the integral accumulates k_i·e rather than e, so a change of design never
//     steps the command (bumpless).
//
// update() and commit() allocate nothing and throw nothing.
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "controller/design/delay_lqg.hpp"
#include "controller/design/reference_governor.hpp"
#include "controller/sysid/polynomial.hpp"

namespace stc::control {

/// One operating point of the schedule: the plant's static map and its τ_LE at P0.
struct SchedulePoint {
  double p0_psia = 22.85;
  StaticPolynomial forward{{0.0, 1.0}};  ///< φ → u_NL (the steady LE, in), monotone on [phi_min, phi_max]
  double phi_min_deg = 12.0, phi_max_deg = 20.0;
  std::vector<double> le_x_in = {10.0};     ///< LE positions of the τ knots (ascending)
  std::vector<double> le_tau_s = {0.058};   ///< the LE lag at each knot
  double dist_sigma_u = 0.5;                ///< the input disturbance's rms at this P0 (u_NL units)
};

/// Throws InputError (param static_map, phi_max_deg, le_x_in, le_tau_s) for a point the controller cannot use:
/// limits out of order, knots not ascending, or a map that is not strictly monotone on the branch.
void check_point(const SchedulePoint& p);

/// What the campaigns disperse: the model's errors against the plant.
struct ModelError {
  double gain_scale = 1.0;      ///< the model's static gain / the plant's (about the middle of the branch)
  double tau_scale = 1.0;       ///< the model's τ_LE / the identified
  int delay_offset_samples = 0; ///< added to the model's delay
};

struct FeedbackConfig {
  bool kalman = true;                 ///< lqg (true) or lqr (false)
  LoopModel model;                    ///< delay, servo, forcing τ, sample period (le_tau_s: from the schedule)
  LqrWeights weights;
  NoiseModel noise;                   ///< lqg; noise.dist_sigma_u is taken from each schedule point
  double observer_pole = 0.95;        ///< lqr: the LE observer's error pole
  double windup_in = 0.0;             ///< the integral freezes while a limit holds v back by more (u_NL units)
  double schedule_tau_s = 0.1;        ///< low-pass of the P0 reading and of the LE estimate that schedule
  std::vector<SchedulePoint> schedule;  ///< ascending p0_psia, at least one
  ModelError error;
  GovernorConfig governor;            ///< the constraint layer (lqg only)
};

/// The static map of a schedule point, as the controller believes it: `gain_scale` about the branch's middle.
struct BelievedMap {
  const StaticPolynomial* p = nullptr;
  double phi_c = 0, u_c = 0, gain = 1;
  // gain 1 is the map itself, bit for bit (the rig variant's runs must not move when nothing is scaled).
  double operator()(double phi) const { return gain == 1.0 ? (*p)(phi) : u_c + gain * ((*p)(phi) - u_c); }
  double derivative(double phi) const { return gain == 1.0 ? p->derivative(phi) : gain * p->derivative(phi); }
  /// The believed map's u for the true map's u (the inverse of the scaling).
  double unscale(double u) const { return gain == 1.0 ? u : u_c + (u - u_c) / gain; }
  /// `map` with its gain scaled by `gain` about the middle of [phi_min, phi_max].
  static BelievedMap about_middle(const StaticPolynomial& map, double phi_min_deg, double phi_max_deg, double gain) {
    BelievedMap m;
    m.p = &map;
    m.phi_c = 0.5 * (phi_min_deg + phi_max_deg);
    m.u_c = map(m.phi_c);
    m.gain = gain;
    return m;
  }
};

/// What an edge value of x_Meas says about the LE: downstream of the last active station (side +1, the method
/// found no crossing) or upstream of the first (side −1); side 0: nothing.
struct EdgeInfo {
  int side = 0;
  double bound_in = 0;
};

class ScheduledFeedback {
 public:
  /// Designs every point (LQR, Kalman or observer gains). Throws InputError for a bad schedule or model.
  explicit ScheduledFeedback(const FeedbackConfig& c);
  ScheduledFeedback(const ScheduledFeedback&) = delete;  // maps_ point into cfg_
  ScheduledFeedback& operator=(const ScheduledFeedback&) = delete;

  /// Engages at the command φ_cmd (bumpless: the first update returns φ_cmd when x_Des = x_Meas there).
  void engage(double phi_cmd_deg, double x_meas_in, double p0_psia) noexcept;
  /// One sample: the measurement update and the wanted command (deg), inside the scheduled limits.
  /// `x_valid` false (an edge rule or a held estimate) skips the LE's measurement update, except that an edge
  /// value the estimate contradicts (`edge`: the LE beyond the last station while the estimate is upstream of it,
  /// or the reverse at the first) updates the LE toward that station, as a measurement at it: a censored reading
  /// that the filter would otherwise ignore, and with it the LE's whole excursion past the station.
  double update(double x_meas_in, bool x_valid, double phi_meas_deg, double p0_psia, double x_des_in,
                EdgeInfo edge = {}) noexcept;
  /// The command actually issued (after the stack's sets, rate limit or unstart): the integral (frozen while a
  /// limit holds the command back) and the model's time update.
  void commit(double phi_issued_deg) noexcept;

  bool engaged() const noexcept { return engaged_; }
  double v() const noexcept { return v_; }            ///< the wanted command, u_NL units
  double u_i() const noexcept { return u_i_; }
  double w_hat() const noexcept { return xi_(xi_.size() - 2) + xi_(xi_.size() - 1); }  ///< both disturbances
  double x_hat_in() const noexcept { return xi_(0); }
  /// The reference the loop tracked at the last update: x_Des, or the constraint layer's nearest safe point.
  double x_ref_in() const noexcept { return r_; }
  /// True when the constraint layer held the reference away from x_Des at the last update.
  bool governed() const noexcept { return governed_; }
  double phi_min_deg() const noexcept { return phi_lo_; }
  double phi_max_deg() const noexcept { return phi_hi_; }
  /// The design of schedule point i at LE knot j (for tests and the design record).
  const StateFeedback& feedback(std::size_t i, std::size_t j) const { return designs_[i][j].fb; }
  const Eigen::MatrixXd& estimator_gain(std::size_t i, std::size_t j) const { return designs_[i][j].m; }
  const GovernorDesign& governor_design(std::size_t i, std::size_t j) const { return designs_[i][j].gov; }
  const AugmentedModel& model(std::size_t i, std::size_t j) const { return designs_[i][j].model; }

 private:
  struct Design {
    AugmentedModel model;
    StateFeedback fb;
    Eigen::MatrixXd m;
    GovernorDesign gov;  // empty without the constraint layer
  };
  void blend(double p0, double x) noexcept;  // the scheduled map, limits and gains
  double govern(double x_des_in) noexcept;   // the constraint layer: the reference for this sample
  double invert(double v) const noexcept;    // P⁻¹ on the blended, believed map, inside the limits
  double map(double phi) const noexcept;

  FeedbackConfig cfg_;
  std::vector<std::vector<Design>> designs_;  // [point][knot]
  std::vector<BelievedMap> maps_;
  // The blend of this sample.
  std::vector<double> p0_knots_, wp_;         // the points' P0 and this sample's weights
  Eigen::RowVectorXd k_;
  Eigen::MatrixXd m_;
  double k_i_ = 0, a_le_ = 0, phi_lo_ = 0, phi_hi_ = 0;
  // The designs the blend uses (at most two points × two knots) and their weights, for the governor's rows.
  static constexpr int kMaxActive = 4;
  const Design* active_[kMaxActive] = {};
  double active_w_[kMaxActive] = {};
  int n_active_ = 0;
  double z_eps_ = 0;                            // the governor's quantile
  bool gov_g_nonnegative_ = true;               // every design's step-response rows ≥ 0
  Eigen::VectorXd z_;                           // [ξ̂; u_I]
  Eigen::VectorXd gov_f_, gov_g_, gov_s_;       // the blended rows: free response, step response, spread
  Eigen::VectorXd gov_a_, gov_b_;               // each row's slack at κ = 0 and its change per unit κ
  // State.
  Eigen::VectorXd xi_, xi_prior_, servo_c_;   // ξ̂(k|k), ξ̂(k|k−1); C_s on the servo states
  Eigen::MatrixXd a_;                         // the model's A (row 0 patched with the blended a_LE)
  Eigen::VectorXd b_, steady_;
  double u_i_ = 0, v_ = 0, e_ = 0, p0_f_ = 0, x_f_ = 0, alpha_ = 0;
  double r_ = 0;  // the reference tracked
  bool engaged_ = false, governed_ = false;
};

}  // namespace stc::control
