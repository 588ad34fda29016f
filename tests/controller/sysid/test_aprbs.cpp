// The APRBS of App D against docs/reference.md: period 624 (erratum: not 724), the first 30 symbols from the state
// [1, 0, 0, 0], the level counts of a maximal sequence (124 × level 0, 125 × each other), and the pinned
// coefficient convention (reversed coefficients give short periods).
#include <gtest/gtest.h>

#include <algorithm>

#include "controller/sysid/aprbs.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

TEST(Aprbs, PeriodAndFirstValuesMatchReference) {
  const Aprbs a{AprbsParams{}};
  EXPECT_EQ(a.period(), 624u);
  EXPECT_TRUE(a.maximal());
  const std::vector<int> expect = {1, 0, 0, 3, 0, 2, 0, 4, 1, 1, 4, 2, 1, 0, 4, 4, 2, 2, 2, 0, 4, 0, 0, 4, 2, 3, 0, 2, 4, 3};
  EXPECT_EQ(a.symbols(30), expect);
  // The sequence repeats after exactly one period and not before.
  const auto s = a.symbols(2 * 624 + 10);
  for (std::size_t k = 0; k < 624 + 10; ++k) ASSERT_EQ(s[k], s[k + 624]) << k;
}

TEST(Aprbs, LevelProportionsOfAMaximalSequence) {
  const Aprbs a{AprbsParams{}};
  const auto c = a.counts_per_period();
  ASSERT_EQ(c.size(), 5u);
  // A maximal GF(5) sequence of order 4 visits every non-zero state once: each symbol leads 5^3 states,
  // minus the all-zero state for symbol 0.
  EXPECT_EQ(c[0], 124u);
  for (int i = 1; i < 5; ++i) EXPECT_EQ(c[static_cast<std::size_t>(i)], 125u);
}

TEST(Aprbs, ConventionIsPinned) {
  // c1 multiplies the most recent symbol; the reversed vector is a different recurrence with short cycles.
  AprbsParams p;
  p.coefficients = {2, 1, -1, 1};
  const Aprbs r(p);
  EXPECT_TRUE(r.period() == 2 || r.period() == 4 || r.period() == 8) << r.period();
  EXPECT_FALSE(r.maximal());
}

TEST(Aprbs, LevelsProgramAndSampling) {
  const Aprbs a{AprbsParams{}};
  const auto prog = a.program(3.0);
  ASSERT_EQ(prog.size(), 30u);
  EXPECT_DOUBLE_EQ(prog[0].first, 0.0);
  EXPECT_DOUBLE_EQ(prog[0].second, 17.0);  // symbol 1 → 16 + 1
  EXPECT_DOUBLE_EQ(prog[3].second, 19.0);  // symbol 3
  EXPECT_NEAR(prog[29].first, 2.9, 1e-12);
  const auto u = a.sampled(0.3, 1e-3);
  ASSERT_EQ(u.size(), 300u);
  EXPECT_EQ(u[0], 17.0);
  EXPECT_EQ(u[99], 17.0);
  EXPECT_EQ(u[100], 16.0);
  EXPECT_EQ(u[299], 16.0);
}

TEST(Aprbs, BadParameters) {
  using stc::testing::expect_input_error;
  AprbsParams p;
  p.modulus = 4;
  expect_input_error([&] { Aprbs{p}; }, "modulus");
  p = {};
  p.initial_state = {0, 0, 0, 0};
  expect_input_error([&] { Aprbs{p}; }, "initial_state");
  p = {};
  p.initial_state = {1, 0, 0};
  expect_input_error([&] { Aprbs{p}; }, "initial_state");
  p = {};
  p.levels = {1, 2, 3};
  expect_input_error([&] { Aprbs{p}; }, "levels");
  p = {};
  p.hold_s = 0.0;
  expect_input_error([&] { Aprbs{p}; }, "hold_s");
}

}  // namespace
}  // namespace stc::control
