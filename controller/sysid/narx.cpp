// NARX models, their stacked-regressor fit and their predictions (controller/sysid/narx.hpp): the h-step prediction
// runs the model on from each origin in a scratch history, restored to the measurements after each sample; the poles
// are the eigenvalues of the output lags' companion matrix.
#include "controller/sysid/narx.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/error.hpp"

namespace stc::control {

NarxModel::NarxModel(std::vector<Term> terms, std::vector<double> coefficients)
    : terms_(std::move(terms)), theta_(std::move(coefficients)), max_lag_(control::max_lag(terms_)) {
  if (terms_.empty()) throw InputError("terms", "is empty; expected at least one term");
  if (theta_.size() != terms_.size())
    throw InputError("coefficients", std::to_string(theta_.size()) + " coefficients for " +
                                         std::to_string(terms_.size()) + " terms; expected one per term");
  for (double c : theta_) require_param(std::isfinite(c), "coefficients", c, "finite coefficients");
}

bool NarxModel::linear() const {
  return std::all_of(terms_.begin(), terms_.end(), [](const Term& t) { return t.linear(); });
}

double NarxModel::predict_at(std::span<const double> y, std::span<const double> u, std::size_t k) const {
  double acc = 0.0;
  for (std::size_t j = 0; j < terms_.size(); ++j) acc += theta_[j] * terms_[j].value(y, u, k);
  return acc;
}

Prediction NarxModel::predict(std::span<const double> y, std::span<const double> u, std::size_t horizon) const {
  if (u.size() != y.size())
    throw InputError("data", std::to_string(u.size()) + " input samples for " + std::to_string(y.size()) +
                                 " output samples; expected equal lengths");
  const auto ml = static_cast<std::size_t>(max_lag_);
  if (y.size() <= ml)
    throw InputError("data", "too short: " + std::to_string(y.size()) + " samples for a model with lag " +
                                 std::to_string(ml) + "; expected more");
  Prediction p;
  p.horizon = horizon;
  p.first = ml;
  p.y.assign(y.begin(), y.end());
  if (horizon == 0) {
    p.y = simulate(u, y.subspan(0, ml));
    return p;
  }
  if (horizon == 1) {
    for (std::size_t k = ml; k < y.size(); ++k) p.y[k] = predict_at(y, u, k);
    return p;
  }
  // ŷ(k | k − h): a scratch history holding the measured outputs up to k − h and predictions after it.
  // Predictions need lags back to k − h + 1 − ml, so the first predicted sample is ml + h − 1.
  p.first = ml + horizon - 1;
  std::vector<double> hist(y.begin(), y.end());
  for (std::size_t k = p.first; k < y.size(); ++k) {
    const std::size_t origin = k - horizon;  // the last measured output used
    for (std::size_t j = origin + 1; j <= k; ++j) hist[j] = predict_at(hist, u, j);
    p.y[k] = hist[k];
    // Restore the measured values that the next origin (origin + 1) relies on.
    for (std::size_t j = origin + 1; j <= k; ++j) hist[j] = y[j];
  }
  return p;
}

std::vector<double> NarxModel::simulate(std::span<const double> u, std::span<const double> y_init) const {
  const auto ml = static_cast<std::size_t>(max_lag_);
  if (y_init.size() != ml)
    throw InputError("initial_outputs", std::to_string(y_init.size()) + " values; expected " + std::to_string(ml) +
                                            " (the model's largest lag)");
  if (u.size() < ml) throw InputError("data", "too short: fewer input samples than the model's largest lag");
  std::vector<double> out(u.size());
  std::copy(y_init.begin(), y_init.end(), out.begin());
  for (std::size_t k = ml; k < u.size(); ++k) out[k] = predict_at(out, u, k);
  return out;
}

std::vector<std::complex<double>> NarxModel::poles() const {
  if (!linear()) throw InputError("model", "has nonlinear terms; expected a linear (ARX) model for poles");
  int na = 0;
  for (const auto& t : terms_)
    if (t.factors()[0].signal == Signal::output) na = std::max(na, t.factors()[0].lag);
  if (na == 0) return {};
  std::vector<double> a(static_cast<std::size_t>(na), 0.0);
  for (std::size_t j = 0; j < terms_.size(); ++j) {
    const auto& f = terms_[j].factors()[0];
    if (f.signal == Signal::output) a[static_cast<std::size_t>(f.lag - 1)] += theta_[j];
  }
  // Companion matrix of z^na − a1 z^(na−1) − … − a_na.
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(na, na);
  for (int i = 0; i < na; ++i) c(0, i) = a[static_cast<std::size_t>(i)];
  for (int i = 1; i < na; ++i) c(i, i - 1) = 1.0;
  Eigen::EigenSolver<Eigen::MatrixXd> es(c, false);
  std::vector<std::complex<double>> r(es.eigenvalues().data(), es.eigenvalues().data() + na);
  std::stable_sort(r.begin(), r.end(), [](auto x, auto y) { return std::abs(x) > std::abs(y); });
  return r;
}

double NarxModel::dominant_pole_magnitude() const {
  const auto p = poles();
  return p.empty() ? 0.0 : std::abs(p.front());
}

double NarxModel::dc_gain() const {
  if (!linear()) throw InputError("model", "has nonlinear terms; expected a linear (ARX) model for a DC gain");
  double sa = 0.0, sb = 0.0;
  for (std::size_t j = 0; j < terms_.size(); ++j)
    (terms_[j].factors()[0].signal == Signal::output ? sa : sb) += theta_[j];
  if (sa == 1.0) return std::numeric_limits<double>::infinity();
  return sb / (1.0 - sa);
}

void stacked_regressors(const std::vector<Term>& terms, std::span<const IoRecord> data, int first_lag,
                        Eigen::MatrixXd& x, Eigen::VectorXd& y) {
  if (data.empty()) throw InputError("data", "no records; expected at least one");
  const auto first = static_cast<std::size_t>(std::max(first_lag, max_lag(terms)));
  Eigen::Index rows = 0;
  for (const auto& d : data) {
    if (d.u.size() != d.y.size())
      throw InputError("data", std::to_string(d.u.size()) + " input samples for " + std::to_string(d.y.size()) +
                                   " output samples; expected equal lengths");
    for (std::size_t i = 0; i < d.u.size(); ++i)
      if (!std::isfinite(d.u[i]) || !std::isfinite(d.y[i]))
        throw InputError("data", "NaN or inf at sample " + std::to_string(i) + "; expected finite data");
    if (d.y.size() > first) rows += static_cast<Eigen::Index>(d.y.size() - first);
  }
  x.resize(rows, static_cast<Eigen::Index>(terms.size()));
  y.resize(rows);
  Eigen::Index r0 = 0;
  for (const auto& d : data) {
    if (d.y.size() <= first) continue;
    const Eigen::MatrixXd xi = regressor_matrix(terms, d.y, d.u, first);
    x.middleRows(r0, xi.rows()) = xi;
    for (Eigen::Index r = 0; r < xi.rows(); ++r) y(r0 + r) = d.y[first + static_cast<std::size_t>(r)];
    r0 += xi.rows();
  }
}

NarxFit fit_narx(const std::vector<Term>& terms, std::span<const IoRecord> data, const LeastSquaresOptions& options) {
  if (terms.empty()) throw InputError("terms", "is empty; expected at least one term");
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  stacked_regressors(terms, data, 0, x, y);
  LeastSquaresFit ls = least_squares(x, y, term_names(terms), options);
  std::vector<double> th(ls.theta.data(), ls.theta.data() + ls.theta.size());
  return {NarxModel(terms, std::move(th)), std::move(ls)};
}

NarxFit fit_arx(const ArxOrders& orders, std::span<const IoRecord> data, const LeastSquaresOptions& options) {
  return fit_narx(arx_terms(orders), data, options);
}

}  // namespace stc::control
