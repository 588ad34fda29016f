#pragma once
// The constraint layer of the lqg controller (docs/results/beyond-the-rig.md, "Keeping the train in view"): a
// reference governor that keeps the predicted leading edge downstream of a limit (station 1) with a stated
// probability, by moving the reference the loop tracks no faster toward x_Des than the prediction allows.
//
// The prediction is the loop's own, linear in the reference. For a reference r held from now on, with the
// estimate ξ̂(k|k) and the integral u_I as they are, the closed loop on the design model gives
//   x̄(k+j) = h_j · [ξ̂(k|k); u_I] + g_j r,   j = 1 … N
// (h_j, g_j: rows of the closed loop's powers and its step response, computed once per design). The error of that
// prediction has the variance s_j² that the Kalman filter's covariance implies: the filter's one-step prediction
// covariance P at j = 1, then the process and measurement noise carried through the closed loop (plant model,
// filter and integral together). The chance constraint P(x(k+j) < x_min) ≤ ε is
//   x̄(k+j) ≥ x_min + z_ε s_j,   z_ε = Φ⁻¹(1 − ε),
// which is linear in r. The governor is Gilbert and Kolmanovsky's scalar one: r(k) = r(k−1) + κ (x_Des − r(k−1)),
// κ ∈ [0, 1] the largest for which every row holds (κ = 0 keeps r where it was when a row already fails: the
// noise, not the reference, put it there). A set point closer to x_min than the noise allows is never reached: the
// reference stops at the nearest point the constraint admits, and the stack flags every sample it does so.
#include <Eigen/Dense>

#include "controller/design/delay_lqg.hpp"

namespace stc::control {

struct GovernorConfig {
  bool enabled = false;
  double x_min_in = 2.57;          ///< the LE limit in x_Meas's frame (station 1 plus the method's bias), in
  double probability = 0.01;       ///< ε: the allowed probability of the LE upstream of x_min at a predicted sample
  int horizon_samples = 600;       ///< N: how far the prediction looks (several closed-loop settling times)
  int stride_samples = 10;         ///< the rows checked: every stride-th sample after the delay
};

/// One design's rows: the predicted LE x̄(k+j) = h.row(i) · [ξ̂(k|k); u_I] + g(i) r, and its standard deviation
/// s(i), at the checked samples j(i).
struct GovernorDesign {
  Eigen::MatrixXd h;    ///< rows × (n + 1)
  Eigen::VectorXd g;    ///< rows
  Eigen::VectorXd s;    ///< rows, in
  Eigen::VectorXi j;    ///< the rows' sample offsets
};

/// The rows of one (model, LQR, Kalman filter) design. Throws InputError (param governor.*) for a bad config.
GovernorDesign design_governor(const AugmentedModel& m, const StateFeedback& fb, const KalmanFilter& kf,
                               const GovernorConfig& c);

/// z_ε = Φ⁻¹(1 − ε), the standard normal's upper quantile (0 < ε < 0.5).
double upper_normal_quantile(double eps);

/// The governor's step on prepared rows: the slack of each row at κ = 0 (a_i = x̄_i(r_prev) − c_i) and its change
/// per unit κ (b_i = g_i (x_Des − r_prev)). Returns the largest κ in [0, 1] with a_i + κ b_i ≥ 0 for every row, 0
/// when a row that κ would worsen already fails.
double governor_kappa(const double* a, const double* b, int rows) noexcept;

}  // namespace stc::control
