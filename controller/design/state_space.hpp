#pragma once
// Discrete-time single-input single-output state-space models x(k+1) = A x(k) + B u(k), y(k) = C x(k), as
// Ch VI builds them (Eq 6.8–6.25), and the structural checks a design needs before any gain is computed.
#include <Eigen/Dense>
#include <vector>

namespace stc::control {

struct StateSpace {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::RowVectorXd c;
  int order() const { return static_cast<int>(a.rows()); }
};

/// The ARX model y(k) = Σ_{i=1..n} a_i y(k−i) + Σ_{j=1..n} b_j u(k−j) (no direct term; missing lags are 0)
/// in the companion form of Eq 6.8–6.14: A = [[0, 1, …], …, [a_n, …, a_1]], B = e_n, C = [b_n, …, b_1].
/// The dissertation's A_s = [[0, 1], [0.3018, 0.6725]], C_s = [−0.2361, 0.2623] come from Eq 5.26 this way.
StateSpace companion_from_arx(const std::vector<double>& a, const std::vector<double>& b);

/// The series connection `first` → `second` (the output of `first` drives `second`): for the rig, the ramp
/// (whose input is the command) feeding the shock train, stacked as [x_second; x_first] (Eq 6.19–6.25:
/// A_OL = [[A_s, B_s C_r], [0, A_r]], B_OL = [0; B_r], C_OL = [C_s, 0]).
StateSpace series(const StateSpace& first, const StateSpace& second);

/// `d` samples of pure delay on the input: d shift-register states ahead of the model's own.
StateSpace delay_input(const StateSpace& sys, int d);

Eigen::MatrixXd controllability_matrix(const StateSpace& sys);  ///< [B, AB, …, Aⁿ⁻¹B]
Eigen::MatrixXd observability_matrix(const StateSpace& sys);    ///< [C; CA; …; CAⁿ⁻¹]
/// σ_max/σ_min (inf when singular): how far from uncontrollable / unobservable the model is.
double condition_number(const Eigen::MatrixXd& m);

/// Coefficients [1, p_{n−1}, …, p_0] of det(zI − A) (Faddeev–LeVerrier, exact for the small orders here).
std::vector<double> characteristic_polynomial(const Eigen::MatrixXd& a);

}  // namespace stc::control
