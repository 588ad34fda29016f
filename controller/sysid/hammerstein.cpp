// Hammerstein estimation (controller/sysid/hammerstein.hpp holds the method): the two-stage fit on a centred, scaled
// input, Θ's rank-1 SVD factor normalised to unit DC gain, or the direct static regression; then the dynamic part on
// u_NL = f(v), an ARX's DC gain moved into f, and the inverse regressed on (u_NL, v).
#include "controller/sysid/hammerstein.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/SVD>

#include "core/error.hpp"

namespace stc::control {

HammersteinModel::HammersteinModel(StaticPolynomial forward, StaticPolynomial inverse, NarxModel dynamic)
    : forward_(std::move(forward)), inverse_(std::move(inverse)), dynamic_(std::move(dynamic)) {}

Prediction HammersteinModel::predict(std::span<const double> y, std::span<const double> v, std::size_t horizon) const {
  const auto u = forward_(v);
  return dynamic_.predict(y, u, horizon);
}

std::vector<double> HammersteinModel::simulate(std::span<const double> v, std::span<const double> y_init) const {
  const auto u = forward_(v);
  return dynamic_.simulate(u, y_init);
}

namespace {

/// The two-stage estimate of f (raw ascending coefficients), unit DC gain of the linear part.
std::vector<double> two_stage_static(std::span<const IoRecord> data, const ArxOrders& o, int order, double& rank1) {
  require_param(order >= 1 && order <= 10, "static_order", order, "1 <= static_order <= 10");
  // Scale the input for conditioning: z = (v − m)/s; f is found in z and converted back.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& d : data)
    for (double v : d.u) {
      if (!std::isfinite(v)) throw InputError("data", "NaN or inf in the input; expected finite data");
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(hi > lo))
    throw InputError("data", "the input is constant (" + std::to_string(lo) +
                                 "); expected an input that varies over the static map's range (e.g. an APRBS)");
  const double m = 0.5 * (lo + hi), s = 0.5 * (hi - lo);
  // Terms: y(k−1..na), then for each power p and input lag j the column z^p(k−nk−j+1), then the constant.
  // The powers enter as separate "inputs": build the regressors by hand over the stacked records.
  const int ml = std::max({1, o.na, o.nk + o.nb - 1});
  Eigen::Index rows = 0;
  for (const auto& d : data) {
    if (d.u.size() != d.y.size())
      throw InputError("data", "input and output lengths differ; expected equal lengths");
    if (d.y.size() > static_cast<std::size_t>(ml)) rows += static_cast<Eigen::Index>(d.y.size()) - ml;
  }
  const Eigen::Index cols = o.na + static_cast<Eigen::Index>(o.nb) * order + 1;
  Eigen::MatrixXd x(rows, cols);
  Eigen::VectorXd y(rows);
  std::vector<std::string> names;
  for (int i = 1; i <= o.na; ++i) names.push_back("y(k-" + std::to_string(i) + ")");
  for (int p = 1; p <= order; ++p)
    for (int j = 0; j < o.nb; ++j) names.push_back("u(k-" + std::to_string(o.nk + j) + ")" + (p > 1 ? "^" + std::to_string(p) : ""));
  names.push_back("1");
  Eigen::Index r = 0;
  for (const auto& d : data) {
    for (std::size_t k = static_cast<std::size_t>(ml); k < d.y.size(); ++k, ++r) {
      if (!std::isfinite(d.y[k])) throw InputError("data", "NaN or inf in the output; expected finite data");
      Eigen::Index c = 0;
      for (int i = 1; i <= o.na; ++i) x(r, c++) = d.y[k - static_cast<std::size_t>(i)];
      for (int p = 1; p <= order; ++p)
        for (int j = 0; j < o.nb; ++j) x(r, c++) = std::pow((d.u[k - static_cast<std::size_t>(o.nk + j)] - m) / s, p);
      x(r, c++) = 1.0;
      y(r) = d.y[k];
    }
  }
  const LeastSquaresFit ls = least_squares(x, y, names);
  double sum_a = 0.0;
  for (int i = 0; i < o.na; ++i) sum_a += ls.theta(i);
  Eigen::MatrixXd theta(o.nb, order);  // Θ_jp = b_j c_p
  for (int p = 0; p < order; ++p)
    for (int j = 0; j < o.nb; ++j) theta(j, p) = ls.theta(o.na + p * o.nb + j);
  const double d0 = ls.theta(cols - 1);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(theta, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  rank1 = sv.norm() > 0.0 ? sv(0) / sv.norm() : 0.0;
  Eigen::VectorXd b = svd.matrixU().col(0);
  Eigen::VectorXd c = sv(0) * svd.matrixV().col(0);
  const double sb = b.sum();
  if (!(std::fabs(sb) > 1e-12 * b.norm()))
    throw InputError("data", "the first-stage input coefficients sum to zero (no DC gain); expected an input "
                             "that moves the output in steady state");
  // Normalise B(1)/A(1) = 1: b ← b/g, c ← c·g with g = Σb / (1 − Σa).
  const double g = sb / (1.0 - sum_a);
  b /= g;
  c *= g;
  // f(z) = c0 + Σ c_p z^p with Σ_j b_j c0 = d0.
  std::vector<double> scaled(static_cast<std::size_t>(order) + 1);
  scaled[0] = d0 / b.sum();
  for (int p = 0; p < order; ++p) scaled[static_cast<std::size_t>(p) + 1] = c(p);
  return unscale_coefficients(scaled, m, s);
}

}  // namespace

HammersteinFit fit_hammerstein(std::span<const IoRecord> data, const HammersteinOptions& options) {
  if (data.empty()) throw InputError("data", "no records; expected at least one");
  validate(options.orders);  // before the two-stage regressors are sized by them
  require_param(options.inverse_order >= 0 && options.inverse_order <= 10, "inverse_order", options.inverse_order,
                "0 <= inverse_order <= 10");
  double rank1 = 1.0;
  std::optional<PolynomialFit> reg;
  StaticPolynomial f;
  if (options.method == StaticMethod::two_stage) {
    f = StaticPolynomial(two_stage_static(data, options.orders, options.static_order, rank1));
  } else {
    std::vector<double> v, w;
    for (const auto& d : data) {
      v.insert(v.end(), d.u.begin(), d.u.end());
      w.insert(w.end(), d.y.begin(), d.y.end());
    }
    reg = fit_polynomial(v, w, options.static_order);
    f = reg->polynomial;
  }
  std::vector<IoRecord> mapped;
  std::vector<double> all_v, all_unl;
  for (const auto& d : data) {
    IoRecord r{f(d.u), d.y};
    all_v.insert(all_v.end(), d.u.begin(), d.u.end());
    all_unl.insert(all_unl.end(), r.u.begin(), r.u.end());
    mapped.push_back(std::move(r));
  }
  NarxFit dyn = options.terms.empty() ? fit_arx(options.orders, mapped) : fit_narx(options.terms, mapped);
  if (dyn.model.linear()) {
    // The regressed ARX's DC gain g differs slightly from the first stage's 1 when the system is not exactly
    // Hammerstein: move g into f (f ← g f, b ← b / g) so that u_NL stays the steady-state output. One-step
    // predictions are unchanged.
    const double g = dyn.model.dc_gain();
    if (std::isfinite(g) && std::fabs(g) > 1e-9) {
      std::vector<double> fc = f.coefficients();
      for (auto& c : fc) c *= g;
      f = StaticPolynomial(fc);
      std::vector<double> th = dyn.model.coefficients();
      Eigen::VectorXd s = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(th.size()));
      for (std::size_t j = 0; j < th.size(); ++j)
        if (dyn.model.terms()[j].factors()[0].signal == Signal::input) s(static_cast<Eigen::Index>(j)) = 1.0 / g;
      for (std::size_t j = 0; j < th.size(); ++j) th[j] *= s(static_cast<Eigen::Index>(j));
      dyn.ls.theta = dyn.ls.theta.cwiseProduct(s);
      dyn.ls.covariance = s.asDiagonal() * dyn.ls.covariance * s.asDiagonal();
      dyn.ls.std_error = dyn.ls.std_error.cwiseProduct(s.cwiseAbs());
      dyn.ls.ci95 = dyn.ls.ci95.cwiseProduct(s.cwiseAbs());
      dyn.model = NarxModel(dyn.model.terms(), std::move(th));
      all_unl.clear();
      for (const auto& d : data) {
        const auto m = f(d.u);
        all_unl.insert(all_unl.end(), m.begin(), m.end());
      }
    }
  }
  PolynomialFit inv = fit_polynomial(all_unl, all_v, options.inverse_order);
  HammersteinModel model(f, inv.polynomial, dyn.model);
  return HammersteinFit{std::move(model), std::move(dyn), std::move(inv), std::move(reg), rank1};
}

}  // namespace stc::control
