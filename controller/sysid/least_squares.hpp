#pragma once
// Linear least squares for identification: min ‖y − X θ‖ by column-pivoted Householder QR of the
// column-scaled regressor matrix (never the normal equations, docs/notes.md), with rank detection that names the
// dependent regressor, and the classical parameter statistics: σ̂² = eᵀe / (N − p) (Eq 5.8),
// Cov θ̂ = σ̂² (XᵀX)⁻¹ computed from R (no XᵀX is formed), and 95 % intervals θ̂ ± t(0.975, N − p) · se.
// The intervals assume white, homoscedastic equation errors (true for ARX data generated with white equation
// noise; optimistic for coloured residuals — check the residual autocorrelation).
#include <Eigen/Dense>
#include <cstddef>
#include <string>
#include <vector>

namespace stc::control {

struct LeastSquaresOptions {
  /// A pivot |R_jj| ≤ rank_tolerance · |R_11| of the unit-norm-column matrix marks a dependent column: the
  /// regressors' condition number would exceed 1e10 and the parameters would carry no information.
  double rank_tolerance = 1e-10;
};

struct LeastSquaresFit {
  Eigen::VectorXd theta;       ///< estimates, in the columns' order
  Eigen::VectorXd residuals;   ///< y − X θ
  Eigen::MatrixXd covariance;  ///< σ̂² (XᵀX)⁻¹
  Eigen::VectorXd std_error;   ///< sqrt(diag covariance)
  Eigen::VectorXd ci95;        ///< half-widths of the 95 % intervals: t(0.975, dof) · std_error
  double rss = 0.0;            ///< eᵀe
  double sigma2 = 0.0;         ///< eᵀe / dof
  double t975 = 0.0;           ///< the Student-t quantile used
  std::size_t rows = 0;
  std::size_t dof = 0;  ///< rows − columns
};

/// Solves min ‖y − X θ‖. `names` (one per column, or empty) name a dependent column in the error. Throws
/// InputError("data", …) for no more rows than columns, non-finite entries, or a rank-deficient X.
LeastSquaresFit least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                              const std::vector<std::string>& names = {}, const LeastSquaresOptions& options = {});

/// The p-quantile of Student's t with `dof` degrees of freedom (0 < p < 1, dof ≥ 1): bisection on the CDF
/// written with the regularised incomplete beta function (continued fraction), to ~1e-12.
double student_t_quantile(double p, double dof);

}  // namespace stc::control
