// The smooth Ornstein–Uhlenbeck forcing: exact AR(1) statistics at the knots, a C¹ interpolant through them,
// reproducible streams, windowed generation that never rewrites the past.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "sim/forcing/ornstein_uhlenbeck.hpp"
#include "sim/forcing/seed.hpp"

namespace stc::sim {
namespace {

OrnsteinUhlenbeckParams params(double sigma, double tau_s, std::size_t capacity = 4096) {
  OrnsteinUhlenbeckParams p;
  p.sigma = sigma;
  p.tau_s = tau_s;
  p.knot_dt_s = 1e-3;
  p.capacity_knots = capacity;
  return p;
}

struct KnotStats {
  double mean, variance, lag1;
};

// Sample statistics of knots 0 … n−1, generated window by window through a ring smaller than n.
KnotStats knot_stats(OrnsteinUhlenbeck& ou, std::int64_t n) {
  double s1 = 0, s2 = 0, s11 = 0, prev = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    ou.generate_until(ou.knot_time_s(k));
    const double x = ou.knot_value(k);
    s1 += x;
    s2 += x * x;
    if (k > 0) s11 += x * prev;
    prev = x;
  }
  const double dn = static_cast<double>(n);
  const double mean = s1 / dn, var = s2 / dn - mean * mean;
  return {mean, var, (s11 / (dn - 1.0) - mean * mean) / var};
}

// Knots' variance and lag-1 autocorrelation against σ² and e^{−Δ/τ}. Tolerance: 5 standard errors of the
// estimators for a stationary AR(1) with coefficient ρ over N samples (Bartlett):
//   SE(s²) = σ² √(2 (1 + ρ²) / (N (1 − ρ²))),   SE(r₁) = √((1 − ρ²)/N),   SE(mean) = σ √((1 + ρ)/(N (1 − ρ))).
// A wrong innovation scale (σ instead of σ√(1 − ρ²)) would miss the variance by 1/(1 − ρ²) ≈ 3×.
void expect_ar1_statistics(double sigma, double tau_s, std::uint64_t seed) {
  OrnsteinUhlenbeck ou(params(sigma, tau_s), seed);
  const std::int64_t n = 1000000;
  const KnotStats st = knot_stats(ou, n);
  const double rho = std::exp(-1e-3 / tau_s), dn = static_cast<double>(n);
  EXPECT_DOUBLE_EQ(ou.ar1().phi, rho);
  const double se_var = sigma * sigma * std::sqrt(2.0 * (1 + rho * rho) / (dn * (1 - rho * rho)));
  const double se_r1 = std::sqrt((1 - rho * rho) / dn);
  const double se_mean = sigma * std::sqrt((1 + rho) / (dn * (1 - rho)));
  EXPECT_NEAR(st.variance, sigma * sigma, 5 * se_var) << "tau " << tau_s;
  EXPECT_NEAR(st.lag1, rho, 5 * se_r1) << "tau " << tau_s;
  EXPECT_NEAR(st.mean, 0.0, 5 * se_mean) << "tau " << tau_s;
}

TEST(OrnsteinUhlenbeck, ThroatNoiseKnotStatistics) { expect_ar1_statistics(0.004, 5e-3, 11); }
TEST(OrnsteinUhlenbeck, RegulatorNoiseKnotStatistics) { expect_ar1_statistics(0.003, 20e-3, 12); }
TEST(OrnsteinUhlenbeck, FastProcessKnotStatistics) { expect_ar1_statistics(1.0, 0.3e-3, 13); }

TEST(OrnsteinUhlenbeck, InterpolantPassesThroughKnotsWithCentralDifferenceSlopes) {
  OrnsteinUhlenbeck ou(params(0.004, 10e-3), 5);
  ou.generate_until(0.5);
  for (std::int64_t k = 0; k <= 400; ++k) {
    const double t = ou.knot_time_s(k);
    EXPECT_EQ(ou.value(t), ou.knot_value(k)) << k;  // s = 0 exactly: the Hermite basis gives x_k bit for bit
    const double slope = (ou.knot_value(k + 1) - ou.knot_value(k - 1)) / 2e-3;
    EXPECT_NEAR(ou.derivative_per_s(t), slope, 1e-12 * std::fabs(slope) + 1e-15) << k;
  }
}

TEST(OrnsteinUhlenbeck, InterpolantIsC1AcrossKnots) {
  // Left and right limits at each knot, ε = 1e-9 Δ away: the value may change by |x'| ε and the derivative by
  // |x''| ε, with |x'| ≲ 3 max|Δx|/Δ and |x''| ≲ 6 max|Δx|/Δ² for a cubic Hermite piece; we allow 100× that.
  // A C⁰-only rule (one-sided slopes) would jump by ~|Δx|/Δ, 10⁷ times the tolerance.
  OrnsteinUhlenbeck ou(params(1.0, 5e-3), 6);
  ou.generate_until(0.3);
  const double dt = 1e-3, eps = 1e-9 * dt;
  for (std::int64_t k = 1; k <= 250; ++k) {
    const double t = ou.knot_time_s(k);
    double dmax = 0.0;
    for (std::int64_t j = k - 2; j <= k + 1; ++j)
      dmax = std::max(dmax, std::fabs(ou.knot_value(j + 1) - ou.knot_value(j)));
    EXPECT_NEAR(ou.value(t - eps), ou.value(t + eps), 100 * 3 * dmax / dt * 2 * eps + 1e-15) << k;
    EXPECT_NEAR(ou.derivative_per_s(t - eps), ou.derivative_per_s(t + eps),
                100 * 6 * dmax / (dt * dt) * 2 * eps + 1e-12)
        << k;
  }
}

TEST(OrnsteinUhlenbeck, DerivativeIsTheDerivativeOfTheValue) {
  // Central difference with h = 1e-6 s: truncation |x'''| h²/6 ≲ (12 max|Δx|/Δ³) h²/6 = 2e-6 max|Δx|/Δ.
  OrnsteinUhlenbeck ou(params(1.0, 5e-3), 7);
  ou.generate_until(0.1);
  const double h = 1e-6;
  for (double t = 0.0013; t < 0.09; t += 0.00071) {
    const double fd = (ou.value(t + h) - ou.value(t - h)) / (2 * h);
    EXPECT_NEAR(ou.derivative_per_s(t), fd, 1e-3 * (std::fabs(fd) + 1.0)) << t;
  }
}

TEST(OrnsteinUhlenbeck, SameSeedSameSequenceOtherSeedOther) {
  OrnsteinUhlenbeck a(params(0.004, 10e-3), derive_seed(99, stream::kThroatArea));
  OrnsteinUhlenbeck b(params(0.004, 10e-3), derive_seed(99, stream::kThroatArea));
  OrnsteinUhlenbeck c(params(0.004, 10e-3), derive_seed(99, stream::kP0Regulator));
  OrnsteinUhlenbeck d(params(0.004, 10e-3), derive_seed(100, stream::kThroatArea));
  for (auto* p : {&a, &b, &c, &d}) p->generate_until(1.0);
  int differ_c = 0, differ_d = 0;
  for (std::int64_t k = -1; k <= 1000; ++k) {
    ASSERT_EQ(a.knot_value(k), b.knot_value(k));
    differ_c += a.knot_value(k) != c.knot_value(k) ? 1 : 0;
    differ_d += a.knot_value(k) != d.knot_value(k) ? 1 : 0;
  }
  EXPECT_EQ(differ_c, 1002);
  EXPECT_EQ(differ_d, 1002);
  for (double t = 0.0; t < 0.99; t += 0.0123) EXPECT_EQ(a.value(t), b.value(t));
}

TEST(OrnsteinUhlenbeck, WindowsDoNotChangeWhatWasGenerated) {
  OrnsteinUhlenbeck once(params(0.004, 10e-3), 3), windows(params(0.004, 10e-3), 3);
  once.generate_until(0.8);
  std::vector<double> early;
  windows.generate_until(0.0123);
  for (double t = 0.0; t <= windows.window_end_s(); t += 1e-4) early.push_back(windows.value(t));
  for (double stop = 0.0123; stop < 0.8; stop += 0.0137) windows.generate_until(stop);  // ragged windows
  windows.generate_until(0.8);
  std::size_t i = 0;
  for (double t = 0.0; i < early.size(); t += 1e-4, ++i) EXPECT_EQ(windows.value(t), early[i]);
  ASSERT_EQ(once.last_knot(), windows.last_knot());
  for (std::int64_t k = -1; k <= once.last_knot(); ++k) ASSERT_EQ(once.knot_value(k), windows.knot_value(k));
  EXPECT_GE(windows.window_end_s(), 0.8);
}

TEST(OrnsteinUhlenbeck, RingKeepsTheRecentPastAndRefusesOlderTimes) {
  OrnsteinUhlenbeck ou(params(0.004, 10e-3, 16), 4);
  EXPECT_THROW((void)ou.value(0.0), std::out_of_range);  // nothing generated yet beyond knot −1
  ou.generate_until(0.1);
  EXPECT_EQ(ou.last_knot() - ou.first_knot() + 1, 16);
  EXPECT_NO_THROW((void)ou.value(ou.window_begin_s()));
  EXPECT_NO_THROW((void)ou.value(ou.window_end_s()));
  EXPECT_THROW((void)ou.value(ou.window_begin_s() - 1e-6), std::out_of_range);
  EXPECT_THROW((void)ou.value(ou.window_end_s() + 1e-6), std::out_of_range);
  EXPECT_THROW((void)ou.value(std::nan("")), std::out_of_range);
  EXPECT_THROW((void)ou.knot_value(ou.first_knot() - 1), std::out_of_range);
}

TEST(OrnsteinUhlenbeck, BadParametersAreInputErrors) {
  auto param_of = [](OrnsteinUhlenbeckParams p) -> std::string {
    try {
      OrnsteinUhlenbeck ou(p, 1);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
      return e.param();
    }
    return "";
  };
  auto p = params(0.004, 10e-3);
  EXPECT_EQ(param_of(p), "");
  auto q = p;
  q.sigma = -1;
  EXPECT_EQ(param_of(q), "sigma");
  q = p;
  q.tau_s = 0;
  EXPECT_EQ(param_of(q), "tau_s");
  q = p;
  q.knot_dt_s = std::nan("");
  EXPECT_EQ(param_of(q), "knot_dt_s");
  q = p;
  q.t0_s = HUGE_VAL;
  EXPECT_EQ(param_of(q), "t0_s");
  q = p;
  q.capacity_knots = 3;
  EXPECT_EQ(param_of(q), "capacity_knots");
}

}  // namespace
}  // namespace stc::sim
