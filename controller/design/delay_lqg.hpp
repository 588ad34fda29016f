#pragma once
// The loop model and the gains of the delay-compensated controllers that go beyond the rig
// (docs/results/beyond-the-rig.md). Why a new model and not Ch VI's: the rig's deadbeat loop closed a gain of the
// wrong sign through 45 samples of delay without prediction (docs/reference.md, Control, the caution). Here
//   - the loop is written in u_NL units (inches of steady-state LE): the command v is turned into an angle by
//     the inverse of the Hammerstein static map, so the model's static gain is +1 whatever the sign and size of
//     dx/dφ = P'(φ) (the local gain, negative on this plant: raising the ramp moves the LE upstream);
//   - the whole delay is in the model, as shift registers (predictor feedback on the delay-augmented model:
//     the gains on the registers are the prediction);
//   - the throat forcing, which perturbs the same throat the ramp sets, is an input disturbance w at the LE
//     lag's input, an AR(1) of the forcing's correlation time. The LQR cancels its estimate.
//
// The augmented state, in this order:
//   ξ = [x (the LE lag's state = x_LE, in) | servo states (2, companion form of Eq 3.2 on u_NL) |
//        delay registers r_1 … r_d (r_1 = v(k − d), the servo's input) | w | w_s]
//   x(k+1) = a x + (1 − a)(s + w + w_s),  s = C_s x_s (the servo's output, u_NL units),  a = exp(−T/τ_LE)
//   w(k+1) = ρ w + ε,  ρ = exp(−T/τ_w): the throat forcing
//   w_s(k+1) = ρ_s w_s + ε_s,  ρ_s = exp(−T/τ_s), τ_s ≫ τ_LE: slow disturbances (the hole, P0, a map error),
//     which the LQR cancels as soon as the filter sees them instead of waiting for the integral
// with outputs y = [x_LE; s]: the measured LE and the measured angle through the static map. A command v(k)
// reaches the servo's input at k + d, its output at k + d + 1 and the LE at k + d + 2, which is what the plant
// does (18-sample transport delay of Eq 3.1, φ moves 19 samples after the command, x_LE 20).
#include <Eigen/Dense>
#include <vector>

namespace stc::control {

struct LoopModel {
  int delay_samples = 18;                          ///< the command's transport delay d (Eq 3.1: 18 ms at 1 kHz)
  std::vector<double> servo_a = {1.6958, -0.7189};  ///< Eq 3.2's ARX on the angle (unit DC gain), applied in u_NL
  std::vector<double> servo_b = {0.012204, 0.0109};
  double le_tau_s = 0.058;                         ///< the LE's first-order lag (identified on the plant)
  double dist_tau_s = 0.01;                        ///< the throat forcing's correlation time (noise.throat_tau_s)
  double slow_tau_s = 1.0;                         ///< the slow disturbance's correlation time
  double sample_period_s = 1e-3;
};

struct AugmentedModel {
  Eigen::MatrixXd a;     ///< n × n
  Eigen::VectorXd b;     ///< the command's input column
  Eigen::MatrixXd c;     ///< 2 × n: y1 = x_LE, y2 = the servo's output s
  Eigen::VectorXd steady;  ///< ξ for a constant unit command with w = 0 (unit DC gain: x = s = 1)
  double a_le = 0, rho_w = 0, rho_s = 0;
  int n() const { return static_cast<int>(a.rows()); }
  static constexpr int kLe = 0, kServo = 1;  ///< indices: x, first servo state
  int k_w() const { return n() - 2; }         ///< the throat forcing
  int k_ws() const { return n() - 1; }        ///< the slow disturbance
  int n_servo() const { return n() - 3; }     ///< servo states and delay registers
};

/// Throws InputError for a bad delay, time constants, or a servo model that is not second order with unit DC gain
/// to 1 %.
AugmentedModel augment(const LoopModel& m);

/// The LQR's weights: Σ q_x (x − x_Des)² + q_i q² + r (v − v_ss)², q the integral of x_Des − x_Meas (per sample).
struct LqrWeights {
  double q_x = 1.0;
  double q_i = 1e-4;
  double r = 0.1;
};

/// v = v_ss − k (ξ − ξ_ss) + u_I,  u_I(k+1) = u_I(k) + k_i (x_Des − x_Meas).
struct StateFeedback {
  Eigen::RowVectorXd k;  ///< on ξ (the entry on w is the disturbance feed-forward)
  double k_i = 0;        ///< on the error's running sum (positive: a LE short of x_Des raises v)
  double spectral_radius = 0;  ///< of the closed loop [ξ; q] with exact states (< 1)
};

/// Discrete LQR with integral action on the delay-augmented model. Throws InputError for negative weights or a
/// Riccati equation without a stabilising solution.
StateFeedback design_lqr(const AugmentedModel& m, const LqrWeights& w);

/// The noise statistics the Kalman filter is tuned from (docs/results/beyond-the-rig.md, "How they were tuned":
/// measured on the plant with the measurement method in use, validation/beyond/make_controllers.py).
struct NoiseModel {
  double meas_sigma_in = 0.34;   ///< x_Meas − x_LE, rms (rise_50 on the plant's transducers)
  double phi_sigma_u = 0.02;     ///< the measured angle through the static map, u_NL units rms
  double dist_sigma_u = 0.5;     ///< w's stationary rms, u_NL units (sized to the LE's open-loop wander)
  double slow_sigma_u = 0.3;     ///< w_s's stationary rms, u_NL units (the size of a hole or P0 change)
  double servo_sigma_u = 0.01;   ///< process noise on the servo's states: room for a wrong delay or servo model
  double le_sigma_in = 0.005;    ///< process noise on the LE state itself
};

/// The steady-state Kalman filter of the loop model: its gain and the covariances it was designed with.
struct KalmanFilter {
  Eigen::MatrixXd m;        ///< the measurement-update gain (n × 2): ξ̂(k|k) = ξ̂(k|k−1) + M (y − C ξ̂(k|k−1))
  Eigen::MatrixXd p_prior;  ///< the one-step prediction's error covariance, cov(ξ(k+1) − ξ̂(k+1|k)) (n × n)
  Eigen::MatrixXd w;        ///< the process noise covariance (n × n)
  Eigen::Matrix2d v;        ///< the measurement noise covariance (x_Meas, the angle in u_NL units)
};

/// Throws InputError for non-positive variances or an undetectable model.
KalmanFilter kalman_filter(const AugmentedModel& m, const NoiseModel& noise);
inline Eigen::MatrixXd kalman_filter_gain(const AugmentedModel& m, const NoiseModel& noise) {
  return kalman_filter(m, noise).m;
}

/// The plain observer of the `lqr` variant: only the LE state is corrected, by x_Meas, with the error's pole at
/// `pole` (0 ≤ pole < a_le); the servo and the delay registers are the model's prediction from the commands.
Eigen::MatrixXd le_observer_gain(const AugmentedModel& m, double pole);

/// The loop closed by `fb` through an estimator gain `m_gain` on the design model around the plant `plant`, whose
/// static gain is `gain` × the model's: X(k+1) = T X(k) + E [ε; η] with X = [ξ_p; ξ̂(k|k−1); u_I], ε the plant's
/// process noise (n_p) and η the measurement noise (2). `with_disturbances` false drops the disturbances' own poles
/// (the plant's exogenous inputs, and the model's where the estimator never updates them), as the stability check
/// wants; the prediction of the loop's variance keeps them. Both models must have the same servo.
struct ClosedLoop {
  Eigen::MatrixXd t, e;
};
ClosedLoop close_loop(const AugmentedModel& model, const StateFeedback& fb, const Eigen::MatrixXd& m_gain,
                      const AugmentedModel& plant, double gain, bool with_disturbances);

/// The spectral radius of the loop closed by `fb` through an estimator gain `m_gain` on the design model, with
/// the true plant `plant` (a model of other delay, gain and time constant: the robustness check). `gain` scales
/// the plant's static gain against the model's. Both models must have the same servo.
double closed_loop_radius(const AugmentedModel& model, const StateFeedback& fb, const Eigen::MatrixXd& m_gain,
                          const AugmentedModel& plant, double gain);

}  // namespace stc::control
