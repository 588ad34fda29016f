// The order searches: Table 5.3's 25 ARX orders and Table 5.4's 54 NARX structures, scored on validation
// data; the true order wins on data from a known ARX; the table is bit-identical for 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "controller/sysid/order_search.hpp"
#include "synthetic.hpp"

namespace stc::control {
namespace {

std::vector<IoRecord> records(std::uint64_t seed, std::vector<int> state) {
  const NarxModel truth(arx_terms({2, 2, 1}), {0.6725, 0.3018, 0.2623, -0.2361});
  const auto u = testdata::ramp_like_input(3000, 100, std::move(state));
  return {{u, testdata::simulate_with_noise(truth, u, 10.0, 0.05, seed)}};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(OrderSearch, Table53GridAndDeterminism) {
  const auto est = records(1, {1, 0, 0, 0}), val = records(2, {2, 4, 1, 3});
  omp_set_num_threads(1);
  const auto one = arx_order_search(est, val);
  omp_set_num_threads(2);
  const auto two = arx_order_search(est, val);
  ASSERT_EQ(one.size(), 25u);
  ASSERT_EQ(two.size(), 25u);
  for (std::size_t i = 0; i < 25; ++i) {
    EXPECT_EQ(one[i].orders.na, static_cast<int>(i / 5) + 1);
    EXPECT_EQ(one[i].orders.nb, static_cast<int>(i % 5) + 1);
    ASSERT_TRUE(one[i].ok) << one[i].error;
    EXPECT_TRUE(same_bits(one[i].simulation.e_rms, two[i].simulation.e_rms)) << i;
    EXPECT_TRUE(same_bits(one[i].one_step.e_rms, two[i].one_step.e_rms)) << i;
    for (std::size_t j = 0; j < one[i].coefficients.size(); ++j)
      EXPECT_TRUE(same_bits(one[i].coefficients[j], two[i].coefficients[j])) << i << " " << j;
  }
  // One-step e_RMS: every order with na, nb ≥ 2 reaches the noise floor σ = 0.05; the under-parameterised
  // ones (na = 1 or nb = 1) cannot.
  const auto& true_order = one[6];  // na = 2, nb = 2
  EXPECT_NEAR(true_order.one_step.e_rms, 0.05, 0.003);
  EXPECT_GT(one[0].one_step.e_rms, 1.05 * true_order.one_step.e_rms);
  EXPECT_GT(true_order.dominant_pole, 0.96);
}

TEST(OrderSearch, Table54Structures) {
  const auto s = ch5_narx_structures();
  ASSERT_EQ(s.size(), 54u);
  EXPECT_EQ(format_terms(s[0]), "y(k-1),u(k-1),y(k-2)");  // model 1
  EXPECT_EQ(format_terms(s[42]), "y(k-1),u(k-1),y(k-2),u(k-2),u(k-1)^2");  // model 43 (Eq 5.10)
  EXPECT_EQ(format_terms(s[53]), "y(k-1),u(k-1),y(k-2),u(k-2),y(k-2)^2*u(k-2)^2");  // model 54
  EXPECT_EQ(format_terms(s[8]), "y(k-1),u(k-1),y(k-1)^2*u(k-1)");  // model 9
  const auto est = records(3, {1, 0, 0, 0}), val = records(4, {2, 4, 1, 3});
  const auto rows = narx_structure_search(s, est, val);
  ASSERT_EQ(rows.size(), 54u);
  for (const auto& r : rows) EXPECT_TRUE(r.ok) << r.number << " " << r.error;
  // The true ARX is nested in models 42–54: their simulation errors are all close to the best.
  double best = 1e9;
  for (const auto& r : rows) best = std::min(best, r.simulation.e_rms);
  EXPECT_LT(rows[41].simulation.e_rms, 1.2 * best + 0.01);
}

}  // namespace
}  // namespace stc::control
