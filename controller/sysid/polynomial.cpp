// Static polynomial maps (controller/sysid/polynomial.hpp): Horner evaluation and derivative, the least-squares fit in
// the centred, scaled variable z = (v − m)/s, and the binomial expansion that turns it back into raw coefficients.
#include "controller/sysid/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {

StaticPolynomial::StaticPolynomial(std::vector<double> ascending) : c_(std::move(ascending)) {
  if (c_.empty()) throw InputError("coefficients", "is empty; expected at least c0");
  for (double c : c_) require_param(std::isfinite(c), "coefficients", c, "finite coefficients");
}

double StaticPolynomial::operator()(double v) const {
  double acc = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) acc = acc * v + *it;
  return acc;
}

std::vector<double> StaticPolynomial::operator()(std::span<const double> v) const {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = (*this)(v[i]);
  return out;
}

double StaticPolynomial::derivative(double v) const {
  double acc = 0.0;
  for (std::size_t i = c_.size(); i-- > 1;) acc = acc * v + static_cast<double>(i) * c_[i];
  return acc;
}

std::vector<double> unscale_coefficients(std::span<const double> scaled, double center, double scale) {
  // p(z) = Σ a_i ((v − m)/s)^i; expand each power with the binomial theorem.
  const std::size_t n = scaled.size();
  std::vector<double> raw(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double ai = scaled[i] / std::pow(scale, static_cast<double>(i));
    double binom = 1.0;  // C(i, j)
    for (std::size_t j = 0; j <= i; ++j) {
      raw[j] += ai * binom * std::pow(-center, static_cast<double>(i - j));
      binom = binom * static_cast<double>(i - j) / static_cast<double>(j + 1);
    }
  }
  return raw;
}

PolynomialFit fit_polynomial(std::span<const double> v, std::span<const double> w, int order) {
  require_param(order >= 0 && order <= 10, "static_order", order, "0 <= order <= 10");
  if (v.size() != w.size())
    throw InputError("data", std::to_string(v.size()) + " inputs for " + std::to_string(w.size()) +
                                 " outputs; expected equal lengths");
  const auto p = static_cast<std::size_t>(order) + 1;
  if (v.size() <= p)
    throw InputError("data", "too short: " + std::to_string(v.size()) + " samples for a polynomial of order " +
                                 std::to_string(order) + "; expected more than " + std::to_string(p));
  PolynomialFit f;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  f.input_min = *lo;
  f.input_max = *hi;
  if (!std::isfinite(f.input_min) || !std::isfinite(f.input_max))
    throw InputError("data", "non-finite input (NaN or inf); expected finite data");
  f.center = 0.5 * (f.input_min + f.input_max);
  f.scale = 0.5 * (f.input_max - f.input_min);
  if (!(f.scale > 0.0)) f.scale = 1.0;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(p));
  Eigen::VectorXd y(static_cast<Eigen::Index>(v.size()));
  std::vector<std::string> names;
  for (std::size_t j = 0; j < p; ++j) names.push_back(j == 0 ? "1" : "v^" + std::to_string(j));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double z = (v[i] - f.center) / f.scale;
    double zp = 1.0;
    for (std::size_t j = 0; j < p; ++j, zp *= z) x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = zp;
    y(static_cast<Eigen::Index>(i)) = w[i];
  }
  f.ls = least_squares(x, y, names);
  const std::vector<double> a(f.ls.theta.data(), f.ls.theta.data() + f.ls.theta.size());
  f.polynomial = StaticPolynomial(unscale_coefficients(a, f.center, f.scale));
  f.e_rms = std::sqrt(f.ls.rss / static_cast<double>(v.size()));
  return f;
}

}  // namespace stc::control
