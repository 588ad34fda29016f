#pragma once
// MT19937-64 ([rand.predef]'s std::mt19937_64: the same seeding, state and tempering, so the same output
// sequence bit for bit; tested against the standard library's). Its own because the standard library's
// refill of the 312-word state branches on each word's low bit, a coin flip the processor mispredicts half the
// time: there the refill was a twentieth of the 10 kHz plant's time. Here it selects the matrix with a mask.
#include <array>
#include <cstddef>
#include <cstdint>

namespace stc::sim {

class Mt19937_64 {
 public:
  explicit Mt19937_64(std::uint64_t seed) {
    // [rand.eng.mers]: x_0 = seed, x_i = f (x_{i−1} ⊕ (x_{i−1} ≫ (w − 2))) + i.
    x_[0] = seed;
    for (std::size_t i = 1; i < kN; ++i) x_[i] = kF * (x_[i - 1] ^ (x_[i - 1] >> 62)) + i;
  }

  std::uint64_t operator()() {
    if (i_ >= kN) refill();
    std::uint64_t z = x_[i_++];
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71d67fffeda60000ULL;
    z ^= (z << 37) & 0xfff7eee000000000ULL;
    return z ^ (z >> 43);
  }

 private:
  static constexpr std::size_t kN = 312, kM = 156;
  static constexpr std::uint64_t kF = 6364136223846793005ULL, kA = 0xb5026f5aa96619e9ULL;
  static constexpr std::uint64_t kUpper = ~0ULL << 31, kLower = ~kUpper;

  static std::uint64_t twist(std::uint64_t hi_word, std::uint64_t lo_word, std::uint64_t far) {
    const std::uint64_t y = (hi_word & kUpper) | (lo_word & kLower);
    return far ^ (y >> 1) ^ (kA & (0 - (y & 1ULL)));  // kA where y is odd, without a branch
  }

  void refill() {
    std::size_t k = 0;
    for (; k < kN - kM; ++k) x_[k] = twist(x_[k], x_[k + 1], x_[k + kM]);
    for (; k < kN - 1; ++k) x_[k] = twist(x_[k], x_[k + 1], x_[k + kM - kN]);
    x_[kN - 1] = twist(x_[kN - 1], x_[0], x_[kM - 1]);
    i_ = 0;
  }

  std::array<std::uint64_t, kN> x_{};
  std::size_t i_ = kN;  ///< the next word; kN: refill first
};

}  // namespace stc::sim
