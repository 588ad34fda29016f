// The delay-augmented loop model and its gains (controller/design/delay_lqg.hpp): the structure against its
// definition (delay, unit DC gain), the LQR and Kalman gains against scipy.linalg.solve_discrete_are
// (tests/vectors/delay_lqg.csv, tests/vectors/gen_delay_lqg_vectors.py), the separation principle, and the
// robustness of the shipped tuning to the campaigns' model errors (±20 % gain and τ_LE, ±5 samples of delay).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "controller/design/delay_lqg.hpp"
#include "tests/common/expect_input_error.hpp"
#include "tests/common/numbers.hpp"

using stc::testing::expect_input_error;

namespace stc::control {
namespace {

using stc::testing::numbers;

LoopModel model(int d, double tau, double tau_w = 0.01, double tau_s = 1.0) {
  LoopModel m;
  m.delay_samples = d;
  m.le_tau_s = tau;
  m.dist_tau_s = tau_w;
  m.slow_tau_s = tau_s;
  return m;
}

TEST(DelayLqg, ACommandReachesTheLeAfterTheDelayPlusTwoSamples) {
  for (int d : {0, 3, 18}) {
    const AugmentedModel m = augment(model(d, 0.058));
    EXPECT_EQ(m.n(), 1 + 2 + d + 2);
    // Unit DC gain: a constant unit command holds x = s = 1 (Eq 3.2's servo has unit gain to 1e-4).
    EXPECT_NEAR(m.steady(0), 1.0, 2e-4);
    EXPECT_NEAR((m.c.row(1) * m.steady)(0), 1.0, 2e-4);
    // The impulse response of x: zero through sample d + 1, non-zero at d + 2 (the plant: φ moves 19 samples
    // after the command, x_LE 20, with the 18-sample delay).
    Eigen::VectorXd xi = m.b;  // after v(0) = 1
    for (int k = 1; k <= d + 3; ++k) {
      const double x = xi(0);
      if (k <= d + 1) EXPECT_EQ(x, 0.0) << "d " << d << " k " << k;
      else EXPECT_GT(x, 0.0) << "d " << d << " k " << k;
      xi = m.a * xi;
    }
  }
}

TEST(DelayLqg, GainsMatchScipy) {
  std::ifstream in(std::string(STC_TEST_VECTORS_DIR) + "/delay_lqg.csv");
  ASSERT_TRUE(in) << "missing delay_lqg.csv";
  std::string line;
  std::getline(in, line);
  int cases = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 16u);
    const AugmentedModel m = augment(model(std::stoi(f[1]), std::stod(f[2]), std::stod(f[3]), std::stod(f[4])));
    const StateFeedback fb = design_lqr(m, {std::stod(f[5]), std::stod(f[6]), std::stod(f[7])});
    NoiseModel nm;
    nm.meas_sigma_in = std::stod(f[8]);
    nm.phi_sigma_u = std::stod(f[9]);
    nm.dist_sigma_u = std::stod(f[10]);
    nm.slow_sigma_u = std::stod(f[11]);
    nm.servo_sigma_u = std::stod(f[12]);
    nm.le_sigma_in = std::stod(f[13]);
    const Eigen::MatrixXd mg = kalman_filter_gain(m, nm);
    const std::vector<double> k = numbers(f[14]), mm = numbers(f[15]);
    ASSERT_EQ(static_cast<int>(k.size()), m.n() + 1);
    ASSERT_EQ(static_cast<int>(mm.size()), 2 * m.n());
    for (int i = 0; i < m.n(); ++i) EXPECT_NEAR(fb.k(i), k[i], 1e-7 * (1.0 + std::fabs(k[i]))) << f[0] << " k " << i;
    EXPECT_NEAR(fb.k_i, -k[m.n()], 1e-7 * (1.0 + std::fabs(k[m.n()]))) << f[0];  // u_I accumulates −k_q e
    EXPECT_GT(fb.k_i, 0.0);
    for (int i = 0; i < m.n(); ++i)
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(mg(i, j), mm[2 * i + j], 1e-7 * (1.0 + std::fabs(mm[2 * i + j]))) << f[0] << " m " << i << "," << j;
    EXPECT_LT(fb.spectral_radius, 1.0);
    ++cases;
  }
  EXPECT_EQ(cases, 3);
}

NoiseModel shipped_noise() {  // scenarios/library/controllers/beyond_lqg.yaml at Re 7.0
  NoiseModel nm;
  nm.meas_sigma_in = 0.6023;
  nm.phi_sigma_u = 0.0107;
  nm.dist_sigma_u = 3.48;
  nm.slow_sigma_u = 1.0;
  nm.servo_sigma_u = 0.01;
  nm.le_sigma_in = 0.005;
  return nm;
}
constexpr LqrWeights kShipped{1.0, 1e-4, 0.01};

TEST(DelayLqg, SeparationPrincipleWithAnExactModel) {
  // With the model exact, the loop's eigenvalues are the LQR's and the estimator's (A (I − M C) in filter form).
  const AugmentedModel m = augment(model(18, 0.058));
  const StateFeedback fb = design_lqr(m, kShipped);
  for (const Eigen::MatrixXd& mg : {kalman_filter_gain(m, shipped_noise()), le_observer_gain(m, 0.8)}) {
    // The loop leaves out the disturbances' own poles where nothing drives them (closed_loop_radius).
    Eigen::MatrixXd am = m.a;
    for (int i : {m.k_w(), m.k_ws()})
      if (mg.row(i).isZero(0.0)) am(i, i) = 0.0;
    Eigen::MatrixXd aq = Eigen::MatrixXd::Zero(m.n() + 1, m.n() + 1);  // the LQR's loop without them
    aq.topLeftCorner(m.n(), m.n()) = m.a;
    aq(m.k_w(), m.k_w()) = aq(m.k_ws(), m.k_ws()) = 0.0;
    aq.block(m.n(), 0, 1, m.n()) = -m.c.row(0);
    aq(m.n(), m.n()) = 1.0;
    Eigen::RowVectorXd kq(m.n() + 1);
    kq << fb.k, -fb.k_i;
    Eigen::VectorXd bq = Eigen::VectorXd::Zero(m.n() + 1);
    bq.head(m.n()) = m.b;
    const Eigen::MatrixXd lqr_loop = aq - bq * kq;
    const Eigen::MatrixXd est = am * (Eigen::MatrixXd::Identity(m.n(), m.n()) - mg * m.c);
    const double expected = std::max(lqr_loop.eigenvalues().cwiseAbs().maxCoeff(), est.eigenvalues().cwiseAbs().maxCoeff());
    EXPECT_NEAR(closed_loop_radius(m, fb, mg, m, 1.0), expected, 1e-6);
  }
}

/// The largest spectral radius over the campaigns' box. The controller believes gain_scale × the plant's static
/// gain and tau_scale × its τ_LE, both in [0.8, 1.2], and its delay ±5 samples off; so the plant is 1/1.2 …
/// 1/0.8 times the model. The corners and the centre.
double worst_over_box(double tau, const LqrWeights& w, bool kalman) {
  const AugmentedModel m = augment(model(18, tau));
  const StateFeedback fb = design_lqr(m, w);
  const Eigen::MatrixXd mg = kalman ? kalman_filter_gain(m, shipped_noise()) : le_observer_gain(m, 0.8);
  double worst = 0.0;
  for (double g : {1 / 1.2, 1.0, 1 / 0.8})
    for (double ts : {1 / 1.2, 1.0, 1 / 0.8})
      for (int dd : {-5, 0, 5}) worst = std::max(worst, closed_loop_radius(m, fb, mg, augment(model(18 + dd, tau * ts)), g));
  return worst;
}

TEST(DelayLqg, ShippedTuningIsStableOverTheCampaignsModelErrors) {
  for (double tau : {0.053, 0.064})  // the identified range, Re 4.5 at 16 in to Re 7.0 at 4 in
    for (bool kalman : {true, false}) {
      const double worst = worst_over_box(tau, kShipped, kalman);
      EXPECT_LT(worst, 1.0) << "tau " << tau;
      std::printf("tau_LE %.3f s, %s: worst spectral radius over the box %.5f\n", tau,
                  kalman ? "Kalman filter" : "LE observer", worst);
    }
}

TEST(DelayLqg, TheFasterTuningIsNotRobust) {
  // r 0.003 (docs/results/beyond-the-rig.md: faster, not shipped) loses stability somewhere in the same box
  // (radius 1.0017 measured).
  double worst = 0.0;
  for (double tau : {0.053, 0.064})
    for (bool kalman : {true, false}) worst = std::max(worst, worst_over_box(tau, {1.0, 1e-4, 0.003}, kalman));
  EXPECT_GT(worst, 1.0);
}

TEST(DelayLqg, ShippedTuningKeepsAGainMarginOf2Point2) {
  // docs/results/beyond-the-rig.md: stable up to 2.2× the believed gain with the delay 5 samples off and τ_LE
  // 25 % slow (2.25-2.45 measured), with the Kalman filter.
  const AugmentedModel m = augment(model(18, 0.058));
  const StateFeedback fb = design_lqr(m, kShipped);
  const Eigen::MatrixXd mg = kalman_filter_gain(m, shipped_noise());
  for (int dd : {-5, 5}) EXPECT_LT(closed_loop_radius(m, fb, mg, augment(model(18 + dd, 0.058 / 0.8)), 2.2), 1.0) << dd;
}

TEST(DelayLqg, TheRobustnessCheckCanFail) {
  // A plant with three times the model's gain and 40 more samples of delay: the same loop is unstable.
  const AugmentedModel m = augment(model(18, 0.058));
  const StateFeedback fb = design_lqr(m, kShipped);
  const Eigen::MatrixXd mg = kalman_filter_gain(m, shipped_noise());
  EXPECT_GT(closed_loop_radius(m, fb, mg, augment(model(58, 0.058)), 3.0), 1.0);
}

TEST(DelayLqg, RejectsBadInput) {
  LoopModel bad = model(18, 0.058);
  bad.servo_b = {0.1, 0.1};
  expect_input_error([&] { augment(bad); }, "servo");
  expect_input_error([&] { augment(model(-1, 0.058)); }, "delay_samples");
  expect_input_error([&] { augment(model(18, 0.0)); }, "le_tau_s");
  const AugmentedModel m = augment(model(18, 0.058));
  expect_input_error([&] { design_lqr(m, {1.0, 0.0, 0.03}); }, "q_i");
  expect_input_error([&] { le_observer_gain(m, 0.999); }, "observer_pole");
}

}  // namespace
}  // namespace stc::control
