#pragma once
// One reproducible random stream: MT19937-64 (its output sequence is fixed by the C++ standard's
// std::mt19937_64, unlike every std::*_distribution, whose algorithms are implementation-defined) and the two
// draws the plant needs, implemented here so that a seed means the same numbers with any standard library on
// any IEEE-754 machine.
#include <cstddef>
#include <cstdint>

#include "sim/forcing/mt19937_64.hpp"

namespace stc::sim {

class RandomStream {
 public:
  /// `seed` goes to MT19937-64's standard seeding (std::mt19937_64(seed)'s); derive it with derive_seed() (sim/forcing/seed.hpp).
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}

  /// Uniform on [0, 1): the top 53 bits of one 64-bit output, scaled by 2⁻⁵³ (exact in double).
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }

  /// Standard normal N(0, 1) by Marsaglia's polar method: u, v uniform on (−1, 1) until 0 < s = u² + v² < 1;
  /// then u·f and v·f with f = sqrt(−2 ln s / s) are two independent normals (the second is kept for the
  /// next call). Rejection instead of Box–Muller's sin/cos, and a logarithm of our own (portable_log) instead
  /// of libm's (which is not correctly rounded and differs between libraries), leave only +, −, ×, ÷ and sqrt,
  /// all correctly rounded by IEEE 754: the draws are bit-identical on every platform (the build's
  /// -ffp-contract=off keeps the compiler from fusing them).
  double normal();

  /// out[0 … n) = n successive normal() draws, bit for bit (the same uniforms in the same order, the spare
  /// kept the same way), with the logarithms and square roots of up to eight pairs computed together: they
  /// are independent, so the processor overlaps them instead of waiting on each in turn.
  void fill_normal(double* out, std::size_t n);

 private:
  Mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// Natural logarithm of x > 0 (finite, normal) from IEEE basic operations only: x = m·2ᵉ with m in [√½, √2)
/// (exact: the exponent and mantissa fields of the bits, as frexp), ln m = 2 atanh(z) = 2 (z + z³/3 + z⁵/5 + …) with z = (m − 1)/(m + 1), |z| ≤ 0.172, summed to
/// z²³ (the next term is below 2⁻⁵⁶ of the sum) in a fixed order, plus e·ln 2 in two parts. Within a few ulp
/// of the true value: its point is not accuracy but the same bits everywhere.
double portable_log(double x);

}  // namespace stc::sim
