#pragma once
// The amplitude-modulated pseudo-random sequence of App D (Eq D.1): a linear recurrence over GF(q), q = 5,
//     s(k) = c1 s(k−1) + c2 s(k−2) + … + cn s(k−n)   (mod q),
// each symbol mapped to a level (a ramp angle) and held for `hold_s`. The dissertation's coefficients
// c = [1, −1, 1, 2] with the state [s(k−1), …, s(k−4)] = [1, 0, 0, 0] give a maximal sequence: period 624 =
// 5⁴ − 1 (docs/reference.md erratum: the text's 724 is not a possible period), every non-zero state once, so level
// 0 appears 124 times and levels 1–4 125 times each per period. The convention matters: c1 multiplies the most
// recent symbol (reversed, the same coefficients give periods 2, 4 or 8). The period is computed, not assumed.
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace stc::control {

struct AprbsParams {
  std::vector<int> coefficients = {1, -1, 1, 2};  ///< c1 … cn (any integers; reduced mod `modulus`)
  std::vector<int> initial_state = {1, 0, 0, 0};  ///< [s(k−1), …, s(k−n)], not all zero
  int modulus = 5;                                ///< q, a prime (the recurrence is over GF(q))
  /// Level of each symbol 0 … q−1, e.g. ramp angles in deg (App D: between the ram/scram transition and
  /// unstart). Empty: the symbol itself.
  std::vector<double> levels = {16.0, 17.0, 18.0, 19.0, 20.0};
  double hold_s = 0.1;  ///< each level held this long (App D: 0.1 s, the actuator's 10 Hz bandwidth)
};

class Aprbs {
 public:
  /// Throws InputError for a non-prime modulus (2 … 97), coefficient and state vectors of different or zero
  /// length, a state out of 0 … q−1 or all zero, a level list whose length is not q, a non-positive hold.
  explicit Aprbs(const AprbsParams& params);

  const AprbsParams& params() const { return params_; }
  /// The period of the symbol sequence from the initial state (≤ qⁿ − 1; qⁿ − 1 when maximal).
  std::size_t period() const { return period_; }
  bool maximal() const;
  /// The first `n` symbols s(1), s(2), … (the initial state itself is not repeated).
  std::vector<int> symbols(std::size_t n) const;
  /// How often each symbol appears over one period.
  std::vector<std::size_t> counts_per_period() const;
  /// The levels of the first `n` symbols.
  std::vector<double> levels(std::size_t n) const;
  /// A step program (t_s, level) covering [0, duration_s): one entry per hold, the first at t = 0.
  std::vector<std::pair<double, double>> program(double duration_s) const;
  /// The signal sampled every `sample_period_s` over [0, duration_s).
  std::vector<double> sampled(double duration_s, double sample_period_s) const;

 private:
  AprbsParams params_;
  std::size_t period_;
};

}  // namespace stc::control
