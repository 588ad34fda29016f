// Output-error fits of Table 5.2's three continuous structures on data simulated from known parameters (the
// ZOH of the true G, through c2d): without noise the parameters come back to 1e-6 relative; with an unknown
// initial state the estimated free response absorbs it.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/sysid/continuous_fit.hpp"
#include "synthetic.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

/// The ZOH difference equation of g from rest (the input must be zero over the first two samples, so that the
/// difference equation's zero seeds are the state-space model's zero state).
std::vector<double> simulate_tf(const ContinuousTf& g, const std::vector<double>& u) {
  const NarxModel m = to_difference_equation(c2d(g, 1e-3));
  return m.simulate(u, std::vector<double>(static_cast<std::size_t>(m.max_lag()), 0.0));
}

std::vector<double> input(double offset) {
  auto u = testdata::ramp_like_input(4000);
  for (auto& v : u) v -= offset;
  u[0] = u[1] = 0.0;
  return u;
}

struct Case {
  ContinuousStructure s;
  double k, p, z;
};

TEST(ContinuousFit, RecoversTable52Structures) {
  const auto u = input(18.0);  // deviations (an integrator would run away on the raw angle)
  const Case cases[] = {{ContinuousStructure::lag, 56.1, 55.89, 0.0},
                        {ContinuousStructure::lead_lag, 0.067, 51.67, 774.0},
                        {ContinuousStructure::integrator, 54.79, 61.15, 1.31e-3}};
  for (const auto& c : cases) {
    ContinuousModel truth{c.s, c.k, c.p, c.z, 0.0};
    const auto y = simulate_tf(truth.tf(), u);
    const ContinuousFit f = fit_continuous(c.s, u, y);
    EXPECT_NEAR(f.model.gain, c.k, 1e-6 * c.k) << name(c.s);
    EXPECT_NEAR(f.model.pole, c.p, 1e-6 * c.p) << name(c.s);
    if (c.s != ContinuousStructure::lag) {
      EXPECT_NEAR(f.model.zero, c.z, 1e-5 * c.z + 1e-8) << name(c.s);
    }
    EXPECT_LT(f.e_rms, 1e-8) << name(c.s);
  }
}

TEST(ContinuousFit, EstimatesTheInitialState) {
  // A lag starting away from rest: y = G u + y_i e^{−p t}.
  const auto u = input(0.0);
  const ContinuousModel truth{ContinuousStructure::lag, 30.0, 25.0, 0.0, 0.0};
  auto y = simulate_tf(truth.tf(), u);
  for (std::size_t k = 0; k < y.size(); ++k) y[k] += 7.0 * std::exp(-25.0 * 1e-3 * static_cast<double>(k));
  const ContinuousFit f = fit_continuous(ContinuousStructure::lag, u, y);
  EXPECT_NEAR(f.model.gain, 30.0, 1e-6 * 30);
  EXPECT_NEAR(f.model.pole, 25.0, 1e-6 * 25);
  EXPECT_LT(f.e_rms, 1e-8);
}

TEST(ContinuousFit, BadData) {
  stc::testing::expect_input_error([] { fit_continuous(ContinuousStructure::lag, std::vector<double>(10, 1.0), std::vector<double>(10, 1.0)); }, "data");
  std::vector<double> u(100, 1.0), y(100, 1.0);
  y[3] = NAN;
  stc::testing::expect_input_error([&] { fit_continuous(ContinuousStructure::lag, u, y); }, "data");
}

}  // namespace
}  // namespace stc::control
