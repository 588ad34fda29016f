// Cost of one control-loop tick of the CVODE wrapper at the plant's size: the 1-D heat equation on N = 450
// points (≈ the plant's state count), declared with half-bandwidths 8 (≈ the plant's: the band LU and the
// 17-call difference-quotient Jacobian cost what the plant's will), advanced sample by sample with
// advance_to(k · 1 ms). A 10 Hz boundary drive keeps the solution moving, so every tick does real work
// (a decaying solution would let CVODE coast). Before the timed loop, 100 ticks pass the start-up
// transient (first-step estimate, order ramp-up).
//
// Each case runs on both band LUs (range(2), IntegratorOptions::linear_solver): 0 = LAPACK's dgbtrf/dgbtrs
// (the default), 1 = SUNDIALS' SUNLinSol_Band, which Debian 12 builds without optimisation.
//
// Counters per tick: steps, RHS calls (integrator + Jacobian), Jacobians, Newton matrix set-ups.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/integrator/cvode_integrator.hpp"

namespace {

using stc::sim::CvodeIntegrator;
using stc::sim::IntegratorOptions;
using stc::sim::IntegratorStats;
using stc::sim::LinearSolverKind;
using stc::sim::OdeSystem;
using stc::sim::RhsStatus;

// u_t = u_xx on (0, 1), u(0, t) = sin(2π·10 t), u(1, t) = 0, central differences on N interior points.
// Stiff: eigenvalues from −π² to −4(N+1)² ≈ −8e5 s⁻¹.
class ForcedHeat : public OdeSystem {
 public:
  ForcedHeat(std::size_t n, int declared_bandwidth) : n_(n), bw_(declared_bandwidth) {
    const double h = 1.0 / static_cast<double>(n + 1);
    c_ = 1.0 / (h * h);
  }
  std::size_t size() const override { return n_; }
  int upper_bandwidth() const override { return bw_; }
  int lower_bandwidth() const override { return bw_; }
  RhsStatus rhs(double t, const double* u, double* ut) const override {
    const double left = std::sin(2.0 * std::numbers::pi * 10.0 * t);
    for (std::size_t i = 0; i < n_; ++i) {
      const double l = i > 0 ? u[i - 1] : left;
      const double r = i + 1 < n_ ? u[i + 1] : 0.0;
      ut[i] = c_ * (l - 2.0 * u[i] + r);
    }
    return RhsStatus::ok;
  }

 private:
  std::size_t n_;
  int bw_;
  double c_;
};

// range(0): declared half-bandwidth; range(1), the set-up knobs: 1 = the project's defaults
// (IntegratorOptions{}: Newton matrix set-up at least every 50 steps, Jacobian every 200), 0 = CVODE's own
// (20 and 51), 2 = the project's plus delta_gamma_max_lsetup = 1. The last is there because the stop time at
// each tick shortens the step that lands on it; the γ = h·l0 jump then exceeds CVODE's default 30 % and
// forces a new band LU almost every tick — which is most of the cost.
void BM_heat450_tick(benchmark::State& state) {
  const ForcedHeat sys(450, static_cast<int>(state.range(0)));
  IntegratorOptions opt;
  if (state.range(1) == 0) {
    opt.lsetup_frequency = 0;
    opt.jac_eval_frequency = 0;
  }
  if (state.range(1) == 2) opt.delta_gamma_max_lsetup = 1.0;
  opt.linear_solver = state.range(2) == 0 ? LinearSolverKind::lapack_band : LinearSolverKind::sundials_band;
  const std::vector<double> u0(sys.size(), 0.0);
  CvodeIntegrator integ(sys, 0.0, u0, opt);
  long k = 0;
  for (; k < 100; ++k) integ.advance_to(static_cast<double>(k + 1) * 1e-3);

  const IntegratorStats before = integ.stats();
  for (auto _ : state) {
    ++k;
    benchmark::DoNotOptimize(integ.advance_to(static_cast<double>(k) * 1e-3));
    benchmark::DoNotOptimize(integ.state().data());
  }
  const IntegratorStats after = integ.stats();
  using benchmark::Counter;
  state.counters["steps/tick"] = Counter(static_cast<double>(after.steps - before.steps), Counter::kAvgIterations);
  state.counters["rhs/tick"] =
      Counter(static_cast<double>(after.rhs_evals + after.rhs_evals_jac - before.rhs_evals - before.rhs_evals_jac),
              Counter::kAvgIterations);
  state.counters["jac/tick"] =
      Counter(static_cast<double>(after.jac_evals - before.jac_evals), Counter::kAvgIterations);
  state.counters["setups/tick"] =
      Counter(static_cast<double>(after.lin_setups - before.lin_setups), Counter::kAvgIterations);
  state.counters["newton/tick"] =
      Counter(static_cast<double>(after.newton_iters - before.newton_iters), Counter::kAvgIterations);
  state.counters["fails/tick"] =
      Counter(static_cast<double>(after.err_test_fails + after.newton_conv_fails - before.err_test_fails -
                                  before.newton_conv_fails),
              Counter::kAvgIterations);
}
BENCHMARK(BM_heat450_tick)
    ->ArgNames({"bandwidth", "knobs", "solver"})
    ->Args({8, 1, 0})->Args({8, 1, 1})  // the headline: the plant's size and bandwidth, the project's defaults
    ->Args({8, 0, 0})->Args({8, 0, 1})  // the same with CVODE's set-up/Jacobian frequencies
    ->Args({8, 2, 0})->Args({8, 2, 1})  // the project's defaults + delta_gamma_max_lsetup = 1
    ->Args({1, 1, 0})->Args({1, 1, 1})  // the heat equation's true (tridiagonal) bandwidth
    ->Unit(benchmark::kMicrosecond);

}  // namespace
