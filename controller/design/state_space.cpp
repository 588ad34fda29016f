// The state-space builders and checks of controller/design/state_space.hpp: the ARX companion form, the series
// connection, an input delay as shift registers, the controllability and observability matrices, the SVD condition
// number and the characteristic polynomial by Faddeev–LeVerrier.
#include "controller/design/state_space.hpp"

#include <limits>

#include "core/error.hpp"

namespace stc::control {

StateSpace companion_from_arx(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::max(a.size(), b.size());
  if (n == 0) throw InputError("model", "an ARX model with no coefficients; expected at least one lag");
  StateSpace s;
  const auto ni = static_cast<Eigen::Index>(n);
  s.a = Eigen::MatrixXd::Zero(ni, ni);
  for (Eigen::Index i = 0; i + 1 < ni; ++i) s.a(i, i + 1) = 1.0;
  for (std::size_t i = 0; i < a.size(); ++i) s.a(ni - 1, ni - 1 - static_cast<Eigen::Index>(i)) = a[i];
  s.b = Eigen::VectorXd::Zero(ni);
  s.b(ni - 1) = 1.0;
  s.c = Eigen::RowVectorXd::Zero(ni);
  for (std::size_t j = 0; j < b.size(); ++j) s.c(ni - 1 - static_cast<Eigen::Index>(j)) = b[j];
  return s;
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  const Eigen::Index n1 = first.order(), n2 = second.order();
  StateSpace s;
  s.a = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  s.a.topLeftCorner(n2, n2) = second.a;
  s.a.topRightCorner(n2, n1) = second.b * first.c;
  s.a.bottomRightCorner(n1, n1) = first.a;
  s.b = Eigen::VectorXd::Zero(n1 + n2);
  s.b.tail(n1) = first.b;
  s.c = Eigen::RowVectorXd::Zero(n1 + n2);
  s.c.head(n2) = second.c;
  return s;
}

StateSpace delay_input(const StateSpace& sys, int d) {
  require_param(d >= 0 && d <= 1000, "delay_samples", d, "0 <= delay_samples <= 1000");
  if (d == 0) return sys;
  const Eigen::Index n = sys.order();
  StateSpace s;
  // States: [x; w_1 … w_d], w_d = u(k−1) … w_1 = u(k−d): x(k+1) = A x + B w_1, w_i(k+1) = w_{i+1}, w_d(k+1) = u.
  s.a = Eigen::MatrixXd::Zero(n + d, n + d);
  s.a.topLeftCorner(n, n) = sys.a;
  s.a.block(0, n, n, 1) = sys.b;
  for (int i = 0; i + 1 < d; ++i) s.a(n + i, n + i + 1) = 1.0;
  s.b = Eigen::VectorXd::Zero(n + d);
  s.b(n + d - 1) = 1.0;
  s.c = Eigen::RowVectorXd::Zero(n + d);
  s.c.head(n) = sys.c;
  return s;
}

Eigen::MatrixXd controllability_matrix(const StateSpace& s) {
  const Eigen::Index n = s.order();
  Eigen::MatrixXd m(n, n);
  Eigen::VectorXd col = s.b;
  for (Eigen::Index k = 0; k < n; ++k) {
    m.col(k) = col;
    col = s.a * col;
  }
  return m;
}

Eigen::MatrixXd observability_matrix(const StateSpace& s) {
  const Eigen::Index n = s.order();
  Eigen::MatrixXd m(n, n);
  Eigen::RowVectorXd row = s.c;
  for (Eigen::Index k = 0; k < n; ++k) {
    m.row(k) = row;
    row = row * s.a;
  }
  return m;
}

double condition_number(const Eigen::MatrixXd& m) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const auto& sv = svd.singularValues();
  const double lo = sv(sv.size() - 1);
  return lo > 0.0 ? sv(0) / lo : std::numeric_limits<double>::infinity();
}

std::vector<double> characteristic_polynomial(const Eigen::MatrixXd& a) {
  // Faddeev–LeVerrier: M_0 = 0, c_n = 1; M_k = A M_{k−1} + c_{n−k+1} I, c_{n−k} = −tr(A M_k)/k.
  const Eigen::Index n = a.rows();
  std::vector<double> c(static_cast<std::size_t>(n) + 1, 0.0);
  c[0] = 1.0;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    m = a * m + c[static_cast<std::size_t>(k - 1)] * Eigen::MatrixXd::Identity(n, n);
    c[static_cast<std::size_t>(k)] = -(a * m).trace() / static_cast<double>(k);
  }
  return c;
}

}  // namespace stc::control
