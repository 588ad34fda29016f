// The ramp actuator's model against Eq 3.1 / Eq 3.2 (§3.3): the realisation, its exact zero-order hold, the
// transport delay, and the step response.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "sim/actuator/actuator_segment.hpp"
#include "sim/actuator/delayed_ramp_actuator.hpp"
#include "sim/actuator/ramp_actuator.hpp"

namespace stc::sim {
namespace {

// The continuous model (A, B) from the command u to the state, read back from rhs(): without saturation the
// right-hand side is affine in (x, v), so probing with unit vectors recovers it exactly; the command enters
// through the set point v = g u (setpoint_deg, inside the stops).
struct Linear {
  Eigen::Matrix2d a;
  Eigen::Vector2d b;
};
Linear probe(const RampActuator& m) {
  Linear l;
  double f0[2], f[2];
  const double zero[2] = {0.0, 0.0};
  m.rhs(zero, 0.0, f0);
  for (int j = 0; j < 2; ++j) {
    double x[2] = {0.0, 0.0};
    x[j] = 1.0;
    m.rhs(x, 0.0, f);
    l.a.col(j) << f[0] - f0[0], f[1] - f0[1];
  }
  const double v = m.setpoint_deg(1.0);
  m.rhs(zero, v, f);
  l.b << f[0] - f0[0], f[1] - f0[1];
  return l;
}

// Zero-order hold by the matrix exponential of the augmented matrix [[A, B], [0, 0]] T (Van Loan).
struct Discrete {
  Eigen::Matrix2d phi;
  Eigen::Vector2d gamma;
};
Discrete zoh(const Linear& l, double t_s) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m.topLeftCorner<2, 2>() = l.a * t_s;
  m.topRightCorner<2, 1>() = l.b * t_s;
  const Eigen::Matrix3d e = m.exp();
  return {e.topLeftCorner<2, 2>(), e.topRightCorner<2, 1>()};
}

TEST(RampModel, RealisationIsEq31) {
  const RampActuator m{RampActuatorParams{}};
  const Linear l = probe(m);
  // Output φ = x[0]: G(s) = C (sI − A)⁻¹ B must be K / (s + a)². Check it at a few complex frequencies.
  for (double w : {1.0, 60.0, 164.9, 1000.0}) {
    const std::complex<double> s(0.3 * w, w);
    const Eigen::Matrix2cd si = s * Eigen::Matrix2cd::Identity() - l.a.cast<std::complex<double>>();
    const std::complex<double> g = (si.inverse() * l.b.cast<std::complex<double>>())(0);
    const std::complex<double> expect = 27225.0 / ((s + 164.9) * (s + 164.9));
    EXPECT_NEAR(std::abs(g - expect), 0.0, 1e-13 * std::abs(expect)) << w;
  }
  EXPECT_NEAR(m.dc_gain(), 27225.0 / (164.9 * 164.9), 1e-15);
  EXPECT_EQ(m.delay_samples(), 18u);
}

TEST(RampModel, ZeroOrderHoldAt1kHzIsEq32) {
  const RampActuator m{RampActuatorParams{}};
  const Discrete d = zoh(probe(m), 1e-3);
  // 2×2 transfer function C adj(zI − Φ) Γ / det(zI − Φ) with C = [1, 0]:
  //   numerator b1 z + b0, b1 = Γ₀, b0 = Φ₀₁ Γ₁ − Φ₁₁ Γ₀; denominator z² − tr Φ z + det Φ.
  const double b1 = d.gamma(0), b0 = d.phi(0, 1) * d.gamma(1) - d.phi(1, 1) * d.gamma(0);
  const double tr = d.phi.trace(), det = d.phi.determinant();
  const double pole = 0.5 * tr;  // a double pole: tr² = 4 det
  EXPECT_NEAR(tr * tr, 4.0 * det, 1e-14);
  // Eq 3.2: 0.012204 (z + 0.8959) / (z − 0.8479)². The exact hold of Eq 3.1 is 0.0122046 (z + 0.895884) /
  // (z − 0.847978)²: the printed gain and pole are its leading digits (truncated, not rounded), the zero is
  // rounded. Tolerance: one unit of the last printed digit. (With a = 165 exactly — K = 27225 is 165², unit
  // DC gain — the gain, the pole and Eq 6.7's 1.6958, 0.7189, 0.0109 are all correctly rounded.)
  EXPECT_NEAR(b1, 0.012204, 1e-6);
  EXPECT_NEAR(b0 / b1, 0.8959, 1e-4);
  EXPECT_NEAR(pole, 0.8479, 1e-4);
  EXPECT_NEAR(b0, 0.0109, 1e-4);  // Eq 6.7's expanded numerator 0.012204 z + 0.0109
  // The closed forms the stepper uses, to rounding: Γ₀ = g (1 − (1 + aT) e^{−aT}), pole e^{−aT}.
  const double a = 164.9, e = std::exp(-a * 1e-3), g = m.dc_gain();
  EXPECT_NEAR(b1, g * (1.0 - (1.0 + a * 1e-3) * e), 1e-15);
  EXPECT_NEAR(pole, e, 1e-15);
}

TEST(RampModel, SegmentIsTheExactZeroOrderHold) {
  // The stepper's one-period map x(T) = Φ x(0) + Γ v against the matrix exponential, for unit states and input.
  const RampActuator m{RampActuatorParams{}};
  const Discrete d = zoh(probe(m), 1e-3);
  const ActuatorState basis[3] = {{1.0, 0.0}, {0.0, 1.0}, {0.0, 0.0}};
  const double input[3] = {0.0, 0.0, 1.0};
  for (int j = 0; j < 3; ++j) {
    const ActuatorState x = m.segment(basis[j], m.setpoint_deg(input[j])).end_state();
    const Eigen::Vector2d x0(basis[j].phi_deg, basis[j].lag_deg);
    const Eigen::Vector2d expect = d.phi * x0 + d.gamma * input[j];
    EXPECT_NEAR(x.phi_deg, expect(0), 1e-14) << j;
    EXPECT_NEAR(x.lag_deg, expect(1), 1e-14) << j;
  }
}

TEST(RampModel, SampledResponseIsEq32WithItsDelay) {
  // Random commands through the stepper against the difference equation of the exact hold with z^-18:
  //   φ[k] = tr φ[k−1] − det φ[k−2] + b1 u[k−19] + b0 u[k−20]  (g already in b1, b0).
  const RampActuator m{RampActuatorParams{}};
  const Discrete d = zoh(probe(m), 1e-3);
  const double b1 = d.gamma(0), b0 = d.phi(0, 1) * d.gamma(1) - d.phi(1, 1) * d.gamma(0);
  const double tr = d.phi.trace(), det = d.phi.determinant();
  DelayedRampActuator act{RampActuatorParams{}};
  act.reset(0.0, 10.0);
  const double rest = act.phi_deg(0.0);
  std::vector<double> u, y;
  unsigned state = 12345u;
  for (int k = 0; k < 400; ++k) {
    state = state * 1664525u + 1013904223u;
    const double cmd = 10.0 + 8.0 * static_cast<double>(state >> 8) / 16777216.0;  // 10–18 deg
    u.push_back(cmd - 10.0);  // deviations from the rest command
    act.begin_sample(cmd);
    y.push_back(act.phi_deg(act.interval_begin_s()) - rest);
  }
  // y[k] is φ at t_k (interval k's start); the first command change acts from t_18, so φ moves from t_19.
  for (int k = 0; k <= 18; ++k) EXPECT_NEAR(y[static_cast<std::size_t>(k)], 0.0, 1e-12) << k;
  for (std::size_t k = 20; k < y.size(); ++k) {
    const double pred = tr * y[k - 1] - det * y[k - 2] + b1 * u[k - 19] + b0 * u[k - 20];
    EXPECT_NEAR(y[k], pred, 1e-11) << k;
  }
}

void expect_step_response(double sample_period_s) {
  // From rest at 0 a step to 10 deg at t = 0: nothing for 18 ms, then 10 g (1 − (1 + aτ) e^{−aτ}), τ = t − 18 ms,
  // and dφ/dt = 10 g a² τ e^{−aτ} — checked inside the intervals, not only at their ends.
  RampActuatorParams p;
  p.sample_period_s = sample_period_s;
  DelayedRampActuator act(p);
  act.reset(0.0, 0.0);
  const double a = 164.9, g = act.model().dc_gain();
  for (int k = 0; k < static_cast<int>(std::lround(0.1 / sample_period_s)); ++k) {
    act.begin_sample(10.0);
    for (double frac : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const double t = act.interval_begin_s() + frac * sample_period_s;
      const double tau = t - 0.018;
      const double phi = tau <= 0 ? 0.0 : 10.0 * g * (1.0 - (1.0 + a * tau) * std::exp(-a * tau));
      const double rate = tau <= 0 ? 0.0 : 10.0 * g * a * a * tau * std::exp(-a * tau);
      // rounding of t and τ near the delay's end: |dφ/dt| · 1e-15 s is far below these tolerances
      EXPECT_NEAR(act.phi_deg(t), phi, 1e-12) << t;
      EXPECT_NEAR(act.rate_deg_per_s(t), rate, 1e-9) << t;
    }
  }
}

TEST(RampModel, StepResponseIsAnalyticAt1kHz) { expect_step_response(1e-3); }
TEST(RampModel, StepResponseIsAnalyticAt10kHz) { expect_step_response(1e-4); }

TEST(RampModel, MeasuredAngleCarriesTheOffset) {
  DelayedRampActuator act{RampActuatorParams{}};
  act.reset(0.0, 17.5);
  act.begin_sample(17.5);
  const double phi = act.phi_deg(act.interval_begin_s());
  EXPECT_NEAR(phi, 17.5 * act.model().dc_gain(), 1e-12);
  EXPECT_DOUBLE_EQ(act.measured_deg(act.interval_begin_s()), phi - 0.2);  // §6.5: φ_Ctl − φ_Meas ≈ 0.2 deg
}

}  // namespace
}  // namespace stc::sim
