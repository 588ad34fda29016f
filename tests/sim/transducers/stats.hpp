#pragma once
// Sample statistics for the noise tests, and the standard errors they are judged by (Bartlett's large-sample
// formulas for Gaussian stationary series, as in Box & Jenkins, Time Series Analysis, §2.1.6 and §11.1.3).
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <vector>

namespace stc::sim::test {

inline double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

inline double variance(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

inline double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double mx = mean(x), my = mean(y);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

inline double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  const double m = mean(x);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    den += (x[i] - m) * (x[i] - m);
    if (i >= lag) num += (x[i] - m) * (x[i - lag] - m);
  }
  return num / den;
}

/// Σ_{v ∈ ℤ} ρ_v² for an autocorrelation function ρ (summed until the terms vanish).
inline double sum_rho_squared(const std::function<double(int)>& rho) {
  double s = 1.0;
  for (int v = 1; v < 100000; ++v) {
    const double r = rho(v);
    s += 2 * r * r;
    if (r * r < 1e-18) break;
  }
  return s;
}

/// SE of the sample variance of N samples with autocorrelation ρ: σ² √(2 Σ ρ_v² / N).
inline double se_variance(double sigma2, const std::function<double(int)>& rho, std::size_t n) {
  return sigma2 * std::sqrt(2.0 * sum_rho_squared(rho) / static_cast<double>(n));
}

/// SE of the lag-0 cross-correlation of two series with the same autocorrelation ρ and cross-correlation c ρ_v:
/// (1 − c²) √(Σ ρ_v² / N) (Bartlett's formula with these forms).
inline double se_cross_correlation(double c, const std::function<double(int)>& rho, std::size_t n) {
  return (1 - c * c) * std::sqrt(sum_rho_squared(rho) / static_cast<double>(n));
}

/// SE of the lag-h autocorrelation (Bartlett):
/// √((1/N) Σ_v [ρ²_{v+h} + ρ_{v−h}ρ_{v+h} + 2ρ_h²ρ_v² − 4ρ_hρ_vρ_{v+h}]).
inline double se_autocorrelation(int h, const std::function<double(int)>& rho, std::size_t n) {
  auto r = [&](int v) { return rho(v < 0 ? -v : v); };
  double s = 0;
  for (int v = -20000; v <= 20000; ++v)
    s += r(v + h) * r(v + h) + r(v - h) * r(v + h) + 2 * r(h) * r(h) * r(v) * r(v) - 4 * r(h) * r(v) * r(v + h);
  return std::sqrt(s / static_cast<double>(n));
}

/// Averaged one-sided periodogram (Hann window, non-overlapping segments of `seg` samples, plain DFT):
/// power per bin k = 0 … seg/2, in arbitrary but common units.
inline std::vector<double> periodogram(const std::vector<double>& x, std::size_t seg) {
  std::vector<double> c(seg), s(seg), w(seg), p(seg / 2 + 1, 0.0);
  for (std::size_t j = 0; j < seg; ++j) {
    const double a = 2 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(seg);
    c[j] = std::cos(a);
    s[j] = std::sin(a);
    w[j] = 0.5 - 0.5 * std::cos(a);
  }
  std::vector<double> buf(seg);
  for (std::size_t start = 0; start + seg <= x.size(); start += seg) {
    double m = 0;
    for (std::size_t j = 0; j < seg; ++j) m += x[start + j];
    m /= static_cast<double>(seg);
    for (std::size_t j = 0; j < seg; ++j) buf[j] = (x[start + j] - m) * w[j];
    for (std::size_t k = 0; k <= seg / 2; ++k) {
      double re = 0, im = 0;
      for (std::size_t j = 0; j < seg; ++j) {
        const std::size_t idx = (j * k) % seg;
        re += buf[j] * c[idx];
        im -= buf[j] * s[idx];
      }
      p[k] += (k == 0 || k == seg / 2 ? 1.0 : 2.0) * (re * re + im * im);
    }
  }
  return p;
}

/// Fraction of a sampled first-order band's (AR(1), coefficient ρ) variance above normalised angular
/// frequency θ₁: its spectrum (1 − ρ²)/(1 − 2ρ cos θ + ρ²) integrates to 2 atan((1 + ρ)/(1 − ρ) tan(θ/2)).
inline double ar1_fraction_above(double rho, double theta1) {
  return 1.0 - (2.0 / std::numbers::pi) * std::atan((1 + rho) / (1 - rho) * std::tan(0.5 * theta1));
}

}  // namespace stc::sim::test
