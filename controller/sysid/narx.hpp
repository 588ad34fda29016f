#pragma once
// Polynomial NARX models linear in the parameters, y(k) = Σ θ_j term_j(k) (ARX the special case of linear
// terms), their least-squares fit on one or several records (Eq 5.3's stacked regressors: runs 5.9–5.11 were
// combined), and prediction:
//  - one-step: every lag from the measured output (the rig's real-time use, Fig 5.2; Tables 5.5–5.11);
//  - k-step (horizon h): ŷ(k | k − h) — the model run forward h steps from the measured outputs up to k − h,
//    with the measured inputs throughout (h = 1 is one-step);
//  - free run (simulation, infinite horizon): only the inputs and explicit initial outputs, as the
//    dissertation's simulations seeded with measured values (Fig 5.1; Tables 5.3, 5.4, 5.10).
#include <Eigen/Dense>
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "controller/sysid/least_squares.hpp"
#include "controller/sysid/terms.hpp"

namespace stc::control {

/// One input/output record (equal lengths, uniformly sampled).
struct IoRecord {
  std::vector<double> u;
  std::vector<double> y;
};

/// A prediction over a record: y[k] for k ≥ first is predicted, y[k] for k < first is the measured seed.
struct Prediction {
  std::vector<double> y;
  std::size_t first = 0;
  std::size_t horizon = 1;  ///< 1 one-step, h k-step, 0 free run (infinite)
};

class NarxModel {
 public:
  /// Throws InputError for no terms, a coefficient count different from the term count, non-finite values.
  NarxModel(std::vector<Term> terms, std::vector<double> coefficients);

  const std::vector<Term>& terms() const { return terms_; }
  const std::vector<double>& coefficients() const { return theta_; }
  int max_lag() const { return max_lag_; }
  bool linear() const;  ///< every term linear (an ARX model, possibly with gaps in its lags)

  /// y(k) from the histories y[k − i], u[k − j] (k ≥ max_lag()).
  double predict_at(std::span<const double> y, std::span<const double> u, std::size_t k) const;
  /// horizon 1: one-step; h > 1: k-step; 0: free run seeded with the first max_lag() measured outputs.
  Prediction predict(std::span<const double> y, std::span<const double> u, std::size_t horizon) const;
  /// Free run from explicit initial outputs y_init = [y(0) … y(max_lag − 1)]; returns y for the whole input.
  std::vector<double> simulate(std::span<const double> u, std::span<const double> y_init) const;

  // Linear models only (InputError otherwise):
  /// A(z) = z^na − a1 z^(na−1) − … with y(k) = Σ a_i y(k−i) + …: its roots, largest magnitude first.
  std::vector<std::complex<double>> poles() const;
  double dominant_pole_magnitude() const;
  double dc_gain() const;  ///< Σ b / (1 − Σ a); inf for a pole at 1

 private:
  std::vector<Term> terms_;
  std::vector<double> theta_;
  int max_lag_;
};

struct NarxFit {
  NarxModel model;
  LeastSquaresFit ls;
};

/// Least squares over the stacked regressors of every record (rows k ≥ max lag of each).
NarxFit fit_narx(const std::vector<Term>& terms, std::span<const IoRecord> data,
                 const LeastSquaresOptions& options = {});
NarxFit fit_arx(const ArxOrders& orders, std::span<const IoRecord> data, const LeastSquaresOptions& options = {});
/// The stacked regression problem itself (for FROLS and tests).
void stacked_regressors(const std::vector<Term>& terms, std::span<const IoRecord> data, int first_lag,
                        Eigen::MatrixXd& x, Eigen::VectorXd& y);

}  // namespace stc::control
