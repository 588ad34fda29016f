#pragma once
// The discrete algebraic Riccati equation P = AᵀPA − AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q, solved by the structure-
// preserving doubling algorithm (Chu, Fan, Lin & Wang 2004; quadratic convergence, no eigenvector
// problem), and the two gains built on it: the discrete LQR and the steady-state Kalman predictor.
#include <Eigen/Dense>

#include "controller/design/state_space.hpp"

namespace stc::control {

struct RiccatiSolution {
  Eigen::MatrixXd p;
  int iterations = 0;
  double residual = 0;  ///< ‖DARE(P)‖_F / ‖P‖_F
};

/// Throws InputError("model", ...) if the doubling does not converge (an unstabilisable or undetectable
/// pair), or for Q, R of the wrong size or not symmetric positive (semi)definite.
RiccatiSolution solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                           const Eigen::MatrixXd& r);

/// u = −K x minimising Σ xᵀQx + uᵀRu (single input: R a scalar).
Eigen::RowVectorXd dlqr(const StateSpace& sys, const Eigen::MatrixXd& q, double r);

/// The predictor-form steady-state Kalman gain: x̂(k+1) = A x̂ + B u + L (y − C x̂), for process noise
/// covariance W (on the states) and measurement noise variance V.
Eigen::VectorXd kalman_predictor_gain(const StateSpace& sys, const Eigen::MatrixXd& w, double v);

}  // namespace stc::control
