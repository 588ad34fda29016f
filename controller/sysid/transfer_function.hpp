#pragma once
// Continuous and discrete SISO transfer functions and their discretisation (§5.2, Eq 5.11 → 5.12; Eq 3.1 →
// 3.2):
//  - ZOH: the controllable canonical realisation (A, B, C, D) of num/den, Φ = e^{AT}, Γ = ∫₀ᵀ e^{Aτ} dτ B from
//    one matrix exponential of [[A, B], [0, 0]] T (Van Loan; Eigen's MatrixFunctions), and back to a transfer
//    function with the SISO identity C adj(zI − Φ) Γ = det(zI − Φ + ΓC) − det(zI − Φ): exactly MATLAB's
//    c2d(…, 'zoh') for a rational G;
//  - Tustin: s = (2/T)(z − 1)/(z + 1) substituted in the polynomials (no prewarping);
//  - dead time e^{−τs}: τ must be a whole number of samples and becomes z^−d (Eq 3.2's z^−18).
// Polynomials are in descending powers (MATLAB's order).
#include <cstddef>
#include <vector>

#include "controller/sysid/narx.hpp"

namespace stc::control {

struct ContinuousTf {
  std::vector<double> num;  ///< descending powers of s
  std::vector<double> den;  ///< descending powers of s; deg num ≤ deg den, leading coefficient ≠ 0
  double delay_s = 0.0;     ///< dead time
};

struct DiscreteTf {
  std::vector<double> num;  ///< descending powers of z, as long as den (leading zeros kept)
  std::vector<double> den;  ///< descending powers of z, monic
  std::size_t delay_samples = 0;
  double sample_time_s = 0.0;
};

enum class Discretisation { zoh, tustin };

/// Throws InputError for an improper or empty TF, a non-positive sample time, or a dead time that is not a
/// whole number of samples (relative tolerance 1e-9).
DiscreteTf c2d(const ContinuousTf& g, double sample_time_s, Discretisation method = Discretisation::zoh);

/// The difference equation of a discrete TF as a linear NARX model in this library's convention:
/// y(k) = −Σ den_i y(k−i) + Σ num_i u(k−i−d) (terms with a structurally present coefficient only: num's
/// leading zeros are dropped).
NarxModel to_difference_equation(const DiscreteTf& g);

/// Coefficients of Π (x − r_i) for real or complex-conjugate roots (real part returned), descending.
std::vector<double> poly_from_roots(const std::vector<std::complex<double>>& roots);

}  // namespace stc::control
