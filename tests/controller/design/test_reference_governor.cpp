// The reference governor's rows (controller/design/reference_governor.hpp): the normal quantile against scipy, κ
// on rows worked by hand, the predicted mean against the loop stepped sample by sample, and the predicted
// variance against the covariance recursion of the closed loop (the matrix Σ itself, not the rows' shortcut).
#include <gtest/gtest.h>

#include <cmath>

#include "controller/design/reference_governor.hpp"
#include "tests/common/expect_input_error.hpp"

using stc::testing::expect_input_error;

namespace stc::control {
namespace {

struct Loop {
  AugmentedModel m;
  StateFeedback fb;
  KalmanFilter kf;
};

Loop shipped_loop() {
  LoopModel lm;
  lm.delay_samples = 18;
  lm.le_tau_s = 0.058;
  lm.dist_tau_s = 0.003;
  Loop l{augment(lm), {}, {}};
  l.fb = design_lqr(l.m, {1.0, 1e-4, 0.01});
  NoiseModel nm;
  nm.meas_sigma_in = 0.61;
  nm.phi_sigma_u = 0.011;
  nm.dist_sigma_u = 2.9;
  nm.slow_sigma_u = 1.0;
  l.kf = kalman_filter(l.m, nm);
  return l;
}

/// The rows of the shipped loop's design, `horizon` samples ahead, every `stride`-th.
GovernorDesign rows_of(const Loop& l, int horizon, int stride) {
  GovernorConfig c;
  c.enabled = true;
  c.horizon_samples = horizon;
  c.stride_samples = stride;
  return design_governor(l.m, l.fb, l.kf, c);
}

TEST(ReferenceGovernor, UpperNormalQuantileMatchesScipy) {
  // scipy.stats.norm.isf(eps)
  EXPECT_NEAR(upper_normal_quantile(0.1), 1.2815515655446004, 1e-10);
  EXPECT_NEAR(upper_normal_quantile(0.01), 2.3263478740408408, 1e-10);
  EXPECT_NEAR(upper_normal_quantile(0.001), 3.090232306167813, 1e-10);
  EXPECT_NEAR(upper_normal_quantile(1e-6), 4.753424308822899, 1e-9);
  expect_input_error([] { upper_normal_quantile(0.5); }, "governor.probability");
  expect_input_error([] { upper_normal_quantile(0.0); }, "governor.probability");
}

TEST(ReferenceGovernor, KappaIsTheLargestThatKeepsEveryRow) {
  {  // row 0 allows κ ≤ 0.5; row 1 holds at κ = 1 (0.5 − 0.25); row 2 improves with κ
    const double a[] = {1.0, 0.5, 2.0}, b[] = {-2.0, -0.25, 1.0};
    EXPECT_DOUBLE_EQ(governor_kappa(a, b, 3), 0.5);
  }
  {  // a row that fails already and that κ would worsen: the reference stays
    const double a[] = {1.0, -0.1}, b[] = {-0.5, -0.1};
    EXPECT_EQ(governor_kappa(a, b, 2), 0.0);
  }
  {  // a failing row that moving toward x_Des repairs does not hold the reference back
    const double a[] = {-1.0, 3.0}, b[] = {0.5, -1.0};
    EXPECT_DOUBLE_EQ(governor_kappa(a, b, 2), 1.0);
  }
}

TEST(ReferenceGovernor, RowsPredictTheLoopsMeanResponse) {
  // The loop stepped sample by sample from a state off its equilibrium, with a constant reference: the controller's
  // own equations (v = r (1 + K ξ_ss) − K ξ + u_I, ξ⁺ = A ξ + B v, u_I⁺ = u_I + k_i (r − x)) against the rows'
  // closed form h_j · z + g_j r.
  const Loop l = shipped_loop();
  const int horizon = 400;
  const GovernorDesign d = rows_of(l, horizon, 7);
  ASSERT_GT(d.j.size(), 40);
  EXPECT_EQ(d.j(0), 18 + 2);  // the first sample the reference reaches the LE at
  const int n = l.m.n();
  Eigen::VectorXd xi = 12.0 * l.m.steady;
  xi(0) = 11.0;           // the LE 1 in upstream of its command
  xi(l.m.k_ws()) = -0.4;  // a slow disturbance estimate
  double u_i = 0.3;
  Eigen::VectorXd z(n + 1);
  z << xi, u_i;
  const double r = 6.0;
  int row = 0;
  for (int j = 1; j <= horizon; ++j) {
    const double v = r * (1.0 + l.fb.k.dot(l.m.steady)) - l.fb.k.dot(xi) + u_i;
    u_i += l.fb.k_i * (r - xi(0));
    xi = (l.m.a * xi + l.m.b * v).eval();
    if (row < d.j.size() && j == d.j(row)) {
      EXPECT_NEAR(d.h.row(row).dot(z) + d.g(row) * r, xi(0), 1e-9) << "j " << j;
      ++row;
    }
  }
  EXPECT_EQ(row, d.j.size());
  // The closed loop's step response: nothing inside the delay, the whole step at the end (unit DC gain).
  EXPECT_GT(d.g(0), 0.0);
  EXPECT_NEAR(d.g(d.g.size() - 1), 1.0, 0.02);
}

TEST(ReferenceGovernor, VarianceMatchesTheCovarianceRecursion) {
  const Loop l = shipped_loop();
  const int horizon = 300;
  const GovernorDesign d = rows_of(l, horizon, 13);
  // Σ(k+1) = blockdiag(P, 0, 0): only the plant is uncertain one step ahead (the estimate and the integral are
  // known); then Σ⁺ = T Σ Tᵀ + E Q Eᵀ on X = [ξ_p; ξ̂(k|k−1); u_I].
  const ClosedLoop cl = close_loop(l.m, l.fb, l.kf.m, l.m, 1.0, true);
  const int n = l.m.n(), nt = static_cast<int>(cl.t.rows());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n + 2, n + 2);
  q.topLeftCorner(n, n) = l.kf.w;
  q.bottomRightCorner(2, 2) = l.kf.v;
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(nt, nt);
  sigma.topLeftCorner(n, n) = l.kf.p_prior;
  int row = 0;
  for (int j = 1; j <= horizon && row < d.j.size(); ++j) {
    if (j == d.j(row)) {
      EXPECT_NEAR(d.s(row), std::sqrt(sigma(0, 0)), 1e-9 * std::sqrt(sigma(0, 0))) << "j " << j;
      ++row;
    }
    sigma = (cl.t * sigma * cl.t.transpose() + cl.e * q * cl.e.transpose()).eval();
  }
  EXPECT_EQ(row, d.j.size());
  // The prediction is least certain far ahead: more than the filter's one-step uncertainty.
  EXPECT_GT(d.s(d.s.size() - 1), std::sqrt(l.kf.p_prior(0, 0)));
}

TEST(ReferenceGovernor, RejectsBadInput) {
  const Loop l = shipped_loop();
  GovernorConfig c;
  c.horizon_samples = 0;
  expect_input_error([&] { design_governor(l.m, l.fb, l.kf, c); }, "governor.horizon_samples");
  c = {};
  c.stride_samples = 0;
  expect_input_error([&] { design_governor(l.m, l.fb, l.kf, c); }, "governor.stride_samples");
  c = {};
  c.probability = 0.7;
  expect_input_error([&] { design_governor(l.m, l.fb, l.kf, c); }, "governor.probability");
}

}  // namespace
}  // namespace stc::control
