// Transfer-function discretisation (controller/sysid/transfer_function.hpp holds the method): ZOH through one matrix
// exponential and two characteristic polynomials, Tustin by substitution in the polynomials, dead time as whole
// samples, and a discrete transfer function as an ARX difference equation.
#include "controller/sysid/transfer_function.hpp"

#include <cmath>
#include <complex>
#include <string>

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/error.hpp"

namespace stc::control {
namespace {

std::vector<double> trim_leading(std::vector<double> p) {
  std::size_t i = 0;
  while (i + 1 < p.size() && p[i] == 0.0) ++i;
  return std::vector<double>(p.begin() + static_cast<std::ptrdiff_t>(i), p.end());
}

std::vector<double> poly_mul(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

std::vector<double> charpoly(const Eigen::MatrixXd& m) {
  if (m.rows() == 0) return {1.0};
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
  std::vector<std::complex<double>> r(es.eigenvalues().data(), es.eigenvalues().data() + m.rows());
  return poly_from_roots(r);
}

}  // namespace

std::vector<double> poly_from_roots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (const auto& r : roots) {
    std::vector<std::complex<double>> n(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      n[i] += c[i];
      n[i + 1] -= r * c[i];
    }
    c = std::move(n);
  }
  std::vector<double> out;
  for (const auto& v : c) out.push_back(v.real());
  return out;
}

DiscreteTf c2d(const ContinuousTf& g, double t, Discretisation method) {
  require_param(std::isfinite(t) && t > 0.0, "sample_time_s", t, "a finite sample_time_s > 0");
  if (g.den.empty() || g.num.empty()) throw InputError("transfer_function", "is empty; expected num and den");
  for (double v : g.num) require_param(std::isfinite(v), "transfer_function", v, "finite coefficients");
  for (double v : g.den) require_param(std::isfinite(v), "transfer_function", v, "finite coefficients");
  const std::vector<double> den = trim_leading(g.den);
  std::vector<double> num = trim_leading(g.num);
  if (den[0] == 0.0) throw InputError("transfer_function", "has a zero denominator; expected a non-zero one");
  if (num.size() > den.size())
    throw InputError("transfer_function", "is improper (deg num > deg den); expected a proper transfer function");
  require_param(std::isfinite(g.delay_s) && g.delay_s >= 0.0, "delay_s", g.delay_s, "delay_s >= 0");
  const double dn = g.delay_s / t;
  if (std::fabs(dn - std::round(dn)) > 1e-9 * std::max(1.0, dn))
    throw_out_of_range("delay_s", g.delay_s, "a whole number of sample periods (dead time as whole samples)");
  const std::size_t n = den.size() - 1;
  // Monic, numerator padded to the denominator's length: num = [d0, n1, …, nn] over [1, a1, …, an].
  const double lead = den[0];
  std::vector<double> a(n + 1), b(n + 1, 0.0);
  for (std::size_t i = 0; i <= n; ++i) a[i] = den[i] / lead;
  for (std::size_t i = 0; i < num.size(); ++i) b[n + 1 - num.size() + i] = num[i] / lead;
  DiscreteTf d;
  d.sample_time_s = t;
  d.delay_samples = static_cast<std::size_t>(std::llround(dn));
  if (n == 0) {
    d.num = {b[0]};
    d.den = {1.0};
    return d;
  }
  if (method == Discretisation::zoh) {
    // Controllable canonical form: x' = A x + B u, y = C x + D u.
    const auto ni = static_cast<Eigen::Index>(n);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(ni + 1, ni + 1);
    for (Eigen::Index j = 0; j < ni; ++j) m(0, j) = -a[static_cast<std::size_t>(j) + 1];
    for (Eigen::Index i = 1; i < ni; ++i) m(i, i - 1) = 1.0;
    m(0, ni) = 1.0;  // B = e1
    const double dd = b[0];
    Eigen::RowVectorXd c(ni);
    for (Eigen::Index j = 0; j < ni; ++j) c(j) = b[static_cast<std::size_t>(j) + 1] - a[static_cast<std::size_t>(j) + 1] * dd;
    const Eigen::MatrixXd e = (m * t).exp();
    const Eigen::MatrixXd phi = e.topLeftCorner(ni, ni);
    const Eigen::VectorXd gam = e.topRightCorner(ni, 1);
    const std::vector<double> p0 = charpoly(phi);
    const std::vector<double> p1 = charpoly(phi - gam * c);
    d.den = p0;
    d.num.resize(n + 1);
    for (std::size_t i = 0; i <= n; ++i) d.num[i] = p1[i] - p0[i] + dd * p0[i];
    d.num[0] = dd;  // exactly: the leading terms cancel
    return d;
  }
  // Tustin: G(z) = Σ b_i (2/T)^{n−i} (z − 1)^{n−i} (z + 1)^i / Σ a_i (…) — multiply through by (z + 1)^n.
  std::vector<double> nz(n + 1, 0.0), dz(n + 1, 0.0);
  for (std::size_t i = 0; i <= n; ++i) {
    std::vector<double> term{1.0};
    const std::size_t sp = n - i;  // power of s
    for (std::size_t k = 0; k < sp; ++k) term = poly_mul(term, {2.0 / t, -2.0 / t});
    for (std::size_t k = 0; k < i; ++k) term = poly_mul(term, {1.0, 1.0});
    for (std::size_t k = 0; k <= n; ++k) {
      nz[k] += b[i] * term[k];
      dz[k] += a[i] * term[k];
    }
  }
  const double l = dz[0];
  for (std::size_t k = 0; k <= n; ++k) {
    nz[k] /= l;
    dz[k] /= l;
  }
  d.num = nz;
  d.den = dz;
  return d;
}

NarxModel to_difference_equation(const DiscreteTf& g) {
  if (g.den.empty() || g.den[0] != 1.0) throw InputError("transfer_function", "expected a monic denominator");
  if (g.num.size() != g.den.size()) throw InputError("transfer_function", "expected num as long as den");
  const std::size_t n = g.den.size() - 1;
  std::vector<Term> terms;
  std::vector<double> coef;
  for (std::size_t i = 1; i <= n; ++i) {
    terms.emplace_back(std::vector<Factor>{{Signal::output, static_cast<int>(i), 1}});
    coef.push_back(-g.den[i]);
  }
  std::size_t first = 0;
  while (first < n && g.num[first] == 0.0) ++first;
  for (std::size_t i = first; i <= n; ++i) {
    terms.emplace_back(std::vector<Factor>{{Signal::input, static_cast<int>(i + g.delay_samples), 1}});
    coef.push_back(g.num[i]);
  }
  return NarxModel(std::move(terms), std::move(coef));
}

}  // namespace stc::control
