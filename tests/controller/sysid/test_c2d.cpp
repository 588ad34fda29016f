// c2d against the dissertation and against scipy.signal.cont2discrete (tests/vectors/sysid_c2d.csv, written
// by tests/vectors/gen_sysid_vectors.py): Eq 5.11 → Eq 5.12 and its difference equation (Eq 5.14 with the
// erratum), Eq 3.1 → Eq 3.2 with z^−18; ZOH and Tustin; dead time as whole samples.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "controller/sysid/transfer_function.hpp"
#include "tests/common/expect_input_error.hpp"
#include "tests/common/numbers.hpp"

namespace stc::control {
namespace {

using stc::testing::numbers;

/// |a − b| ≤ half a unit in the last printed digit of `printed` (digits after the point).
void expect_printed(double value, double printed, int decimals) {
  EXPECT_LE(std::fabs(value - printed), 0.5 * std::pow(10.0, -decimals) + 1e-15) << value << " vs " << printed;
}

TEST(C2d, Eq511ZohIsEq512) {
  const ContinuousTf g{{54.79, 0.07177}, {1.0, 61.15, 0.0}, 0.0};  // Eq 5.11's expanded numerator
  const DiscreteTf d = c2d(g, 1e-3);
  ASSERT_EQ(d.den.size(), 3u);
  ASSERT_EQ(d.num.size(), 3u);
  // Eq 5.12: (0.05315 z − 0.05315) / (z² − 1.941 z + 0.9407); docs/reference.md's erratum: 1.9407.
  EXPECT_EQ(d.num[0], 0.0);
  expect_printed(d.num[1], 0.05315, 5);
  expect_printed(d.num[2], -0.05315, 5);
  expect_printed(d.den[1], -1.941, 3);
  expect_printed(d.den[1], -1.9407, 4);
  expect_printed(d.den[2], 0.9407, 4);
  // The pole at 1 stays at 1 and the other is e^{−61.15 T}.
  EXPECT_NEAR(1.0 + d.den[1] + d.den[2], 0.0, 1e-13);
  EXPECT_NEAR(d.den[2], std::exp(-0.06115), 1e-13);
  // The difference equation is Eq 5.14 with the erratum: x(k+1) = 1.9407 x(k) − 0.9407 x(k−1) + 0.05315 [u(k) − u(k−1)].
  const NarxModel m = to_difference_equation(d);
  EXPECT_EQ(format_terms(m.terms()), "y(k-1),y(k-2),u(k-1),u(k-2)");
  expect_printed(m.coefficients()[0], 1.9407, 4);
  expect_printed(m.coefficients()[1], -0.9407, 4);
  expect_printed(m.coefficients()[2], 0.05315, 5);
  expect_printed(m.coefficients()[3], -0.05315, 5);
}

TEST(C2d, Eq31ZohIsEq32WithItsDelay) {
  const ContinuousTf g{{27225.0}, {1.0, 2 * 164.9, 164.9 * 164.9}, 0.018};
  const DiscreteTf d = c2d(g, 1e-3);
  EXPECT_EQ(d.delay_samples, 18u);
  // Eq 3.2: 0.012204 (z + 0.8959) / (z − 0.8479)² z^−18 (docs/reference.md: checked; gain and pole truncated).
  EXPECT_NEAR(d.num[1], 0.012204, 1e-6);
  EXPECT_NEAR(d.num[2] / d.num[1], 0.8959, 1e-4);
  EXPECT_NEAR(-0.5 * d.den[1], 0.8479, 1e-4);
  EXPECT_NEAR(d.den[1] * d.den[1], 4.0 * d.den[2], 1e-12);  // a double pole
  const NarxModel m = to_difference_equation(d);
  EXPECT_EQ(format_terms(m.terms()), "y(k-1),y(k-2),u(k-19),u(k-20)");
  stc::testing::expect_input_error([&] { c2d({{1.0}, {1.0, 1.0}, 0.0185}, 1e-3); }, "delay_s");
  stc::testing::expect_input_error([&] { c2d({{1.0, 0.0, 0.0}, {1.0, 1.0}, 0.0}, 1e-3); }, "transfer_function");
}

TEST(C2d, MatchesScipyCont2discrete) {
  std::ifstream in(std::string(STC_TEST_VECTORS_DIR) + "/sysid_c2d.csv");
  ASSERT_TRUE(in) << "missing sysid_c2d.csv";
  std::string line;
  std::getline(in, line);  // header
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string tok;
    while (std::getline(ss, tok, ',')) f.push_back(tok);
    ASSERT_EQ(f.size(), 8u) << line;
    const ContinuousTf g{numbers(f[4]), numbers(f[5]), std::stod(f[3])};
    const DiscreteTf d = c2d(g, std::stod(f[2]), f[1] == "zoh" ? Discretisation::zoh : Discretisation::tustin);
    const auto nz = numbers(f[6]), dz = numbers(f[7]);
    ASSERT_EQ(d.num.size(), nz.size()) << line;
    ASSERT_EQ(d.den.size(), dz.size()) << line;
    // Both are double-precision evaluations of the same exact numbers (matrix exponential, eigenvalue-based
    // characteristic polynomials): agreement to 1e-11 relative to the largest coefficient.
    double scale = 0.0;
    for (double v : nz) scale = std::max(scale, std::fabs(v));
    for (std::size_t i = 0; i < nz.size(); ++i) EXPECT_NEAR(d.num[i], nz[i], 1e-11 * scale) << f[0] << " " << f[1] << " num " << i;
    for (std::size_t i = 0; i < dz.size(); ++i) EXPECT_NEAR(d.den[i], dz[i], 1e-11 * 3.0) << f[0] << " " << f[1] << " den " << i;
    EXPECT_EQ(d.delay_samples, static_cast<std::size_t>(std::llround(std::stod(f[3]) / std::stod(f[2]))));
    ++rows;
  }
  EXPECT_EQ(rows, 10);
}

TEST(C2d, TustinPreservesDcGain) {
  const ContinuousTf g{{56.1}, {1.0, 55.89}, 0.0};  // Table 5.2 model 1
  const DiscreteTf d = c2d(g, 1e-3, Discretisation::tustin);
  const double dc = (d.num[0] + d.num[1]) / (d.den[0] + d.den[1]);
  EXPECT_NEAR(dc, 56.1 / 55.89, 1e-12);
}

}  // namespace
}  // namespace stc::control
