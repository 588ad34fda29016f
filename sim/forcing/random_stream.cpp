// The stream's portable draws (sim/forcing/random_stream.hpp): a logarithm of fixed operation order (an atanh series by
// Estrin's scheme, ln 2 split in two) so that no libm's log enters, and normal deviates by the Marsaglia polar method,
// the second of each pair kept for the next call.
#include "sim/forcing/random_stream.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace stc::sim {

namespace {

// 1/(2k + 1), k = 0 … 11: the atanh series' coefficients (divisions folded at compile time give the same,
// correctly rounded, bits as at run time).
constexpr double kInvOdd[12] = {1.0,        1.0 / 3.0,  1.0 / 5.0,  1.0 / 7.0,  1.0 / 9.0,  1.0 / 11.0,
                                1.0 / 13.0, 1.0 / 15.0, 1.0 / 17.0, 1.0 / 19.0, 1.0 / 21.0, 1.0 / 23.0};

}  // namespace

double portable_log(double x) {
  // x = m·2ᵉ, m in [0.5, 1): frexp's exact split, read off the bits for a normal x (frexp itself, an
  // out-of-line libm call, for the rest).
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ffU);
  int e = 0;
  double m = 0.0;
  if (biased != 0 && biased != 0x7ff) {
    e = biased - 1022;
    m = std::bit_cast<double>((bits & 0x800fffffffffffffULL) | 0x3fe0000000000000ULL);
  } else {
    m = std::frexp(x, &e);
  }
  if (m < 0.70710678118654752440) {  // move m into [√½, √2) so |z| stays small
    m *= 2.0;
    e -= 1;
  }
  const double z = (m - 1.0) / (m + 1.0);
  const double y = z * z;
  // Σ y^k/(2k + 1), k = 0 … 11 (y ≤ 0.0295: the next term is below 2⁻⁵⁶ of the sum), by Estrin's scheme —
  // pairs, then y², y⁴, y⁸ — a fixed order of operations with a third of Horner's dependency chain.
  const double y2 = y * y, y4 = y2 * y2, y8 = y4 * y4;
  const double p01 = kInvOdd[0] + kInvOdd[1] * y, p23 = kInvOdd[2] + kInvOdd[3] * y;
  const double p45 = kInvOdd[4] + kInvOdd[5] * y, p67 = kInvOdd[6] + kInvOdd[7] * y;
  const double p89 = kInvOdd[8] + kInvOdd[9] * y, pab = kInvOdd[10] + kInvOdd[11] * y;
  const double q0 = p01 + p23 * y2, q1 = p45 + p67 * y2, q2 = p89 + pab * y2;
  const double series = (q0 + q1 * y4) + q2 * y8;
  const double ln_m = 2.0 * z * series;
  // ln 2 = kLn2Hi + kLn2Lo with kLn2Hi exact in 32 bits, so e·kLn2Hi is exact for |e| < 2²¹.
  constexpr double kLn2Hi = 0.693147180369123816490;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (ln_m + de * kLn2Lo);
}

namespace {

/// One accepted polar pair (u, v, s = u² + v² in (0, 1)) from two uniforms per try.
template <class Uniform>
void polar_pair(Uniform&& uniform01, double& u, double& v, double& s) {
  do {  // accepted with probability π/4; s = 0 is excluded because ln 0 diverges
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
}

}  // namespace

void RandomStream::fill_normal(double* out, std::size_t n) {
  std::size_t k = 0;
  if (n > 0 && has_spare_) {
    has_spare_ = false;
    out[k++] = spare_;
  }
  constexpr std::size_t kBatch = 8;
  while (k < n) {
    const std::size_t pairs = std::min(kBatch, (n - k + 1) / 2);
    double u[kBatch], v[kBatch], s[kBatch], f[kBatch];
    for (std::size_t i = 0; i < pairs; ++i) polar_pair([this] { return uniform01(); }, u[i], v[i], s[i]);
    for (std::size_t i = 0; i < pairs; ++i) f[i] = std::sqrt(-2.0 * portable_log(s[i]) / s[i]);
    for (std::size_t i = 0; i < pairs; ++i) {
      out[k++] = u[i] * f[i];
      if (k < n) {
        out[k++] = v[i] * f[i];
      } else {  // an odd count: the pair's second normal is the next call's, as in normal()
        spare_ = v[i] * f[i];
        has_spare_ = true;
      }
    }
  }
}

double RandomStream::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0, v = 0.0, s = 0.0;
  polar_pair([this] { return uniform01(); }, u, v, s);
  const double f = std::sqrt(-2.0 * portable_log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

}  // namespace stc::sim
