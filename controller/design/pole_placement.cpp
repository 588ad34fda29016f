// Ackermann pole placement and, by duality, the observer gain (controller/design/pole_placement.hpp): φ(A) by Horner
// and e_n 𝒞⁻¹ by an LU solve of 𝒞ᵀ, no explicit inverse; an uncontrollable or unobservable model is an InputError.
#include "controller/design/pole_placement.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {

std::vector<double> polynomial_from_roots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (const auto& r : roots) {
    c.push_back(0.0);
    for (std::size_t k = c.size() - 1; k > 0; --k) c[k] -= r * c[k - 1];
  }
  std::vector<double> out(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (std::fabs(c[k].imag()) > 1e-9 * (1.0 + std::abs(c[k])))
      throw InputError("poles", "complex poles must come in conjugate pairs");
    out[k] = c[k].real();
  }
  return out;
}

Eigen::RowVectorXd ackermann(const StateSpace& sys, const std::vector<std::complex<double>>& poles) {
  const Eigen::Index n = sys.order();
  std::vector<std::complex<double>> p = poles;
  if (p.empty()) p.assign(static_cast<std::size_t>(n), 0.0);
  if (static_cast<Eigen::Index>(p.size()) != n)
    throw InputError("poles", std::to_string(p.size()) + " poles for a model of order " + std::to_string(n) +
                                  "; expected one per state");
  const Eigen::MatrixXd ctrb = controllability_matrix(sys);
  const double cond = condition_number(ctrb);
  if (!(cond < 1e12))
    throw InputError("model", "the model is not controllable (condition number of [B, AB, ...] " +
                                  std::to_string(cond) + "); expected a controllable pair (A, B)");
  const std::vector<double> phi = polynomial_from_roots(p);  // [1, c_{n-1}, …, c_0]
  // φ(A) by Horner.
  Eigen::MatrixXd phi_a = Eigen::MatrixXd::Identity(n, n);
  for (std::size_t k = 1; k < phi.size(); ++k) phi_a = sys.a * phi_a + phi[k] * Eigen::MatrixXd::Identity(n, n);
  Eigen::RowVectorXd en = Eigen::RowVectorXd::Zero(n);
  en(n - 1) = 1.0;
  // en 𝒞⁻¹ by solving 𝒞ᵀ w = enᵀ (no explicit inverse).
  const Eigen::VectorXd w = ctrb.transpose().fullPivLu().solve(en.transpose());
  return w.transpose() * phi_a;
}

Eigen::VectorXd observer_gain(const StateSpace& sys, const std::vector<std::complex<double>>& poles) {
  StateSpace dual;
  dual.a = sys.a.transpose();
  dual.b = sys.c.transpose();
  dual.c = sys.b.transpose();
  try {
    return ackermann(dual, poles).transpose();
  } catch (const InputError& e) {
    if (e.param() != "model") throw;
    throw InputError("model", "the model is not observable from its output; expected an observable pair (A, C)");
  }
}

}  // namespace stc::control
