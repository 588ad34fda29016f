// Seeds and the portable random stream: the algorithms are pinned to their references, so that a scenario seed
// means the same numbers on every platform and in every later version.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "sim/forcing/mt19937_64.hpp"
#include "sim/forcing/random_stream.hpp"
#include "sim/forcing/seed.hpp"

namespace stc::sim {
namespace {

TEST(Seed, SplitMix64MatchesTheReferenceOutputs) {
  // Vigna's splitmix64.c seeded with 0 gives e220a8397b1dcdaf, 6e789e6aa1b965f4, 06c45d188009454f.
  EXPECT_EQ(splitmix64_mix(kSplitMix64Gamma), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64_mix(2 * kSplitMix64Gamma), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(splitmix64_mix(3 * kSplitMix64Gamma), 0x06C45D188009454FULL);
}

TEST(Seed, DerivedSeedsAreDistinctAndDeterministic) {
  static_assert(derive_seed(7, 1) == derive_seed(7, 1));  // constexpr: a pure function of its arguments
  std::set<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 64; ++s)
    for (std::uint64_t id = 0; id < 256; ++id) seen.insert(derive_seed(s, id));
  EXPECT_EQ(seen.size(), 64u * 256u);
  // The collision a plain SplitMix64 counter would have: (s, id) and (s + gamma, id − 1).
  EXPECT_NE(derive_seed(5, 3), derive_seed(5 + kSplitMix64Gamma, 2));
}

TEST(RandomStream, EngineIsTheStandardMersenneTwister) {
  // [rand.predef]: the 10000th consecutive output of a default-constructed mt19937_64 is 9981545732273789042.
  std::mt19937_64 e;  // default seed 5489, as RandomStream(5489) uses
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ULL);
}

TEST(RandomStream, OwnEngineIsTheStandardLibrarys) {
  // Mt19937_64 against std::mt19937_64 over several refills of the state, for the default seed and others.
  for (const std::uint64_t seed : {5489ULL, 0ULL, 1ULL, 42ULL, 0xffffffffffffffffULL, 0x9e3779b97f4a7c15ULL}) {
    std::mt19937_64 reference(seed);
    Mt19937_64 ours(seed);
    for (int i = 0; i < 2000; ++i) ASSERT_EQ(ours(), reference()) << "seed " << seed << " output " << i;
  }
  Mt19937_64 e(5489);  // [rand.predef]'s check
  for (int i = 0; i < 9999; ++i) e();
  EXPECT_EQ(e(), 9981545732273789042ULL);
}

TEST(RandomStream, UniformIsInTheUnitInterval) {
  RandomStream r(1);
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform01();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  EXPECT_LT(lo, 1e-3);  // 1e5 draws: P(min > 1e-3) = (1 − 1e-3)^1e5 ≈ e^-100
  EXPECT_GT(hi, 1.0 - 1e-3);
}

TEST(RandomStream, PortableLogIsAccurate) {
  // Tolerance 4 ulp: the quotient z, the Horner sum, the products with z and e, and the final sum each round
  // once (the truncated series tail is below 2^-56 of the sum).
  RandomStream r(2);
  for (int i = 0; i < 200000; ++i) {
    const double x = i < 100000 ? 1.0 - r.uniform01() : std::ldexp(1.0 - r.uniform01(), (i % 200) - 100);
    const double ref = std::log(x);
    const double ulp = std::nextafter(std::fabs(ref), std::numeric_limits<double>::infinity()) - std::fabs(ref);
    ASSERT_LE(std::fabs(portable_log(x) - ref), 4.0 * ulp + 1e-300) << "x = " << x;
  }
  EXPECT_EQ(portable_log(1.0), 0.0);
}

TEST(RandomStream, NormalMomentsMatchTheStandardNormal) {
  // N = 1e6 draws; tolerances are 5 standard errors: mean σ/√N = 1e-3; variance √(2/N) = 1.41e-3;
  // P(|x| < 1) = 0.682689, SE √(p(1−p)/N) = 4.65e-4; fourth moment 3, SE √((105 − 9)/N) = 9.8e-3.
  RandomStream r(3);
  const int n = 1000000;
  double s1 = 0, s2 = 0, s4 = 0, inside = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    inside += std::fabs(x) < 1.0 ? 1.0 : 0.0;
  }
  const double dn = static_cast<double>(n);
  EXPECT_NEAR(s1 / dn, 0.0, 5 * 1e-3);
  EXPECT_NEAR(s2 / dn, 1.0, 5 * 1.41e-3);
  EXPECT_NEAR(inside / dn, 0.682689, 5 * 4.65e-4);
  EXPECT_NEAR(s4 / dn, 3.0, 5 * 9.8e-3);
}

TEST(RandomStream, SameSeedSameBitsOtherSeedOtherBits) {
  RandomStream a(42), b(42), c(43);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    ASSERT_EQ(x, b.normal());
    differ += x != c.normal() ? 1 : 0;
  }
  EXPECT_EQ(differ, 1000);
}

TEST(RandomStream, FillNormalIsSuccessiveNormalDraws) {
  // Every batch length, from a stream with and without a spare normal kept: the same bits as normal() one by
  // one, and the stream left in the same state (the next draws agree too).
  for (std::size_t n = 0; n <= 20; ++n) {
    for (const bool odd_start : {false, true}) {
      RandomStream one(11), batch(11);
      if (odd_start) {
        ASSERT_EQ(one.normal(), batch.normal());  // leaves a spare in both
      }
      std::vector<double> got(n + 1, -7.0);
      batch.fill_normal(got.data(), n);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(got[i], one.normal()) << "n " << n << " draw " << i;
      EXPECT_EQ(got[n], -7.0) << "wrote past n = " << n;
      for (int i = 0; i < 5; ++i) ASSERT_EQ(batch.normal(), one.normal()) << "after a batch of " << n;
    }
  }
}

TEST(RandomStream, PortableLogOfSubnormals) {
  // The exponent read off the bits serves normal numbers; subnormals take frexp's path, as accurately.
  for (const double x : {std::numeric_limits<double>::denorm_min(), 3e-310, 1e-308 / 3.0}) {
    const double ref = std::log(x);
    EXPECT_LE(std::fabs(portable_log(x) - ref), 4.0 * std::fabs(ref) * std::numeric_limits<double>::epsilon())
        << "x = " << x;
  }
}

TEST(RandomStream, NormalDrawsArePinned) {
  // Regression pin: these bits are what seed 42 means for every scenario. Changing the engine, the uniform
  // mapping, the polar method or portable_log changes them — and every stored run's noise with them.
  RandomStream r(42);
  const double expected[4] = {0x1.4b37d0b4daa8fp+0, 0x1.68f438d8aec29p-1, 0x1.978762f4a05dcp-2,
                             -0x1.25efc127557c4p-1};
  for (double e : expected) EXPECT_EQ(r.normal(), e);
}

}  // namespace
}  // namespace stc::sim
