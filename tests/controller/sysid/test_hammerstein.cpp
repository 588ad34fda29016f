// Hammerstein identification on a known system: the combined static map Eq 5.19 feeding the ramp ARX Eq 5.26
// rescaled to unit DC gain. The two-stage estimate recovers both parts exactly without noise; the inverse is
// regressed separately (Eq 5.20–5.23) and inverts the map over the data's range.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/sysid/hammerstein.hpp"
#include "synthetic.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

struct System {
  StaticPolynomial f{{-58.0210, 14.9685, -0.8990, 0.0152}};  // Eq 5.19
  NarxModel arx = unit_dc();
  static NarxModel unit_dc() {
    // Eq 5.26 with its b scaled so that B(1)/A(1) = 1 (its own DC gain is 1.0194).
    const double g = (0.2623 - 0.2361) / (1 - 0.6725 - 0.3018);
    return NarxModel(arx_terms({2, 2, 1}), {0.6725, 0.3018, 0.2623 / g, -0.2361 / g});
  }
  std::vector<double> output(const std::vector<double>& phi) const {
    return arx.simulate(f(phi), std::vector<double>{10.0, 10.0});
  }
};

TEST(Hammerstein, TwoStageRecoversStaticAndDynamicExactly) {
  const System sys;
  const auto phi = testdata::ramp_like_input(6000);
  const std::vector<IoRecord> d = {{phi, sys.output(phi)}};
  HammersteinOptions o;
  const HammersteinFit h = fit_hammerstein(d, o);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(h.model.forward().coefficients()[i], sys.f.coefficients()[i], 1e-9 * std::max(1.0, std::fabs(sys.f.coefficients()[i]))) << i;
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(h.model.dynamic().coefficients()[i], sys.arx.coefficients()[i], 1e-9) << i;
  EXPECT_NEAR(h.first_stage_rank1, 1.0, 1e-12);
  EXPECT_NEAR(h.model.dynamic().dc_gain(), 1.0, 1e-8);
  // One-step predictions of the exact model are exact; the inverse maps u_NL back to φ over 16–20 deg.
  const auto p = h.model.predict(d[0].y, phi, 1);
  for (std::size_t k = p.first; k < phi.size(); k += 97) EXPECT_NEAR(p.y[k], d[0].y[k], 1e-8);
  for (double a : {16.2, 17.5, 19.0, 19.8}) EXPECT_NEAR(h.model.inverse()(sys.f(a)), a, 0.02) << a;
  EXPECT_EQ(h.model.inverse().order(), 3);
}

TEST(Hammerstein, NarxDynamicPartAndRegressMethod) {
  const System sys;
  const auto phi = testdata::ramp_like_input(6000);
  const std::vector<IoRecord> d = {{phi, sys.output(phi)}};
  HammersteinOptions o;
  o.terms = parse_terms("y(k-1),y(k-2),u(k-1),u(k-2),u(k-1)^2");
  const HammersteinFit h = fit_hammerstein(d, o);
  // The true dynamic part has no square term: its coefficient comes out zero.
  EXPECT_NEAR(h.model.dynamic().coefficients()[4], 0.0, 1e-9);
  // `regress` fits f to the instantaneous pairs: biased by the lag, but the result still predicts well one-step.
  o.method = StaticMethod::regress;
  o.terms.clear();
  const HammersteinFit r = fit_hammerstein(d, o);
  ASSERT_TRUE(r.static_regression.has_value());
  const auto p = r.model.predict(d[0].y, phi, 1);
  double se = 0.0;
  for (std::size_t k = p.first; k < phi.size(); ++k) se += (p.y[k] - d[0].y[k]) * (p.y[k] - d[0].y[k]);
  EXPECT_LT(std::sqrt(se / static_cast<double>(phi.size())), 0.05);
}

TEST(Hammerstein, ConstantInputIsAnError) {
  std::vector<double> u(500, 17.0), y(500, 10.0);
  stc::testing::expect_input_error([&] { fit_hammerstein(std::vector<IoRecord>{{u, y}}, {}); }, "data");
}

TEST(Hammerstein, OrdersOutOfRangeAreRefusedBeforeTheRegressorsAreSized) {
  // The two-stage estimate sizes its regressor matrix by the orders: na -1 or nb 0 wrote outside it.
  const System sys;
  const auto phi = testdata::ramp_like_input(600);
  const std::vector<IoRecord> d = {{phi, sys.output(phi)}};
  for (const auto& [orders, param] : {std::pair<ArxOrders, const char*>{{-1, 2, 1}, "na"},
                                      {{2, 0, 1}, "nb"}, {{2, -3, 1}, "nb"}, {{2, 2, -1}, "nk"}, {{2, 2, 5000}, "nk"}}) {
    HammersteinOptions o;
    o.orders = orders;
    stc::testing::expect_input_error([&] { fit_hammerstein(d, o); }, param);
    o.method = StaticMethod::regress;
    stc::testing::expect_input_error([&] { fit_hammerstein(d, o); }, param);
  }
}

}  // namespace
}  // namespace stc::control
