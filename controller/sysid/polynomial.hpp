#pragma once
// Static polynomial maps of any order (§5.1, §5.5: u_NL = c0 + c1 v + … + cK v^K, v = P_BP, P_BP/P0 or φ) and
// their inverses, which the dissertation regresses separately (Eq 5.20–5.23: the inverse is a second
// least-squares fit with input and output exchanged, not an algebraic inversion).
// Fits are done in a centred, scaled variable z = (v − m)/s (the raw powers of φ ∈ [16, 20] are nearly
// collinear) and converted back to raw ascending coefficients, which is what is stored and evaluated.
#include <cstddef>
#include <span>
#include <vector>

#include "controller/sysid/least_squares.hpp"

namespace stc::control {

class StaticPolynomial {
 public:
  StaticPolynomial() = default;  ///< the identity map u_NL = v
  /// Ascending coefficients c0 … cK (K ≥ 0); throws InputError for an empty or non-finite list.
  explicit StaticPolynomial(std::vector<double> ascending);

  const std::vector<double>& coefficients() const { return c_; }
  int order() const { return static_cast<int>(c_.size()) - 1; }
  double operator()(double v) const;  ///< Horner
  std::vector<double> operator()(std::span<const double> v) const;
  double derivative(double v) const;

 private:
  std::vector<double> c_ = {0.0, 1.0};
};

struct PolynomialFit {
  StaticPolynomial polynomial;
  LeastSquaresFit ls;  ///< in the scaled variable (its θ are not the raw coefficients)
  double center = 0.0, scale = 1.0;
  double e_rms = 0.0;                   ///< of the fit's residuals
  double input_min = 0.0, input_max = 0.0;  ///< the range the map was fitted on
};

/// Least-squares polynomial of `order` (0 … 10) through (v, w). Throws InputError for bad orders, lengths,
/// too few distinct inputs (rank), non-finite data.
PolynomialFit fit_polynomial(std::span<const double> v, std::span<const double> w, int order);

/// Raw ascending coefficients of p(z), z = (v − center)/scale, as a polynomial in v.
std::vector<double> unscale_coefficients(std::span<const double> scaled, double center, double scale);

}  // namespace stc::control
