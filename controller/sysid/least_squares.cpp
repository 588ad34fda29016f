// The least-squares fit of controller/sysid/least_squares.hpp: unit-norm columns, column-pivoted QR with the rank
// threshold (a deficient fit names the dependent regressor), the covariance from R⁻¹, and the Student-t quantile by
// bisection on the CDF from the incomplete beta function (Lentz's continued fraction).
#include "controller/sysid/least_squares.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace stc::control {
namespace {

// Regularised incomplete beta I_x(a, b) by Lentz's continued fraction (Numerical Recipes §6.4 form).
double beta_cf(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < 1e-15) break;
  }
  return h;
}

double inc_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double lbt = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double bt = std::exp(lbt);
  if (x < (a + 1.0) / (a + b + 2.0)) return bt * beta_cf(a, b, x) / a;
  return 1.0 - bt * beta_cf(b, a, 1.0 - x) / b;
}

double t_cdf(double t, double dof) {
  const double x = dof / (dof + t * t);
  const double tail = 0.5 * inc_beta(0.5 * dof, 0.5, x);
  return t >= 0.0 ? 1.0 - tail : tail;
}

}  // namespace

double student_t_quantile(double p, double dof) {
  require_param(p > 0.0 && p < 1.0, "p", p, "0 < p < 1");
  require_param(dof >= 1.0 && std::isfinite(dof), "dof", dof, "dof >= 1");
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
  double lo = 0.0, hi = 1.0;
  while (t_cdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

LeastSquaresFit least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const std::vector<std::string>& names,
                              const LeastSquaresOptions& options) {
  const Eigen::Index n = x.rows(), p = x.cols();
  if (y.size() != n)
    throw InputError("data", std::to_string(y.size()) + " outputs for " + std::to_string(n) +
                                 " regressor rows; expected one output per row");
  if (p == 0) throw InputError("data", "no regressors; expected at least one term");
  if (n <= p)
    throw InputError("data", "too short: " + std::to_string(n) + " usable samples for " + std::to_string(p) +
                                 " parameters; expected more samples than parameters");
  if (!x.allFinite() || !y.allFinite())
    throw InputError("data", "non-finite value (NaN or inf) in the regressors or outputs; expected finite data");
  // Unit-norm columns: the rank decision and the pivoting see every regressor on the same scale.
  Eigen::VectorXd scale = x.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < p; ++j) {
    if (!(scale(j) > 0.0)) {
      const std::string nm = static_cast<std::size_t>(j) < names.size() ? "'" + names[static_cast<std::size_t>(j)] + "'" : "column " + std::to_string(j);
      throw InputError("data", "rank-deficient regressors: " + nm +
                                   " is identically zero; expected an input that excites every term");
    }
  }
  const Eigen::MatrixXd xs = x * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(xs);
  qr.setThreshold(options.rank_tolerance);
  if (qr.rank() < p) {
    const Eigen::Index dep = qr.colsPermutation().indices()(qr.rank());
    const std::string nm = static_cast<std::size_t>(dep) < names.size() ? "'" + names[static_cast<std::size_t>(dep)] + "'"
                                                                       : "column " + std::to_string(dep);
    throw InputError("data", "rank-deficient regressors (rank " + std::to_string(qr.rank()) + " of " +
                                 std::to_string(p) + "): " + nm +
                                 " is a linear combination of the others; expected an input that excites every "
                                 "term (e.g. an APRBS over several levels) and no duplicated terms");
  }
  LeastSquaresFit f;
  const Eigen::VectorXd ts = qr.solve(y);
  f.theta = ts.cwiseQuotient(scale);
  f.residuals = y - x * f.theta;
  f.rss = f.residuals.squaredNorm();
  f.rows = static_cast<std::size_t>(n);
  f.dof = static_cast<std::size_t>(n - p);
  f.sigma2 = f.rss / static_cast<double>(f.dof);
  // (XsᵀXs)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ with R the leading p × p block; then undo the column scaling.
  const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(p, p).template triangularView<Eigen::Upper>();
  const Eigen::MatrixXd rinv = r.template triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd inner = rinv * rinv.transpose();
  const auto& perm = qr.colsPermutation();
  const Eigen::MatrixXd cov_s = perm * inner * perm.transpose();
  f.covariance = f.sigma2 * scale.cwiseInverse().asDiagonal() * cov_s * scale.cwiseInverse().asDiagonal();
  f.std_error = f.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  f.t975 = student_t_quantile(0.975, static_cast<double>(f.dof));
  f.ci95 = f.t975 * f.std_error;
  return f;
}

}  // namespace stc::control
