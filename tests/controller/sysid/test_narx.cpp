// ARX/NARX estimation and prediction on synthetic data with known coefficients: exact recovery without noise
// (1e-9), the true values inside the 95 % intervals with noise (coverage over a seeded set), FROLS picking
// the true terms of a known NARX, and the one-step / k-step / free-run semantics.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/sysid/frols.hpp"
#include "controller/sysid/metrics.hpp"
#include "synthetic.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

using stc::testing::expect_input_error;

// Eq 5.26 (the high-Re ramp ARX) in this library's notation: y(k) = 0.6725 y(k−1) + 0.3018 y(k−2) +
// 0.2623 u(k−1) − 0.2361 u(k−2).
NarxModel eq526() { return NarxModel(arx_terms({2, 2, 1}), {0.6725, 0.3018, 0.2623, -0.2361}); }

TEST(Terms, ParseFormatAndCanonicalOrder) {
  const Term t = parse_term(" u(k-1)^2 * y(k-2) ");
  EXPECT_EQ(t.name(), "y(k-2)*u(k-1)^2");
  EXPECT_EQ(t.degree(), 3);
  EXPECT_EQ(t.max_lag(), 2);
  EXPECT_EQ(parse_term("y(k-1)*y(k-1)").name(), "y(k-1)^2");
  EXPECT_EQ(parse_term("1").name(), "1");
  EXPECT_EQ(parse_term("u(k)").name(), "u(k)");
  EXPECT_EQ(format_terms(parse_terms("y(k-1), u(k-1)")), "y(k-1),u(k-1)");
  expect_input_error([] { parse_term("y(k)"); }, "terms");
  expect_input_error([] { parse_term("x(k-1)"); }, "terms");
  expect_input_error([] { parse_term("y(k+1)"); }, "terms");
  expect_input_error([] { parse_terms("y(k-1),y(k-1)"); }, "terms");
  EXPECT_EQ(ch5_candidate_terms().size(), 14u);
  EXPECT_EQ(format_terms(arx_terms({2, 3, 1})), "y(k-1),y(k-2),u(k-1),u(k-2),u(k-3)");
}

TEST(Arx, ExactRecoveryWithoutNoise) {
  const auto u = testdata::ramp_like_input(3000);
  const NarxModel truth = eq526();
  const std::vector<IoRecord> d = {{u, truth.simulate(u, std::vector<double>{10.0, 10.0})}};
  const NarxFit f = fit_arx({2, 2, 1}, d);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(f.model.coefficients()[i], truth.coefficients()[i], 1e-9) << i;
  // Poles of z² − 0.6725 z − 0.3018: (0.6725 ± sqrt(0.6725² + 4·0.3018))/2 = 0.9744, −0.3097.
  const auto p = f.model.poles();
  const double disc = std::sqrt(0.6725 * 0.6725 + 4 * 0.3018);
  EXPECT_NEAR(p[0].real(), 0.5 * (0.6725 + disc), 1e-9);
  EXPECT_NEAR(p[1].real(), 0.5 * (0.6725 - disc), 1e-9);
  EXPECT_NEAR(f.model.dc_gain(), (0.2623 - 0.2361) / (1 - 0.6725 - 0.3018), 1e-8);
  // Two records stacked give the same exact answer.
  const auto u2 = testdata::ramp_like_input(1500, 100, {2, 4, 1, 3});
  const std::vector<IoRecord> d2 = {d[0], {u2, truth.simulate(u2, std::vector<double>{5.0, 5.0})}};
  const NarxFit f2 = fit_arx({2, 2, 1}, d2);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(f2.model.coefficients()[i], truth.coefficients()[i], 1e-9) << i;
}

TEST(Arx, TrueValuesInside95PercentIntervals) {
  // ARX data (white equation noise, σ = 0.1 in) over 200 seeds: each parameter's interval must contain the
  // truth in 95 % of the fits. Binomial spread over 200 fits: sd 1.5 %, so [90 %, 99.5 %] is a > 3 sd band.
  const NarxModel truth = eq526();
  const auto u = testdata::ramp_like_input(4000);
  constexpr int kSeeds = 200;
  std::vector<int> inside(4, 0);
  for (int s = 0; s < kSeeds; ++s) {
    const std::vector<IoRecord> d = {{u, testdata::simulate_with_noise(truth, u, 10.0, 0.1, 1000u + s)}};
    const NarxFit f = fit_arx({2, 2, 1}, d);
    for (int i = 0; i < 4; ++i)
      if (std::fabs(f.ls.theta(i) - truth.coefficients()[static_cast<std::size_t>(i)]) <= f.ls.ci95(i)) ++inside[static_cast<std::size_t>(i)];
    if (s == 0) {  // the first seed: every true value inside
      for (int i = 0; i < 4; ++i)
        EXPECT_LE(std::fabs(f.ls.theta(i) - truth.coefficients()[static_cast<std::size_t>(i)]), f.ls.ci95(i)) << i;
      // The noise variance estimate (Eq 5.8) is close to σ² (4000 samples: relative sd 2 %).
      EXPECT_NEAR(f.ls.sigma2, 0.01, 0.001);
    }
  }
  for (int i = 0; i < 4; ++i) {
    const double cov = static_cast<double>(inside[static_cast<std::size_t>(i)]) / kSeeds;
    EXPECT_GE(cov, 0.90) << i;
    EXPECT_LE(cov, 0.995) << i;
  }
}

TEST(Narx, ExplicitTermsExactRecovery) {
  // Eq 5.10 (NARX model 43) with u_NL ~ 5–15 in.
  const std::vector<Term> terms = parse_terms("y(k-1),y(k-2),u(k-1),u(k-1)^2,u(k-2)");
  const NarxModel truth(terms, {0.9631, -0.0021, 0.0096, -0.0002, 0.0317});
  auto u = testdata::ramp_like_input(3000);
  for (auto& v : u) v = 2.5 * (v - 16.0) + 5.0;
  const std::vector<IoRecord> d = {{u, truth.simulate(u, std::vector<double>{10.0, 10.0})}};
  const NarxFit f = fit_narx(terms, d);
  for (std::size_t i = 0; i < terms.size(); ++i) EXPECT_NEAR(f.model.coefficients()[i], truth.coefficients()[i], 1e-9) << i;
}

TEST(Narx, FrolsSelectsTheTrueTerms) {
  // SysIdentPy's documented example system: y(k) = 0.2 y(k−1) + 0.1 y(k−1) u(k−1) + 0.9 u(k−2) + e(k),
  // u uniform in [−1, 1], σ_e = 0.01; candidates: §5.4's 14 terms. BIC and AIC must keep exactly the three.
  const std::vector<Term> truth_terms = parse_terms("y(k-1),y(k-1)*u(k-1),u(k-2)");
  const NarxModel truth(truth_terms, {0.2, 0.1, 0.9});
  const auto u = testdata::white_input(3000, -1.0, 1.0, 7);
  const std::vector<IoRecord> d = {{u, testdata::simulate_with_noise(truth, u, 0.0, 0.01, 11)}};
  const FrolsResult r = frols(ch5_candidate_terms(), d, {0, InformationCriterion::bic, 0.0});
  ASSERT_EQ(r.chosen, 3u);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < r.chosen; ++i) names.push_back(r.steps[i].term.name());
  std::sort(names.begin(), names.end());
  std::vector<std::string> want = {"u(k-2)", "y(k-1)", "y(k-1)*u(k-1)"};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(names, want);
  // ERR of the three ≈ 1 − (noise share) and the refit is close to the truth.
  double err = 0.0;
  for (std::size_t i = 0; i < 3; ++i) err += r.steps[i].err;
  EXPECT_GT(err, 0.999);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto it = std::find(truth_terms.begin(), truth_terms.end(), r.fit.model.terms()[i]);
    ASSERT_NE(it, truth_terms.end());
    EXPECT_NEAR(r.fit.model.coefficients()[i], truth.coefficients()[static_cast<std::size_t>(it - truth_terms.begin())], 0.01);
  }
  // AIC's penalty (2 per term against BIC's ln N = 8) lets a few noise terms in on 3000 samples; the true
  // terms still come first.
  const FrolsResult a = frols(ch5_candidate_terms(), d, {0, InformationCriterion::aic, 0.0});
  EXPECT_GE(a.chosen, 3u);
  std::vector<std::string> first3;
  for (std::size_t i = 0; i < 3; ++i) first3.push_back(a.steps[i].term.name());
  std::sort(first3.begin(), first3.end());
  EXPECT_EQ(first3, want);
  // ERR stopping (criterion none): stop once 1 − ΣERR < tolerance; the noise share here is ≈ 2e-4.
  const FrolsResult e = frols(ch5_candidate_terms(), d, {0, InformationCriterion::none, 1e-3});
  EXPECT_EQ(e.chosen, 3u);
}

TEST(Prediction, OneStepKStepAndFreeRunSemantics) {
  // y(k) = 0.5 y(k−1) + u(k−1): by hand, with the measured y differing from the model's by a disturbance.
  const NarxModel m(arx_terms({1, 1, 1}), {0.5, 1.0});
  const std::vector<double> u = {1, 0, 0, 2, 0, 0};
  const std::vector<double> y = {0, 1, 3, 1, 2.5, 1};  // not the model's own output
  const auto p1 = m.predict(y, u, 1);
  EXPECT_EQ(p1.first, 1u);
  for (std::size_t k = 1; k < 6; ++k) EXPECT_DOUBLE_EQ(p1.y[k], 0.5 * y[k - 1] + u[k - 1]) << k;
  // Two-step: ŷ(k | k−2) = 0.5 (0.5 y(k−2) + u(k−2)) + u(k−1).
  const auto p2 = m.predict(y, u, 2);
  EXPECT_EQ(p2.first, 2u);
  for (std::size_t k = 2; k < 6; ++k) EXPECT_DOUBLE_EQ(p2.y[k], 0.5 * (0.5 * y[k - 2] + u[k - 2]) + u[k - 1]) << k;
  // Free run from the explicit initial output y(0) = 4.
  const auto s = m.simulate(u, std::vector<double>{4.0});
  const std::vector<double> want = {4, 3, 1.5, 0.75, 2.375, 1.1875};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(s[k], want[k]) << k;
  // Horizon 0 is the free run seeded with the measured y(0); a horizon ≥ the record is the same free run
  // on the samples it predicts.
  const auto p0 = m.predict(y, u, 0);
  const auto sim = m.simulate(u, std::vector<double>{y[0]});
  for (std::size_t k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(p0.y[k], sim[k]);
  const auto p5 = m.predict(y, u, 5);
  EXPECT_EQ(p5.first, 5u);
  EXPECT_DOUBLE_EQ(p5.y[5], sim[5]);
  expect_input_error([&] { m.simulate(u, std::vector<double>{1.0, 2.0}); }, "initial_outputs");
}

TEST(Metrics, DefinitionsByHand) {
  const std::vector<double> y = {1, 2, 3, 4}, yh = {1, 2.5, 2.5, 4};
  const auto m = prediction_metrics(y, yh, 0, 1);
  EXPECT_DOUBLE_EQ(m.e_rms, std::sqrt(0.5 / 4));
  EXPECT_DOUBLE_EQ(m.bias, 0.0);
  EXPECT_NEAR(m.fit_percent, 100.0 * (1.0 - std::sqrt(0.5) / std::sqrt(5.0)), 1e-12);  // MATLAB compare
  // White residuals: ~1 % of lags outside the 99 % band; an AR(1) residual is far outside at lag 1.
  std::mt19937_64 g(3);
  std::normal_distribution<double> d;
  std::vector<double> e(20000), ar(20000);
  double a = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    e[k] = d(g);
    a = 0.8 * a + e[k];
    ar[k] = a;
  }
  const auto w = residual_autocorrelation(e, 50);
  EXPECT_DOUBLE_EQ(w.r[0], 1.0);
  EXPECT_NEAR(w.band99, 2.5758293035489 / std::sqrt(20000.0), 1e-15);
  EXPECT_LE(w.outside, 4u);  // 50 lags × 1 %: expect 0.5; P(> 4) < 2e-4
  const auto c = residual_autocorrelation(ar, 5);
  EXPECT_NEAR(c.r[1], 0.8, 0.02);
  EXPECT_EQ(c.outside, 5u);
}

TEST(Narx, BadData) {
  std::vector<double> u(100, 1.0), y(100, 2.0);
  // A constant input makes u(k−1) and u(k−2) identical columns.
  expect_input_error([&] { fit_arx({2, 2, 1}, std::vector<IoRecord>{{u, y}}); }, "data");
  std::vector<double> u5(5, 1.0), y5(5, 1.0);
  u5[1] = 2;
  expect_input_error([&] { fit_arx({2, 2, 1}, std::vector<IoRecord>{{u5, y5}}); }, "data");
  auto un = testdata::ramp_like_input(200);
  un[50] = NAN;
  expect_input_error([&] { fit_arx({1, 1, 1}, std::vector<IoRecord>{{un, std::vector<double>(200, 1.0)}}); }, "data");
}

}  // namespace
}  // namespace stc::control
