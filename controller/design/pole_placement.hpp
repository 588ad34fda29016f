#pragma once
// Single-input pole placement by Ackermann's formula (Ogata, Discrete-Time Control Systems §6-5):
//     K = [0 … 0 1] 𝒞⁻¹ φ(A),   φ(z) = Π (z − p_i),
// so that A − B K has the characteristic polynomial φ. Deadbeat (Eq 6.26–6.30): every pole at 0, φ(A) = Aⁿ,
// (A − BK)ⁿ = 0. Observers by duality: L = Ackermann(Aᵀ, Cᵀ)ᵀ places the poles of A − L C (Eq 6.31).
#include <complex>
#include <vector>

#include "controller/design/state_space.hpp"

namespace stc::control {

/// K for the desired closed-loop poles (complex ones in conjugate pairs; empty = deadbeat, all at 0).
/// Throws InputError("model", ...) when (A, B) is not controllable to working precision.
Eigen::RowVectorXd ackermann(const StateSpace& sys, const std::vector<std::complex<double>>& poles = {});
/// L (a column) with A − L C having the given poles (empty = deadbeat).
Eigen::VectorXd observer_gain(const StateSpace& sys, const std::vector<std::complex<double>>& poles = {});

/// Coefficients [1, …] of Π (z − p_i) (real: conjugate pairs required).
std::vector<double> polynomial_from_roots(const std::vector<std::complex<double>>& roots);

}  // namespace stc::control
