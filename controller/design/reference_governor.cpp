// The reference governor's rows (controller/design/reference_governor.hpp): the closed loop's free response and
// step response of the LE from the design model, and the variance of the prediction carried through the loop of
// plant model, Kalman filter and integral.
#include "controller/design/reference_governor.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace stc::control {

double upper_normal_quantile(double eps) {
  require_param(eps > 0.0 && eps < 0.5, "governor.probability", eps, "0 < probability < 0.5");
  // Bisection on the tail 0.5 erfc(z / √2) = ε, which falls monotonically in z: 200 halvings of [0, 40].
  double lo = 0.0, hi = 40.0;
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > eps ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

GovernorDesign design_governor(const AugmentedModel& m, const StateFeedback& fb, const KalmanFilter& kf,
                               const GovernorConfig& c) {
  require_param(c.horizon_samples >= 1 && c.horizon_samples <= 5000, "governor.horizon_samples", c.horizon_samples,
                "1..5000 samples");
  require_param(c.stride_samples >= 1 && c.stride_samples <= c.horizon_samples, "governor.stride_samples",
                c.stride_samples, "1..horizon_samples");
  require_param(std::isfinite(c.x_min_in), "governor.x_min_in", c.x_min_in, "a finite position, in");
  upper_normal_quantile(c.probability);  // its range check
  const int n = m.n();
  // The mean loop on z = [ξ; u_I] with the estimate exact: v = r (1 + K ξ_ss) − K ξ + u_I,
  // ξ⁺ = A ξ + B v, u_I⁺ = u_I + k_i (r − x).
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(n + 1, n + 1);
  phi.topLeftCorner(n, n) = m.a - m.b * fb.k;
  phi.block(0, n, n, 1) = m.b;
  phi(n, 0) = -fb.k_i;
  phi(n, n) = 1.0;
  Eigen::VectorXd gamma(n + 1);
  gamma.head(n) = m.b * (1.0 + fb.k.dot(m.steady));
  gamma(n) = fb.k_i;
  // The loop with the noises, X = [ξ_p; ξ̂(k|k−1); u_I]: from now, X(k+1) is uncertain only in ξ_p, by the filter's
  // one-step prediction covariance; each later step adds the noise E Q Eᵀ. Var x(k+j) = ρ_{j−1} Σ_1 ρ_{j−1}ᵀ +
  // Σ_{i<j−1} ρ_i E Q Eᵀ ρ_iᵀ with ρ_i = e_0ᵀ Tⁱ: rows only, never the covariance matrix's own recursion.
  const ClosedLoop cl = close_loop(m, fb, kf.m, m, 1.0, true);
  const int nt = static_cast<int>(cl.t.rows());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n + 2, n + 2);
  q.topLeftCorner(n, n) = kf.w;
  q.bottomRightCorner(2, 2) = kf.v;
  const Eigen::MatrixXd eqe = cl.e * q * cl.e.transpose();

  const int delay = m.n_servo() - 2;  // the registers behind the servo's two states
  const int first = delay + 2;        // the first sample the reference moves the LE at
  int rows = 0;
  for (int j = first; j <= c.horizon_samples; j += c.stride_samples) ++rows;
  GovernorDesign d;
  d.h.resize(rows, n + 1);
  d.g.resize(rows);
  d.s.resize(rows);
  d.j.resize(rows);
  Eigen::RowVectorXd psi = Eigen::RowVectorXd::Zero(n + 1);  // e_0ᵀ Φ^j
  psi(0) = 1.0;
  Eigen::RowVectorXd rho = Eigen::RowVectorXd::Zero(nt);  // e_0ᵀ T^(j−1)
  rho(0) = 1.0;
  double g = 0.0, noise = 0.0;  // Σ_{i<j} e_0ᵀ Φⁱ Γ;  Σ_{i<j−1} ρ_i E Q Eᵀ ρ_iᵀ
  int row = 0;
  for (int j = 1; j <= c.horizon_samples && row < rows; ++j) {
    g += psi.dot(gamma);
    psi = psi * phi;
    if (j > 1) {
      noise += (rho * eqe * rho.transpose()).value();
      rho = rho * cl.t;
    }
    if (j == first + row * c.stride_samples) {
      const double var = (rho.head(n) * kf.p_prior * rho.head(n).transpose()).value() + noise;
      d.h.row(row) = psi;
      d.g(row) = g;
      d.s(row) = std::sqrt(std::max(var, 0.0));
      d.j(row) = j;
      ++row;
    }
  }
  return d;
}

double governor_kappa(const double* a, const double* b, int rows) noexcept {
  double kappa = 1.0;
  for (int i = 0; i < rows; ++i) {
    if (!(b[i] < 0.0) || a[i] + kappa * b[i] >= 0.0) continue;  // κ does not worsen it, or it holds at κ
    kappa = a[i] <= 0.0 ? 0.0 : std::min(kappa, a[i] / -b[i]);
    if (kappa == 0.0) break;
  }
  return kappa;
}

}  // namespace stc::control
