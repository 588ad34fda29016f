// The Riccati solver and the gains built on it (controller/design/riccati.hpp): the DARE by structure-preserving
// doubling in at most 200 steps, a solution whose relative residual exceeds 1e-8 refused (no stabilising solution); the
// discrete LQR and the steady-state Kalman predictor.
#include "controller/design/riccati.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {

RiccatiSolution solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                           const Eigen::MatrixXd& r) {
  const Eigen::Index n = a.rows();
  if (a.cols() != n || b.rows() != n || q.rows() != n || q.cols() != n || r.rows() != b.cols() || r.cols() != b.cols())
    throw InputError("weights", "Q must be n x n and R m x m for an n-state, m-input model");
  if (!q.isApprox(q.transpose()) || !r.isApprox(r.transpose()))
    throw InputError("weights", "Q and R must be symmetric");
  const Eigen::LLT<Eigen::MatrixXd> r_llt(r);
  if (r_llt.info() != Eigen::Success) throw InputError("weights", "R must be positive definite");
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd ak = a, gk = b * r_llt.solve(b.transpose()), hk = q;
  RiccatiSolution sol;
  for (int it = 1; it <= 200; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(id + gk * hk);
    const Eigen::MatrixXd w_a = w.solve(ak);     // (I + G H)⁻¹ A
    const Eigen::MatrixXd w_g = w.solve(gk);     // (I + G H)⁻¹ G
    const Eigen::MatrixXd h_next = hk + ak.transpose() * hk * w_a;
    const Eigen::MatrixXd g_next = gk + ak * w_g * ak.transpose();
    ak = ak * w_a;
    const double change = (h_next - hk).norm() / std::max(h_next.norm(), 1e-300);
    hk = 0.5 * (h_next + h_next.transpose());
    gk = 0.5 * (g_next + g_next.transpose());
    sol.iterations = it;
    if (change < 1e-14) break;
  }
  sol.p = hk;
  const Eigen::MatrixXd s = r + b.transpose() * hk * b;
  const Eigen::MatrixXd res = a.transpose() * hk * a - a.transpose() * hk * b * s.ldlt().solve(b.transpose() * hk * a) + q - hk;
  sol.residual = res.norm() / std::max(hk.norm(), 1e-300);
  if (!std::isfinite(sol.residual) || sol.residual > 1e-8)
    throw InputError("model", "the Riccati equation has no stabilising solution (residual " +
                                  std::to_string(sol.residual) + "); expected a stabilisable, detectable model");
  return sol;
}

Eigen::RowVectorXd dlqr(const StateSpace& sys, const Eigen::MatrixXd& q, double r) {
  const Eigen::MatrixXd rm = Eigen::MatrixXd::Constant(1, 1, r);
  const RiccatiSolution s = solve_dare(sys.a, sys.b, q, rm);
  const double denom = r + sys.b.dot(s.p * sys.b);
  return (sys.b.transpose() * s.p * sys.a) / denom;
}

Eigen::VectorXd kalman_predictor_gain(const StateSpace& sys, const Eigen::MatrixXd& w, double v) {
  const Eigen::MatrixXd vm = Eigen::MatrixXd::Constant(1, 1, v);
  const RiccatiSolution s = solve_dare(sys.a.transpose(), sys.c.transpose(), w, vm);
  const double denom = v + sys.c.dot(s.p * sys.c.transpose());
  return sys.a * s.p * sys.c.transpose() / denom;
}

}  // namespace stc::control
