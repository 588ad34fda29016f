// The delay-augmented loop model and its gains (controller/design/delay_lqg.hpp holds the model): augment() builds ξ
// from the servo's companion form and its delay registers, the LQR adds the integral state, the Kalman gain solves the
// dual DARE, and closed_loop_radius() checks a design against a plant of another static gain.
#include "controller/design/delay_lqg.hpp"

#include <cmath>
#include <string>

#include "controller/design/riccati.hpp"
#include "controller/design/state_space.hpp"
#include "core/error.hpp"

namespace stc::control {
AugmentedModel augment(const LoopModel& m) {
  require_param(m.delay_samples >= 0 && m.delay_samples <= 500, "delay_samples", m.delay_samples, "0..500 samples");
  require_param(m.sample_period_s > 0.0 && m.sample_period_s < 1.0, "sample_period_s", m.sample_period_s, "0 < T < 1 s");
  require_param(m.le_tau_s > 0.0 && m.le_tau_s <= 10.0, "le_tau_s", m.le_tau_s, "0 < tau <= 10 s");
  require_param(m.dist_tau_s > 0.0 && m.dist_tau_s <= 10.0, "dist_tau_s", m.dist_tau_s, "0 < tau <= 10 s");
  require_param(m.slow_tau_s > 0.0 && m.slow_tau_s <= 1000.0, "slow_tau_s", m.slow_tau_s, "0 < tau <= 1000 s");
  if (m.servo_a.size() != 2 || m.servo_b.size() != 2)
    throw InputError("servo", "expected a second-order servo ARX (Eq 3.2: a = [a1, a2], b = [b1, b2])");
  const double dc = (m.servo_b[0] + m.servo_b[1]) / (1.0 - m.servo_a[0] - m.servo_a[1]);
  if (!std::isfinite(dc) || std::fabs(dc - 1.0) > 0.01)
    throw InputError("servo", "the servo's DC gain is " + std::to_string(dc) + "; expected 1 (the angle follows the command)");
  // [servo (2); registers (d)] from the existing helpers, then the LE in front and w behind.
  const StateSpace servo = delay_input(companion_from_arx(m.servo_a, m.servo_b), m.delay_samples);
  const int ns = servo.order(), n = ns + 3;
  AugmentedModel a;
  a.a_le = std::exp(-m.sample_period_s / m.le_tau_s);
  a.rho_w = std::exp(-m.sample_period_s / m.dist_tau_s);
  a.rho_s = std::exp(-m.sample_period_s / m.slow_tau_s);
  a.a = Eigen::MatrixXd::Zero(n, n);
  a.a(0, 0) = a.a_le;
  a.a.block(0, 1, 1, ns) = (1.0 - a.a_le) * servo.c;
  a.a(0, n - 2) = a.a(0, n - 1) = 1.0 - a.a_le;
  a.a.block(1, 1, ns, ns) = servo.a;
  a.a(n - 2, n - 2) = a.rho_w;
  a.a(n - 1, n - 1) = a.rho_s;
  a.b = Eigen::VectorXd::Zero(n);
  a.b.segment(1, ns) = servo.b;
  a.c = Eigen::MatrixXd::Zero(2, n);
  a.c(0, 0) = 1.0;
  a.c.block(1, 1, 1, ns) = servo.c;
  // Steady state of a unit command: every register 1, the servo at (I − A_s)⁻¹ B_s (its output 1/dc · dc = 1).
  const Eigen::MatrixXd lhs = Eigen::MatrixXd::Identity(n, n) - a.a;
  a.steady = lhs.fullPivLu().solve(a.b);
  return a;
}

StateFeedback design_lqr(const AugmentedModel& m, const LqrWeights& w) {
  require_param(w.q_x >= 0.0, "q_x", w.q_x, ">= 0");
  require_param(w.q_i > 0.0, "q_i", w.q_i, "> 0 (the integral action must be weighted)");
  require_param(w.r > 0.0, "r", w.r, "> 0");
  const int n = m.n();
  // [ξ; q], q(k+1) = q(k) − x(k): the integral of x_Des − x in deviation coordinates.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + 1, n + 1);
  a.topLeftCorner(n, n) = m.a;
  a.block(n, 0, 1, n) = -m.c.row(0);
  a(n, n) = 1.0;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n + 1, 1);
  b.col(0).head(n) = m.b;
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n + 1, n + 1);
  q(0, 0) = w.q_x;
  q(n, n) = w.q_i;
  const RiccatiSolution s = solve_dare(a, b, q, Eigen::MatrixXd::Constant(1, 1, w.r));
  const double denom = w.r + (b.transpose() * s.p * b)(0, 0);
  const Eigen::RowVectorXd k = (b.transpose() * s.p * a) / denom;
  StateFeedback fb;
  fb.k = k.head(n);
  // u_I ≡ −k_q q; q(k+1) = q(k) + (x_Des − x)  ⇒  u_I(k+1) = u_I(k) − k_q (x_Des − x): k_i = −k_q.
  fb.k_i = -k(n);
  fb.spectral_radius = (a - b * k).eigenvalues().cwiseAbs().maxCoeff();
  return fb;
}

KalmanFilter kalman_filter(const AugmentedModel& m, const NoiseModel& v) {
  require_param(v.meas_sigma_in > 0.0, "meas_sigma_in", v.meas_sigma_in, "> 0");
  require_param(v.phi_sigma_u > 0.0, "phi_sigma_u", v.phi_sigma_u, "> 0");
  require_param(v.dist_sigma_u >= 0.0, "dist_sigma_u", v.dist_sigma_u, ">= 0");
  require_param(v.slow_sigma_u >= 0.0, "slow_sigma_u", v.slow_sigma_u, ">= 0");
  require_param(v.servo_sigma_u >= 0.0, "servo_sigma_u", v.servo_sigma_u, ">= 0");
  require_param(v.le_sigma_in >= 0.0, "le_sigma_in", v.le_sigma_in, ">= 0");
  const int n = m.n();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
  w(0, 0) = v.le_sigma_in * v.le_sigma_in;
  w(1, 1) = w(2, 2) = v.servo_sigma_u * v.servo_sigma_u;
  // The innovations of the AR(1)s that give w and w_s their stationary rms.
  w(n - 2, n - 2) = v.dist_sigma_u * v.dist_sigma_u * (1.0 - m.rho_w * m.rho_w);
  w(n - 1, n - 1) = v.slow_sigma_u * v.slow_sigma_u * (1.0 - m.rho_s * m.rho_s);
  Eigen::Matrix2d vv = Eigen::Matrix2d::Zero();
  vv(0, 0) = v.meas_sigma_in * v.meas_sigma_in;
  vv(1, 1) = v.phi_sigma_u * v.phi_sigma_u;
  // The prior covariance P solves the filter DARE (the dual of the LQR's); M = P Cᵀ (C P Cᵀ + V)⁻¹.
  const RiccatiSolution s = solve_dare(m.a.transpose(), m.c.transpose(), w, vv);
  const Eigen::Matrix2d innov = m.c * s.p * m.c.transpose() + vv;
  return {s.p * m.c.transpose() * innov.inverse(), s.p, w, vv};
}

Eigen::MatrixXd le_observer_gain(const AugmentedModel& m, double pole) {
  require_param(pole >= 0.0 && pole < m.a_le, "observer_pole", pole, "0 <= pole < exp(-T/tau_LE)");
  // The LE's estimation error e(k+1) = a (1 − l) e after a filter update with gain l on x: pole = a (1 − l).
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(m.n(), 2);
  g(0, 0) = 1.0 - pole / m.a_le;
  return g;
}

ClosedLoop close_loop(const AugmentedModel& md, const StateFeedback& fb, const Eigen::MatrixXd& mg,
                      const AugmentedModel& pl, double gain, bool with_disturbances) {
  // The plant's LE input scaled by `gain` (its static gain against the model's).
  Eigen::MatrixXd ap = pl.a;
  ap.block(0, 1, 1, pl.n_servo()) *= gain;
  Eigen::MatrixXd am = md.a;
  if (!with_disturbances) {
    ap(pl.k_w(), pl.k_w()) = ap(pl.k_ws(), pl.k_ws()) = 0.0;
    for (int i : {md.k_w(), md.k_ws()})
      if (mg.row(i).isZero(0.0)) am(i, i) = 0.0;
  }
  const int np = pl.n(), nm = md.n(), nt = np + nm + 1;
  // X = [ξ_p; ξ̂⁻; u_I]; y = C_p ξ_p + η; ξ̂ = (I − M C) ξ̂⁻ + M y; v = −K ξ̂ + u_I; u_I⁺ = u_I − k_i y_x.
  const Eigen::MatrixXd fm = Eigen::MatrixXd::Identity(nm, nm) - mg * md.c;
  const Eigen::MatrixXd mcp = mg * pl.c;
  Eigen::MatrixXd v_row(1, nt);  // v as a row on X
  v_row << -fb.k * mcp, -fb.k * fm, Eigen::MatrixXd::Ones(1, 1);
  ClosedLoop cl;
  Eigen::MatrixXd& t = cl.t;
  t = Eigen::MatrixXd::Zero(nt, nt);
  t.topLeftCorner(np, np) = ap;
  t.topRows(np) += pl.b * v_row;
  t.block(np, 0, nm, np) = am * mcp;
  t.block(np, np, nm, nm) = am * fm;
  t.middleRows(np, nm) += md.b * v_row;
  t(nt - 1, 0) = -fb.k_i;
  t(nt - 1, nt - 1) = 1.0;
  // The noises: ε on the plant's states; η through the filter's update into v, ξ̂⁻ and the integral.
  const Eigen::MatrixXd v_eta = -fb.k * mg;  // 1 × 2
  Eigen::MatrixXd& e = cl.e;
  e = Eigen::MatrixXd::Zero(nt, np + 2);
  e.topLeftCorner(np, np).setIdentity();
  e.block(0, np, np, 2) = pl.b * v_eta;
  e.block(np, np, nm, 2) = am * mg + md.b * v_eta;
  e(nt - 1, np) = -fb.k_i;
  return cl;
}

double closed_loop_radius(const AugmentedModel& md, const StateFeedback& fb, const Eigen::MatrixXd& mg,
                          const AugmentedModel& pl, double gain) {
  // The disturbances are the plant's exogenous inputs, not loop states: their own poles (0.9, 0.999) are left out
  // of the loop's spectrum, and so are the model's where the estimator never updates them (the LE observer).
  return close_loop(md, fb, mg, pl, gain, false).t.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace stc::control
