// The output-error fits of Table 5.2's continuous models (controller/sysid/continuous_fit.hpp holds the method): the
// ZOH partial-fraction basis for a pole p, variable projection over log p (a 48-point grid, then golden section), then
// Ceres on the pole and the weights jointly, the weights turned back into the gain and the zero.
#include "controller/sysid/continuous_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {

const char* name(ContinuousStructure s) {
  switch (s) {
    case ContinuousStructure::lag: return "K/(s+p)";
    case ContinuousStructure::lead_lag: return "K(s+z)/(s+p)";
    case ContinuousStructure::integrator: return "K(s+z)/(s(s+p))";
  }
  return "?";
}

ContinuousTf ContinuousModel::tf() const {
  switch (structure) {
    case ContinuousStructure::lag: return {{gain}, {1.0, pole}, delay_s};
    case ContinuousStructure::lead_lag: return {{gain, gain * zero}, {1.0, pole}, delay_s};
    case ContinuousStructure::integrator: return {{gain, gain * zero}, {1.0, pole, 0.0}, delay_s};
  }
  return {};
}

namespace {

/// The partial-fraction model's signals for pole p: columns of the basis (weights, then free responses).
struct Basis {
  std::vector<std::vector<double>> cols;
};

Basis basis(ContinuousStructure s, std::span<const double> u, double p, double t, std::size_t delay) {
  const std::size_t n = u.size();
  auto ud = [&](std::size_t k) { return k >= delay ? u[k - delay] : u[0]; };
  const double phi = std::exp(-p * t), gam = -std::expm1(-p * t) / p;
  std::vector<double> x(n), xi(n), free_x(n), ones(n, 1.0), direct(n);
  double xs = 0.0, xis = 0.0, f = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = xs;
    xi[k] = xis;
    free_x[k] = f;
    direct[k] = ud(k);
    xs = phi * xs + gam * ud(k);
    xis += t * ud(k);
    f *= phi;
  }
  Basis b;
  switch (s) {
    case ContinuousStructure::lag: b.cols = {x, free_x}; break;
    case ContinuousStructure::lead_lag: b.cols = {direct, x, free_x}; break;
    case ContinuousStructure::integrator: b.cols = {x, xi, free_x, ones}; break;
  }
  return b;
}

double project(const Basis& b, std::span<const double> y, Eigen::VectorXd* w) {
  const auto n = static_cast<Eigen::Index>(y.size());
  Eigen::MatrixXd a(n, static_cast<Eigen::Index>(b.cols.size()));
  for (std::size_t j = 0; j < b.cols.size(); ++j)
    for (Eigen::Index k = 0; k < n; ++k) a(k, static_cast<Eigen::Index>(j)) = b.cols[j][static_cast<std::size_t>(k)];
  const Eigen::Map<const Eigen::VectorXd> yv(y.data(), n);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  const Eigen::VectorXd sol = qr.solve(yv);
  if (w) *w = sol;
  return (yv - a * sol).squaredNorm();
}

struct Residual {
  ContinuousStructure s;
  std::span<const double> u, y;
  double t;
  std::size_t delay;
  bool operator()(double const* const* par, double* res) const {
    const double p = par[0][0];
    if (!(p > 0.0) || !std::isfinite(p)) return false;
    const Basis b = basis(s, u, p, t, delay);
    for (std::size_t k = 0; k < y.size(); ++k) {
      double m = 0.0;
      for (std::size_t j = 0; j < b.cols.size(); ++j) m += par[0][1 + j] * b.cols[j][k];
      res[k] = m - y[k];
    }
    return true;
  }
};

/// Throws InputError unless u and y have equal lengths, at least 20 samples, and finite values.
void check_data(std::span<const double> u, std::span<const double> y) {
  if (u.size() != y.size())
    throw InputError("data", std::to_string(u.size()) + " input samples for " + std::to_string(y.size()) +
                                 " outputs; expected equal lengths");
  if (u.size() < 20)
    throw InputError("data", "too short: " + std::to_string(u.size()) + " samples; expected at least 20");
  for (std::size_t k = 0; k < u.size(); ++k)
    if (!std::isfinite(u[k]) || !std::isfinite(y[k]))
      throw InputError("data", "NaN or inf at sample " + std::to_string(k) + "; expected finite data");
}

/// The pole that starts the joint refinement, in [pole_min_per_s, pmax]: variable projection over log p.
double search_pole(ContinuousStructure s, std::span<const double> u, std::span<const double> y, double t,
                   double pmax, const ContinuousFitOptions& o) {
  // Variable projection over log p: grid, then golden section around the best grid point.
  auto cost = [&](double lp) { return project(basis(s, u, std::exp(lp), t, o.delay_samples), y, nullptr); };
  const int ng = 48;
  const double l0 = std::log(o.pole_min_per_s), l1 = std::log(pmax), dl = (l1 - l0) / (ng - 1);
  int best = 0;
  double best_c = std::numeric_limits<double>::infinity();
  for (int i = 0; i < ng; ++i) {
    const double c = cost(l0 + dl * i);
    if (c < best_c) {
      best_c = c;
      best = i;
    }
  }
  double a = l0 + dl * std::max(0, best - 1), b = l0 + dl * std::min(ng - 1, best + 1);
  const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
  double c1 = b - gr * (b - a), c2 = a + gr * (b - a), f1 = cost(c1), f2 = cost(c2);
  for (int it = 0; it < 60 && b - a > 1e-10; ++it) {
    if (f1 < f2) {
      b = c2; c2 = c1; f2 = f1; c1 = b - gr * (b - a); f1 = cost(c1);
    } else {
      a = c1; c1 = c2; f1 = f2; c2 = a + gr * (b - a); f2 = cost(c2);
    }
  }
  return std::exp(0.5 * (a + b));
}

/// The start of the joint refinement, [p0, w...]: the pole and its least-squares weights at that pole.
std::vector<double> start_parameters(ContinuousStructure s, std::span<const double> u, std::span<const double> y,
                                     double p0, double t, std::size_t delay) {
  Eigen::VectorXd w;
  project(basis(s, u, p0, t, delay), y, &w);
  std::vector<double> par(1 + static_cast<std::size_t>(w.size()));
  par[0] = p0;
  for (Eigen::Index j = 0; j < w.size(); ++j) par[1 + static_cast<std::size_t>(j)] = w(j);
  return par;
}

/// Refines [p, w...] in place, all jointly (Ceres, Levenberg–Marquardt on central differences); returns Ceres's
/// summary.
ceres::Solver::Summary refine(ContinuousStructure s, std::span<const double> u, std::span<const double> y, double t,
                              const ContinuousFitOptions& o, std::vector<double>& par) {
  auto* fn = new ceres::DynamicNumericDiffCostFunction<Residual, ceres::CENTRAL>(
      new Residual{s, u, y, t, o.delay_samples});
  fn->AddParameterBlock(static_cast<int>(par.size()));
  fn->SetNumResiduals(static_cast<int>(y.size()));
  ceres::Problem problem;
  problem.AddResidualBlock(fn, nullptr, par.data());
  problem.SetParameterLowerBound(par.data(), 0, 1e-3 * o.pole_min_per_s);  // the pole stays on the left
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  return sum;
}

/// Sets `m` from the fitted [p, w...]: the partial-fraction weights turned into the gain and the zero.
void set_model(ContinuousModel& m, ContinuousStructure s, const std::vector<double>& par, std::size_t delay,
               double t) {
  const double p = par[0];
  m.structure = s;
  m.pole = p;
  m.delay_s = static_cast<double>(delay) * t;
  switch (s) {
    case ContinuousStructure::lag: m.gain = par[1]; break;
    case ContinuousStructure::lead_lag:  // w0 = K, w1 = K (z − p)
      m.gain = par[1];
      m.zero = par[1] != 0.0 ? p + par[2] / par[1] : 0.0;
      break;
    case ContinuousStructure::integrator:  // w1/(s+p) + w2/s = ((w1 + w2) s + w2 p)/(s (s + p))
      m.gain = par[1] + par[2];
      m.zero = m.gain != 0.0 ? par[2] * p / m.gain : 0.0;
      break;
  }
}

/// Fills f.simulated (the fitted model's output, its initial state estimated) and the RMS and mean of y − it.
void simulate(ContinuousFit& f, ContinuousStructure s, std::span<const double> u, std::span<const double> y,
              const std::vector<double>& par, double t, std::size_t delay) {
  const double p = par[0];
  const Basis bb = basis(s, u, p, t, delay);
  f.simulated.assign(y.size(), 0.0);
  double se = 0.0, sum_e = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    for (std::size_t j = 0; j < bb.cols.size(); ++j) f.simulated[k] += par[1 + j] * bb.cols[j][k];
    const double e = y[k] - f.simulated[k];
    se += e * e;
    sum_e += e;
  }
  f.e_rms = std::sqrt(se / static_cast<double>(y.size()));
  f.bias = sum_e / static_cast<double>(y.size());
}

}  // namespace

ContinuousFit fit_continuous(ContinuousStructure s, std::span<const double> u, std::span<const double> y,
                             const ContinuousFitOptions& o) {
  check_data(u, y);
  const double t = o.sample_time_s;
  require_param(std::isfinite(t) && t > 0.0, "sample_time_s", t, "sample_time_s > 0");
  const double pmax = o.pole_max_per_s > 0.0 ? o.pole_max_per_s : 0.5 / t;
  require_param(o.pole_min_per_s > 0.0 && pmax > o.pole_min_per_s, "pole_min_per_s", o.pole_min_per_s,
                "0 < pole_min_per_s < pole_max_per_s");
  const double p0 = search_pole(s, u, y, t, pmax, o);
  std::vector<double> par = start_parameters(s, u, y, p0, t, o.delay_samples);
  const ceres::Solver::Summary sum = refine(s, u, y, t, o, par);

  ContinuousFit f;
  f.iterations = static_cast<int>(sum.iterations.size());
  f.converged = sum.termination_type == ceres::CONVERGENCE;
  set_model(f.model, s, par, o.delay_samples, t);
  simulate(f, s, u, y, par, t, o.delay_samples);
  return f;
}

}  // namespace stc::control
