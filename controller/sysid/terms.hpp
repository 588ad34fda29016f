#pragma once
// Regressor terms of polynomial ARX/NARX models, as products of lagged signals, and the regressor matrix.
//
// Notation: the model predicts y(k) from past outputs y(k−i), i ≥ 1, and inputs u(k−j), j ≥ 0. A term is a
// product of factors signal(k − lag)^power, written "y(k-1)", "u(k-2)^2", "y(k-1)*u(k-1)^2", or "1" (the
// constant). The dissertation writes the same models one step ahead: its x_s(k+1) = a x_s(k) + b u_NL(k) +
// c x_s(k−1) + d u_NL(k−1) (Eq 5.9) is y(k) = a y(k−1) + b u(k−1) + c y(k−2) + d u(k−2) here, i.e. ARX
// n_a = n_b = 2 with input delay n_k = 1 in MATLAB's `arx` convention.
#include <Eigen/Dense>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stc::control {

enum class Signal { output, input };  ///< y, u

struct Factor {
  Signal signal = Signal::output;
  int lag = 1;    ///< ≥ 1 for the output, ≥ 0 for the input
  int power = 1;  ///< ≥ 1
  bool operator==(const Factor&) const = default;
};

/// A product of factors in canonical order (outputs first, then by lag; equal factors merged). No factors:
/// the constant term.
class Term {
 public:
  Term() = default;  ///< the constant 1
  /// Throws InputError("terms", …) for an output lag < 1, an input lag < 0, lags > 1000 or a power < 1.
  explicit Term(std::vector<Factor> factors);

  const std::vector<Factor>& factors() const { return factors_; }
  bool constant() const { return factors_.empty(); }
  int degree() const;   ///< total power (0 for the constant)
  int max_lag() const;  ///< largest lag of any factor (0 for the constant)
  bool linear() const { return degree() == 1; }
  std::string name() const;  ///< "y(k-1)*u(k-2)^2"
  /// The term's value at sample k from the signals' histories (y[k − lag] must exist).
  double value(std::span<const double> y, std::span<const double> u, std::size_t k) const;

  bool operator==(const Term&) const = default;

 private:
  std::vector<Factor> factors_;
};

/// Parses one term ("y(k-1)*u(k)^2", "1"); throws InputError("terms", …) saying what was expected.
Term parse_term(std::string_view text);
/// A comma-separated list of terms (duplicates refused).
std::vector<Term> parse_terms(std::string_view text);
std::string format_terms(const std::vector<Term>& terms);

struct ArxOrders {
  int na = 2;  ///< output lags y(k−1) … y(k−na)
  int nb = 2;  ///< input lags u(k−nk) … u(k−nk−nb+1)
  int nk = 1;  ///< input delay in samples (≥ 0)
};
/// Refuses orders outside 0 <= na <= 100, 1 <= nb <= 100, 0 <= nk <= 1000 (InputError naming na, nb or nk): every
/// reader of ArxOrders calls this before it sizes anything by them.
void validate(const ArxOrders& orders);
/// ARX(na, nb, nk) as terms: y(k−1) … y(k−na), u(k−nk) … u(k−nk−nb+1). na may be 0 (FIR); nb ≥ 1.
std::vector<Term> arx_terms(const ArxOrders& orders);

/// §5.4's 14 candidate terms (in the dissertation's order), here with y(k−1) ≡ x_s(k), u(k−1) ≡ u_NL(k):
/// y1, y2, u1, u2, y1², y2², u1², u2², y1·y2, u1·u2, y1·u1, y2·u2, y1·u2, y2·u1.
std::vector<Term> ch5_candidate_terms();
/// Table 5.4's 54 NARX structures, in its numbering (index 0 is model 1; model 43 is Eq 5.10's).
std::vector<std::vector<Term>> ch5_narx_structures();

/// The regressor matrix: row r is sample k = first + r, column j the value of terms[j]; first ≥ the largest lag.
Eigen::MatrixXd regressor_matrix(const std::vector<Term>& terms, std::span<const double> y, std::span<const double> u,
                                 std::size_t first);
int max_lag(const std::vector<Term>& terms);  ///< at least 1 (an output lag always needs one seed sample)
std::vector<std::string> term_names(const std::vector<Term>& terms);

}  // namespace stc::control
