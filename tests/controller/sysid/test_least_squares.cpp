// Least squares by column-pivoted QR: exact recovery, rank detection naming the dependent regressor, the
// parameter covariance against the closed form for a straight line, the Student-t quantile, and polynomials
// with their conversion from the scaled variable.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/sysid/least_squares.hpp"
#include "controller/sysid/polynomial.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

using stc::testing::expect_input_error;

TEST(LeastSquares, ExactRecoveryAndLineStatistics) {
  // y = 2 − 3 t + e with known residuals: the slope's variance is σ² / Σ(t − t̄)² (textbook closed form).
  const int n = 11;
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n), y0(n);
  const double e[n] = {0.1, -0.2, 0.05, 0.0, 0.3, -0.1, -0.25, 0.15, 0.05, -0.05, -0.05};
  double tbar = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = 0.5 * i;
    x(i, 0) = 1.0;
    x(i, 1) = t;
    y0(i) = 2.0 - 3.0 * t;
    y(i) = y0(i) + e[i];
    tbar += t / n;
  }
  const auto exact = least_squares(x, y0);
  EXPECT_NEAR(exact.theta(0), 2.0, 1e-13);
  EXPECT_NEAR(exact.theta(1), -3.0, 1e-13);
  const auto f = least_squares(x, y);
  double sxx = 0.0;
  for (int i = 0; i < n; ++i) sxx += (x(i, 1) - tbar) * (x(i, 1) - tbar);
  EXPECT_EQ(f.dof, 9u);
  EXPECT_NEAR(f.sigma2, f.rss / 9.0, 1e-15);
  EXPECT_NEAR(f.covariance(1, 1), f.sigma2 / sxx, 1e-14);
  EXPECT_NEAR(f.covariance(0, 0), f.sigma2 * (1.0 / n + tbar * tbar / sxx), 1e-14);
  EXPECT_NEAR(f.covariance(0, 1), -f.sigma2 * tbar / sxx, 1e-14);
  EXPECT_NEAR(f.t975, 2.2621571627409915, 1e-10);  // t(0.975, 9)
  EXPECT_NEAR(f.ci95(1), f.t975 * std::sqrt(f.sigma2 / sxx), 1e-13);
}

TEST(LeastSquares, StudentQuantiles) {
  // Reference values (tables; scipy.stats.t.ppf): dof 1 is tan(π (p − ½)).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736174698, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.2281388519649385, 1e-10);
  EXPECT_NEAR(student_t_quantile(0.995, 30), 2.7499956535670305, 1e-10);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.959966, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.025, 10), -2.2281388519649385, 1e-10);
}

TEST(LeastSquares, RankDeficientNamesTheColumn) {
  Eigen::MatrixXd x(6, 3);
  Eigen::VectorXd y(6);
  for (int i = 0; i < 6; ++i) {
    x(i, 0) = 1.0;
    x(i, 1) = i;
    x(i, 2) = 2.0 * i + 1.0;  // = 2·col1 + col0
    y(i) = i * i;
  }
  try {
    least_squares(x, y, {"1", "u(k-1)", "u(k-2)"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "data");
    EXPECT_NE(std::string(e.what()).find("rank-deficient"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rank 2 of 3"), std::string::npos) << e.what();
  }
}

TEST(LeastSquares, TooShortAndNaN) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(2, 2);
  x(1, 1) = 2.0;
  expect_input_error([&] { least_squares(x, Eigen::VectorXd::Ones(2)); }, "data");
  Eigen::MatrixXd z(4, 1);
  z << 1, 2, NAN, 4;
  expect_input_error([&] { least_squares(z, Eigen::VectorXd::Ones(4)); }, "data");
  Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(4, 1);
  expect_input_error([&] { least_squares(zero, Eigen::VectorXd::Ones(4)); }, "data");
}

TEST(Polynomial, RecoversEq519FromExactPoints) {
  // Eq 5.19 over 9–20 deg: the fit in the scaled variable and the conversion back reproduce its coefficients.
  const StaticPolynomial truth({-58.0210, 14.9685, -0.8990, 0.0152});
  std::vector<double> v, w;
  for (double phi = 9.0; phi <= 20.0 + 1e-9; phi += 0.5) {
    v.push_back(phi);
    w.push_back(truth(phi));
  }
  const auto f = fit_polynomial(v, w, 3);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(f.polynomial.coefficients()[i], truth.coefficients()[i], 1e-9) << i;
  EXPECT_LT(f.e_rms, 1e-12);
  // docs/reference.md's check on Eq 5.18: φ = 16 → 15.3 in, 20 → 4.0 in (printed to 0.1 in).
  const StaticPolynomial eq518({0.1990, 2.9557, -0.0762, -0.0031});
  EXPECT_NEAR(eq518(16.0), 15.3, 0.05);
  EXPECT_NEAR(eq518(20.0), 4.0, 0.05);
  EXPECT_NEAR(truth.derivative(12.0), 14.9685 - 2 * 0.8990 * 12 + 3 * 0.0152 * 144, 1e-12);
}

TEST(Polynomial, UnscaleIsExactForALine) {
  // p(z) = 1 + 2z with z = (v − 3)/2 is v − 2.
  const auto raw = unscale_coefficients(std::vector<double>{1.0, 2.0}, 3.0, 2.0);
  EXPECT_DOUBLE_EQ(raw[0], -2.0);
  EXPECT_DOUBLE_EQ(raw[1], 1.0);
}

TEST(Polynomial, TooFewDistinctInputsIsRankDeficient) {
  const std::vector<double> v = {1, 1, 2, 2, 1, 2}, w = {1, 1, 4, 4, 1, 4};
  expect_input_error([&] { fit_polynomial(v, w, 2); }, "data");
  expect_input_error([&] { fit_polynomial(v, w, 11); }, "static_order");
}

}  // namespace
}  // namespace stc::control
