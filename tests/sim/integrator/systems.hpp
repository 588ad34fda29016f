#pragma once
// Test systems with exact solutions, and the error bound they are checked against, shared by the
// integrator's test files.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/integrator/cvode_integrator.hpp"
#include "sim/integrator/ode_system.hpp"

namespace stc::sim::test {

/// A bound on the global error of `integ` now, from its tolerances and the steps it has taken, valid for a
/// flow that does not expand errors (every system here: decay, the heat equation — symmetric negative
/// definite — and the oscillator, a rotation):
///  - CVODE accepts a step only if its estimated local error has weighted RMS norm ≤ 1, with weights
///    1/(rtol·|y_i| + atol): the local error's Euclidean norm is ≤ √n (rtol·scale + atol), where `scale`
///    bounds |y_i| over the step;
///  - a non-expansive flow carries each local error to the final time at most undiminished, so the global
///    error is at most the sum over the steps taken: steps × √n (rtol·scale + atol);
///  - × 2 because CVODE's error estimate is an estimate (and its weights come from the step's start).
/// For y' = −ky the relative form holds with scale = |y(t)| now: an error made at t_j decays by
/// e^{−k(t − t_j)}, exactly as y does, so relative errors add (the step's own e^{kh} is inside the × 2).
/// It is loose (observed errors are 10–1000 × smaller); tolerance *proportionality* is tested separately.
inline double error_bound(const CvodeIntegrator& integ, double scale) {
  const IntegratorOptions& o = integ.options();
  const double atol = o.atol_per_component.empty()
                          ? o.atol
                          : *std::max_element(o.atol_per_component.begin(), o.atol_per_component.end());
  return 2.0 * static_cast<double>(integ.stats().steps) * std::sqrt(static_cast<double>(integ.state().size())) *
         (o.rtol * scale + atol);
}

/// y' = −k y, y(0) = y0: y = y0 e^{−kt}. Optionally a root function g = y − level.
class Decay : public OdeSystem {
 public:
  explicit Decay(double k, double level = -1.0) : k_(k), level_(level) {}
  std::size_t size() const override { return 1; }
  int upper_bandwidth() const override { return 0; }
  int lower_bandwidth() const override { return 0; }
  RhsStatus rhs(double /*t*/, const double* y, double* ydot) const override {
    ++calls;
    ydot[0] = -k_ * y[0];
    return RhsStatus::ok;
  }
  std::size_t num_roots() const override { return level_ >= 0.0 ? 1 : 0; }
  void roots(double /*t*/, const double* y, double* g) const override { g[0] = y[0] - level_; }
  double exact(double t, double y0 = 1.0) const { return y0 * std::exp(-k_ * t); }

  mutable long calls = 0;

 private:
  double k_;
  double level_;
};

/// x'' = −ω² x as y = (x, v/ω): a rotation at ω, an isometry of the Euclidean norm (errors neither grow nor
/// decay: the non-contractive case). y(0) = (1, 0) → y = (cos ωt, −sin ωt).
class Oscillator : public OdeSystem {
 public:
  explicit Oscillator(double omega) : w_(omega) {}
  std::size_t size() const override { return 2; }
  int upper_bandwidth() const override { return 1; }
  int lower_bandwidth() const override { return 1; }
  RhsStatus rhs(double /*t*/, const double* y, double* ydot) const override {
    ydot[0] = w_ * y[1];
    ydot[1] = -w_ * y[0];
    return RhsStatus::ok;
  }
  double omega() const { return w_; }

 private:
  double w_;
};

/// u_t = D u_xx on (0, 1), u = 0 at both ends, by second-order central differences: `chains` independent
/// copies of an M-point grid, interleaved so that point i of chain c is state i·chains + c. With chains = 1
/// the Jacobian is tridiagonal (true bandwidths 1, 1); with chains = s it couples only states s apart
/// (true bandwidths s, s, nothing in between). `declared` sets the bandwidths reported to the integrator.
///
/// Exact solution of the semi-discrete system: the discrete Laplacian's eigenvectors are the sampled sine
/// modes sin(kπ x_i), x_i = (i + 1) h, h = 1/(M + 1), with eigenvalues λ_k = −(4D/h²) sin²(kπh/2), so
/// u(t) = Σ a_k e^{λ_k t} sin(kπ x_i) exactly (no spatial discretisation error to budget for).
class Heat : public OdeSystem {
 public:
  struct Mode {
    int chain;
    int k;
    double amplitude;
  };

  Heat(std::size_t points, std::size_t chains, int declared, double diffusivity = 1.0)
      : m_(points), s_(chains), declared_(declared), d_(diffusivity) {
    const double h = 1.0 / static_cast<double>(m_ + 1);
    c_ = d_ / (h * h);
  }
  std::size_t size() const override { return m_ * s_; }
  int upper_bandwidth() const override { return declared_; }
  int lower_bandwidth() const override { return declared_; }
  RhsStatus rhs(double /*t*/, const double* u, double* ut) const override {
    ++calls;
    const std::size_t n = size();
    for (std::size_t j = 0; j < n; ++j) {
      if (!std::isfinite(u[j])) return RhsStatus::recoverable;
      const double left = j >= s_ ? u[j - s_] : 0.0;
      const double right = j + s_ < n ? u[j + s_] : 0.0;
      ut[j] = c_ * (left - 2.0 * u[j] + right);
    }
    return RhsStatus::ok;
  }

  double lambda(int k) const {
    const double h = 1.0 / static_cast<double>(m_ + 1);
    const double s = std::sin(k * std::numbers::pi * h / 2.0);
    return -4.0 * c_ * s * s;
  }
  std::vector<double> exact(const std::vector<Mode>& modes, double t) const {
    std::vector<double> u(size(), 0.0);
    const double h = 1.0 / static_cast<double>(m_ + 1);
    for (const Mode& md : modes)
      for (std::size_t i = 0; i < m_; ++i)
        u[i * s_ + static_cast<std::size_t>(md.chain)] +=
            md.amplitude * std::exp(lambda(md.k) * t) *
            std::sin(md.k * std::numbers::pi * static_cast<double>(i + 1) * h);
    return u;
  }

  mutable long calls = 0;

 private:
  std::size_t m_, s_;
  int declared_;
  double d_;
  double c_;
};

/// A scalar system whose right-hand side is a callable (failure tests). Calling a std::function does not
/// allocate.
class Scalar : public OdeSystem {
 public:
  using Fn = std::function<RhsStatus(double t, double y, double& ydot)>;
  explicit Scalar(Fn f) : f_(std::move(f)) {}
  std::size_t size() const override { return 1; }
  int upper_bandwidth() const override { return 0; }
  int lower_bandwidth() const override { return 0; }
  RhsStatus rhs(double t, const double* y, double* ydot) const override {
    ++calls;
    return f_(t, y[0], ydot[0]);
  }
  mutable long calls = 0;

 private:
  Fn f_;
};

}  // namespace stc::sim::test
