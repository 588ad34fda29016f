// The Ch VI design from docs/reference.md's matrices (Eq 6.8–6.32): the open loop, the deadbeat gain K_DB and the
// two deadbeat observers to 1e-4 relative of the published values, checked through nilpotency and the
// characteristic polynomial (eigenvalues of a nilpotent matrix are not meaningful to compare); LQR and
// Kalman gains against their defining equations; delay augmentation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controller/design/pole_placement.hpp"
#include "controller/design/riccati.hpp"
#include "controller/design/state_space.hpp"
#include "core/error.hpp"

namespace stc::control {
namespace {

// Eq 5.26 (the shock train's ARX: x(k) = 0.6725 x(k−1) + 0.3018 x(k−2) + 0.2623 u(k−1) − 0.2361 u(k−2)) and
// Eq 3.2 (the ramp: φ(k) = 1.6958 φ(k−1) − 0.7189 φ(k−2) + 0.012204 v(k−1) + 0.0109 v(k−2)).
StateSpace shock_train() { return companion_from_arx({0.6725, 0.3018}, {0.2623, -0.2361}); }
StateSpace ramp() { return companion_from_arx({1.6958, -0.7189}, {0.012204, 0.0109}); }

/// To 1e-4 relative, or to the printed digits where the published value has fewer (−0.3357 is printed to
/// four decimals: anything in ±0.5e-4 of it prints the same).
void expect_rel(double got, double want, double rel, double printed_step = 1e-4) {
  EXPECT_NEAR(got, want, std::max(rel * std::fabs(want), 0.5 * printed_step)) << want;
}

TEST(Design, CompanionFormIsTheDissertationsMatrices) {
  const StateSpace s = shock_train(), r = ramp();
  EXPECT_EQ(s.a(1, 0), 0.3018);
  EXPECT_EQ(s.a(1, 1), 0.6725);
  EXPECT_EQ(s.c(0), -0.2361);
  EXPECT_EQ(s.c(1), 0.2623);
  EXPECT_EQ(r.a(1, 0), -0.7189);
  EXPECT_EQ(r.c(1), 0.012204);
  const StateSpace ol = series(r, s);  // A_OL = [[A_s, B_s C_r], [0, A_r]]
  EXPECT_EQ(ol.a(1, 2), 0.0109);
  EXPECT_EQ(ol.a(1, 3), 0.012204);
  EXPECT_EQ(ol.b(3), 1.0);
  EXPECT_EQ(ol.c(0), -0.2361);
  EXPECT_EQ(ol.c(3), 0.0);
}

TEST(Design, DeadbeatGainReproducesEq6_30) {
  const StateSpace ol = series(ramp(), shock_train());
  EXPECT_LT(condition_number(controllability_matrix(ol)), 1e6);
  const Eigen::RowVectorXd k = ackermann(ol);
  const double want[4] = {10.6113, 30.3846, -0.3357, 2.3683};
  for (int i = 0; i < 4; ++i) expect_rel(k(i), want[i], 1e-4);
  const Eigen::MatrixXd acl = ol.a - ol.b * k;
  Eigen::MatrixXd p = Eigen::MatrixXd::Identity(4, 4);
  for (int i = 0; i < 4; ++i) p = p * acl;
  EXPECT_LT(p.norm(), 1e-9 * std::pow(acl.norm(), 4));  // (A − BK)⁴ = 0
  const auto cp = characteristic_polynomial(acl);
  for (std::size_t i = 1; i < cp.size(); ++i) EXPECT_NEAR(cp[i], 0.0, 1e-9) << i;  // z⁴
}

TEST(Design, DeadbeatObserversReproduceEq6_32) {
  const Eigen::VectorXd ls = observer_gain(shock_train()), lr = observer_gain(ramp());
  expect_rel(ls(0), 35.6822, 1e-4);
  expect_rel(ls(1), 34.6819, 1e-4);
  expect_rel(lr(0), 60.3764, 1e-4);
  expect_rel(lr(1), 85.0293, 1e-4);
  for (const auto& [sys, l] : {std::pair{shock_train(), ls}, std::pair{ramp(), lr}}) {
    const Eigen::MatrixXd e = sys.a - l * sys.c;
    EXPECT_LT((e * e).norm(), 1e-9 * e.squaredNorm());
  }
}

TEST(Design, PolesOtherThanDeadbeatAndErrors) {
  const StateSpace s = shock_train();
  const Eigen::RowVectorXd k = ackermann(s, {{0.5, 0.2}, {0.5, -0.2}});
  const auto cp = characteristic_polynomial(s.a - s.b * k);
  EXPECT_NEAR(cp[1], -1.0, 1e-12);  // (z − 0.5)² + 0.04 = z² − z + 0.29
  EXPECT_NEAR(cp[2], 0.29, 1e-12);
  EXPECT_THROW(ackermann(s, {0.1}), InputError);
  EXPECT_THROW(ackermann(s, {{0.1, 0.1}, {0.2, 0.0}}), InputError);  // not a conjugate pair
  StateSpace unc = s;
  unc.b = Eigen::Vector2d(0.0, 0.0);
  EXPECT_THROW(ackermann(unc), InputError);
  StateSpace uno = s;
  uno.c = Eigen::RowVector2d(0.0, 0.0);
  EXPECT_THROW(observer_gain(uno), InputError);
}

TEST(Design, LqrSatisfiesTheRiccatiEquationAndStabilises) {
  const StateSpace ol = series(ramp(), shock_train());
  const Eigen::MatrixXd q = ol.c.transpose() * ol.c + 1e-6 * Eigen::MatrixXd::Identity(4, 4);
  const double r = 1e-3;
  const Eigen::RowVectorXd k = dlqr(ol, q, r);
  const RiccatiSolution sol = solve_dare(ol.a, ol.b, q, Eigen::MatrixXd::Constant(1, 1, r));
  EXPECT_LT(sol.residual, 1e-10);
  // Against the gain's defining formula with P from the solver, and the closed loop inside the unit circle.
  const Eigen::RowVectorXd k_def = (ol.b.transpose() * sol.p * ol.a) / (r + ol.b.dot(sol.p * ol.b));
  EXPECT_LT((k - k_def).norm(), 1e-12 * k.norm());
  const Eigen::VectorXcd ev = (ol.a - ol.b * k).eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) EXPECT_LT(std::abs(ev(i)), 1.0);
  // A scalar case with a closed-form answer: x(k+1) = a x + u, Q = R = 1: p = (a² + sqrt(a⁴ + 4))/2... for a = 2:
  StateSpace sc;
  sc.a = Eigen::MatrixXd::Constant(1, 1, 2.0);
  sc.b = Eigen::VectorXd::Constant(1, 1.0);
  sc.c = Eigen::RowVectorXd::Constant(1, 1.0);
  const RiccatiSolution ss = solve_dare(sc.a, sc.b.matrix(), Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Constant(1, 1, 1.0));
  // p = a²p − a²p²/(1 + p) + 1 → p² − 4p − 1 = 0 → p = 2 + √5.
  EXPECT_NEAR(ss.p(0, 0), 2.0 + std::sqrt(5.0), 1e-12);
}

TEST(Design, KalmanGainIsTheDualLqr) {
  const StateSpace s = shock_train();
  const Eigen::MatrixXd w = s.b * s.b.transpose() * 0.01 + 1e-8 * Eigen::MatrixXd::Identity(2, 2);
  const double v = 0.09;  // 0.3 in rms measurement noise
  const Eigen::VectorXd l = kalman_predictor_gain(s, w, v);
  const Eigen::VectorXcd ev = (s.a - l * s.c).eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) EXPECT_LT(std::abs(ev(i)), 1.0);
  // More measurement noise, a smaller gain.
  EXPECT_LT(kalman_predictor_gain(s, w, 9.0).norm(), l.norm());
}

TEST(Design, DelayAugmentationShiftsTheInput) {
  const StateSpace s = shock_train();
  const StateSpace d = delay_input(s, 3);
  ASSERT_EQ(d.order(), 5);
  // The impulse response of the delayed model is the original's, 3 samples later.
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2), x1 = Eigen::VectorXd::Zero(5);
  std::vector<double> y0, y1;
  for (int k = 0; k < 12; ++k) {
    const double u = k == 0 ? 1.0 : 0.0;
    y0.push_back(s.c * x0);
    y1.push_back(d.c * x1);
    x0 = s.a * x0 + s.b * u;
    x1 = d.a * x1 + d.b * u;
  }
  for (int k = 0; k + 3 < 12; ++k) EXPECT_NEAR(y1[static_cast<std::size_t>(k + 3)], y0[static_cast<std::size_t>(k)], 1e-15) << k;
  EXPECT_EQ(y1[0] + y1[1] + y1[2], 0.0);
  EXPECT_LT(condition_number(controllability_matrix(d)), 1e9);
}

}  // namespace
}  // namespace stc::control
