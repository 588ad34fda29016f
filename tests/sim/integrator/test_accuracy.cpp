// The integrator against ODEs with exact solutions: the answer is right to a bound derived from rtol/atol,
// the band path (declared bandwidths → band matrix → difference-quotient Jacobian) is the one CVODE uses,
// sample instants are hit exactly, roots are located.
//
// Error bounds: test::error_bound (systems.hpp) — steps × √n × (rtol·scale + atol) × 2, the sum of the
// local errors CVODE accepts, valid for these non-expanding flows. Each test prints the observed error as a
// fraction of it. A wrong wrapper (tolerances not passed: see ErrorShrinksWithTolerance; a stop time missed,
// a wrong time returned: checked exactly) is off by far more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "sim/integrator/cvode_integrator.hpp"
#include "systems.hpp"

namespace stc::sim {
namespace {

using test::Decay;
using test::Heat;
using test::Oscillator;
using test::error_bound;

double max_abs_diff(std::span<const double> a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

IntegratorOptions tight(double rtol, double atol) {
  IntegratorOptions o;
  o.rtol = rtol;
  o.atol = atol;
  return o;
}

// ---------------------------------------------------------------------------------------------------------

TEST(CvodeIntegrator, ExponentialDecayMatchesExp) {
  const Decay sys(10.0);
  const double y0[] = {1.0};
  const auto opt = tight(1e-7, 1e-12);
  CvodeIntegrator integ(sys, 0.0, y0, opt);
  double worst = 0.0;  // error / bound
  for (int i = 1; i <= 20; ++i) {
    const double t = 0.05 * i;  // to y = e^-10 ≈ 4.5e-5
    ASSERT_EQ(integ.advance_to(t), t);
    const double ye = sys.exact(t);
    worst = std::max(worst, std::fabs(integ.state()[0] - ye) / error_bound(integ, ye));  // relative form
  }
  EXPECT_LT(worst, 1.0);
  std::printf("decay: worst error = %.3f of the bound (%ld steps)\n", worst, integ.stats().steps);
}

TEST(CvodeIntegrator, ErrorShrinksWithTolerance) {
  // Tolerance proportionality: the options really reach CVODE. BDF2's error goes roughly as rtol (CVODE
  // picks h ∝ rtol^(1/(q+1)), making the local error ∝ rtol), so 1000× tighter must give far smaller error.
  const Decay sys(3.0);
  const double y0[] = {1.0};
  auto error_at = [&](double rtol) {
    CvodeIntegrator integ(sys, 0.0, y0, tight(rtol, rtol * 1e-6));
    integ.advance_to(1.0);
    return std::fabs(integ.state()[0] - sys.exact(1.0));
  };
  const double coarse = error_at(1e-4), fine = error_at(1e-7);
  std::printf("decay: error at rtol 1e-4 = %.3g, at 1e-7 = %.3g\n", coarse, fine);
  EXPECT_LT(fine, coarse / 100.0);
  EXPECT_GT(coarse, 0.0);
}

TEST(CvodeIntegrator, HarmonicOscillatorOverFivePeriods) {
  const Oscillator sys(2.0 * std::numbers::pi);  // 1 Hz
  const double y0[] = {1.0, 0.0};
  IntegratorOptions opt = tight(1e-8, 1e-10);
  opt.max_order = 5;  // BDF1/2 damp oscillations heavily; the wrapper must pass the order cap through
  CvodeIntegrator integ(sys, 0.0, y0, opt);
  double worst = 0.0;
  for (int i = 1; i <= 50; ++i) {  // every 0.1 s over 5 periods
    const double t = 0.1 * i;
    ASSERT_EQ(integ.advance_to(t), t);
    const double wt = sys.omega() * t;
    worst = std::max(worst, std::hypot(integ.state()[0] - std::cos(wt), integ.state()[1] + std::sin(wt)));
  }
  const IntegratorStats st = integ.stats();
  const double bound = error_bound(integ, 1.0);  // a rotation: |y_i| ≤ 1 throughout
  std::printf("oscillator: error %.3g, bound %.3g (%ld steps, last order %d)\n", worst, bound, st.steps,
              st.last_order);
  EXPECT_LT(worst, bound);
  EXPECT_GT(st.last_order, 2);  // max_order 5 was applied
  EXPECT_LE(st.last_order, 5);
}

TEST(CvodeIntegrator, MaxOrderIsRespected) {
  const Oscillator sys(2.0 * std::numbers::pi);
  const double y0[] = {1.0, 0.0};
  IntegratorOptions opt = tight(1e-8, 1e-10);
  opt.max_order = 2;
  CvodeIntegrator integ(sys, 0.0, y0, opt);
  integ.advance_to(1.0);
  EXPECT_EQ(integ.stats().last_order, 2);
}

// The 1-D heat equation: stiff (|λ_max/λ_min| ≈ 10³ at M = 50) and banded. Checks the answer and that the
// Jacobian is the band difference quotient CVODE builds from the declared bandwidths: it costs exactly
// min(mu + ml + 1, N) RHS calls per Jacobian (CVODE's grouped columns).
void check_heat(const Heat& sys, const std::vector<Heat::Mode>& modes, int declared) {
  const std::vector<double> u0 = sys.exact(modes, 0.0);
  const auto opt = tight(1e-7, 1e-10);
  CvodeIntegrator integ(sys, 0.0, u0, opt);
  // The discrete heat equation obeys a maximum principle: |u_i(t)| ≤ max|u0| bounds every step's scale.
  const double scale = std::fabs(*std::max_element(u0.begin(), u0.end(), [](double a, double b) {
    return std::fabs(a) < std::fabs(b);
  }));
  double worst = 0.0;
  for (int i = 1; i <= 10; ++i) {
    const double t = 0.01 * i;
    ASSERT_EQ(integ.advance_to(t), t);
    worst = std::max(worst, max_abs_diff(integ.state(), sys.exact(modes, t)) / error_bound(integ, scale));
  }
  const IntegratorStats st = integ.stats();
  std::printf("heat N=%zu declared %d: worst error = %.4f of the bound; %ld steps, %ld jac, %ld rhs_jac, %ld newton, "
              "%ld conv fails\n",
              sys.size(), declared, worst, st.steps, st.jac_evals, st.rhs_evals_jac, st.newton_iters,
              st.newton_conv_fails);
  EXPECT_LT(worst, 1.0);
  ASSERT_GT(st.jac_evals, 0);
  EXPECT_EQ(st.rhs_evals_jac, st.jac_evals * std::min<long>(2 * declared + 1, static_cast<long>(sys.size())));
  // A linear problem with its exact Jacobian: Newton converges in about one iteration per step and never
  // fails. A Jacobian missing couplings (a band declared too narrow) fails this.
  EXPECT_EQ(st.newton_conv_fails, 0);
  EXPECT_LT(static_cast<double>(st.newton_iters), 1.5 * static_cast<double>(st.steps));
}

TEST(CvodeIntegrator, HeatEquationTridiagonal) {
  // λ_1 ≈ −9.9, λ_40 ≈ −9.2e3: the stiff mode is gone within a millisecond, the slow one decays by e^-1.
  const Heat sys(50, 1, 1);
  check_heat(sys, {{0, 1, 1.0}, {0, 3, 0.5}, {0, 40, 0.2}}, 1);
}

TEST(CvodeIntegrator, TridiagonalDeclaredWithBandwidthTwo) {
  // Declaring more than the true bandwidth is allowed: the extra diagonals hold zeros, at 5 RHS per Jacobian.
  const Heat sys(50, 1, 2);
  check_heat(sys, {{0, 1, 1.0}, {0, 3, 0.5}, {0, 40, 0.2}}, 2);
}

TEST(CvodeIntegrator, InterleavedSystemWithTrueBandwidthTwo) {
  // Two 25-point chains interleaved: state j couples to j ± 2 only. Any mix-up of mu/ml or of the band
  // storage would drop those couplings from the Jacobian.
  const Heat sys(25, 2, 2);
  check_heat(sys, {{0, 1, 1.0}, {0, 20, 0.3}, {1, 2, 0.8}, {1, 5, 0.4}}, 2);
}

TEST(CvodeIntegrator, TooNarrowBandIsStillCorrectButCostsNewtonIterations) {
  // The same interleaved system declared tridiagonal: the Jacobian misses every true coupling. CVODE still
  // converges (modified Newton only needs an approximate Jacobian) but it shows in the iterations: this is
  // the control experiment for the Newton check in check_heat.
  const Heat sys(25, 2, 1);
  const std::vector<Heat::Mode> modes = {{0, 1, 1.0}, {0, 20, 0.3}, {1, 2, 0.8}, {1, 5, 0.4}};
  const std::vector<double> u0 = sys.exact(modes, 0.0);
  CvodeIntegrator integ(sys, 0.0, u0, tight(1e-7, 1e-10));
  try {
    integ.advance_to(0.1);
  } catch (const IntegratorError&) {
    SUCCEED() << "too narrow a band may also fail outright";
    return;
  }
  const IntegratorStats st = integ.stats();
  std::printf("too narrow: %ld steps, %ld newton, %ld conv fails\n", st.steps, st.newton_iters,
              st.newton_conv_fails);
  EXPECT_TRUE(st.newton_conv_fails > 0 ||
              static_cast<double>(st.newton_iters) >= 1.5 * static_cast<double>(st.steps));
}

TEST(CvodeIntegrator, PerComponentAbsoluteTolerance) {
  const Heat sys(25, 2, 2);
  const std::vector<Heat::Mode> modes = {{0, 1, 1.0}, {1, 2, 0.8}};
  const std::vector<double> u0 = sys.exact(modes, 0.0);
  IntegratorOptions opt = tight(1e-7, 0.0);
  opt.atol_per_component.assign(sys.size(), 1e-10);
  CvodeIntegrator integ(sys, 0.0, u0, opt);
  ASSERT_EQ(integ.advance_to(0.05), 0.05);
  EXPECT_LT(max_abs_diff(integ.state(), sys.exact(modes, 0.05)), error_bound(integ, 1.0));
}

// ---------------------------------------------------------------------------------------------------------
// Stop times

TEST(CvodeIntegrator, SampleInstantsAreHitExactly) {
  // The control loop's pattern: advance_to(k · 1 ms) for k = 1, 2, ... Each call must return exactly the
  // requested double (CVODE's stop time lands on it; no interpolation error in t), and the state there must
  // be the solution at that instant.
  const Decay sys(5.0);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0, tight(1e-6, 1e-12));
  double worst = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * 1e-3;  // computed, not accumulated: the caller's exact instants
    ASSERT_EQ(integ.advance_to(t), t) << "k = " << k;
    ASSERT_EQ(integ.time(), t);
    EXPECT_FALSE(integ.root_found());
    worst = std::max(worst, std::fabs(integ.state()[0] - sys.exact(t)) / error_bound(integ, sys.exact(t)));
  }
  EXPECT_LT(worst, 1.0);
  const IntegratorStats st = integ.stats();
  // At least one step per sample: a stop time forbids stepping across an instant.
  EXPECT_GE(st.steps, 1000);
  EXPECT_EQ(st.current_time, 1.0);  // CVODE's own t_n is the last stop time, not beyond it
}

// ---------------------------------------------------------------------------------------------------------
// Dense output: stepping across the requested instants up to a later stop time

/// Decay that records the latest time its right-hand side was asked at.
class WatchedDecay final : public OdeSystem {
 public:
  explicit WatchedDecay(double k) : k_(k) {}
  std::size_t size() const override { return 1; }
  int upper_bandwidth() const override { return 0; }
  int lower_bandwidth() const override { return 0; }
  RhsStatus rhs(double t, const double* y, double* ydot) const override {
    latest_ = std::max(latest_, t);
    ydot[0] = -k_ * y[0];
    return RhsStatus::ok;
  }
  double exact(double t) const { return std::exp(-k_ * t); }
  mutable double latest_ = -1e300;

 private:
  double k_;
};

TEST(CvodeIntegrator, DenseOutputBetweenStepsMeetsTheBound) {
  // 10 kHz samples, each read off the dense output while CVODE steps freely up to a stop time 18 ms ahead
  // (the plant's pattern): the samples are the solution to the same bound as step ends, CVODE takes far
  // fewer steps than there are samples, and never evaluates the system beyond the stop time.
  const WatchedDecay sys(5.0);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0, tight(1e-6, 1e-12));
  double worst = 0.0;
  for (int k = 1; k <= 10000; ++k) {
    const double t = k * 1e-4, t_stop = (k + 180) * 1e-4;
    ASSERT_EQ(integ.advance_to(t, t_stop), t) << "k = " << k;
    ASSERT_EQ(integ.time(), t);
    ASSERT_LE(sys.latest_, t_stop);
    worst = std::max(worst, std::fabs(integ.state()[0] - sys.exact(t)) / error_bound(integ, sys.exact(t)));
  }
  const IntegratorStats st = integ.stats();
  std::printf("dense output: worst error %.3f of the bound, %ld steps for 10000 samples\n", worst, st.steps);
  EXPECT_LT(worst, 1.0);
  EXPECT_LT(st.steps, 1000);  // against ≥ 10000 with a stop at every sample
  EXPECT_GE(st.current_time, 1.0);  // CVODE's own t_n may lie beyond the last sample
}

TEST(CvodeIntegrator, DenseOutputRefusesAStopTimeBeforeTheOutput) {
  const Decay sys(1.0);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0, tight(1e-6, 1e-12));
  EXPECT_THROW(integ.advance_to(0.2, 0.1), InputError);
  EXPECT_EQ(integ.advance_to(0.1, 0.5), 0.1);
  // An output CVODE's steps already cover is an interpolation: no new step.
  const long steps = integ.stats().steps;
  const double covered = integ.stats().current_time;
  EXPECT_EQ(integ.advance_to(0.5 * (0.1 + covered), 0.5), 0.5 * (0.1 + covered));
  EXPECT_EQ(integ.stats().steps, steps);
}

TEST(CvodeIntegrator, AdvanceToCurrentTimeIsANoOp) {
  const Decay sys(1.0);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.25, y0);
  EXPECT_EQ(integ.advance_to(0.25), 0.25);  // no CVODE call: it would refuse a zero-length first step
  EXPECT_EQ(integ.state()[0], 1.0);
  EXPECT_EQ(integ.stats().steps, 0);
  ASSERT_EQ(integ.advance_to(0.5), 0.5);
  EXPECT_EQ(integ.advance_to(0.5), 0.5);
}

TEST(CvodeIntegrator, NonzeroStartTime) {
  const Decay sys(2.0);
  const double y0[] = {3.0};
  CvodeIntegrator integ(sys, 100.0, y0, tight(1e-7, 1e-12));
  ASSERT_EQ(integ.advance_to(100.5), 100.5);
  EXPECT_NEAR(integ.state()[0], 3.0 * std::exp(-1.0), error_bound(integ, 3.0 * std::exp(-1.0)));
}

// ---------------------------------------------------------------------------------------------------------
// Statistics

TEST(CvodeIntegrator, StatsAreConsistent) {
  const Heat sys(50, 1, 1);
  const std::vector<Heat::Mode> modes = {{0, 1, 1.0}, {0, 40, 0.2}};
  const std::vector<double> u0 = sys.exact(modes, 0.0);
  CvodeIntegrator integ(sys, 0.0, u0);
  EXPECT_EQ(integ.stats().steps, 0);
  for (int k = 1; k <= 20; ++k) integ.advance_to(k * 1e-3);
  const IntegratorStats st = integ.stats();
  EXPECT_GT(st.steps, 0);
  EXPECT_GE(st.rhs_evals, st.steps);         // at least one RHS per step (the Newton residual)
  EXPECT_GE(st.newton_iters, st.steps);      // at least one Newton iteration per step
  EXPECT_GE(st.lin_setups, 1);               // the first step sets up the Newton matrix
  EXPECT_GE(st.jac_evals, 1);
  EXPECT_LE(st.jac_evals, st.lin_setups);    // a Jacobian is evaluated only in a set-up
  EXPECT_EQ(st.rhs_evals_jac, 3 * st.jac_evals);
  EXPECT_EQ(st.root_evals, 0);               // no root functions
  EXPECT_GT(st.last_step, 0.0);
  EXPECT_LE(st.last_step, 1e-3);             // stop times every 1 ms cap the steps that reach them
  EXPECT_GT(st.current_step, 0.0);
  EXPECT_EQ(st.current_time, 0.02);
  EXPECT_GE(st.last_order, 1);
  EXPECT_LE(st.last_order, 2);               // the default order cap
  // The Heat system counts its own calls: every one is accounted for by CVODE's two counters.
  EXPECT_EQ(sys.calls, st.rhs_evals + st.rhs_evals_jac);
}

// ---------------------------------------------------------------------------------------------------------
// Roots

TEST(CvodeIntegrator, RootOfDecayIsLocated) {
  // y = e^{-kt} crosses 0.5 at t* = ln 2 / k.
  const double k = 4.0;
  const Decay sys(k, 0.5);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0, tight(1e-8, 1e-12));
  const double tr = integ.advance_to(1.0);
  ASSERT_TRUE(integ.root_found());
  EXPECT_EQ(integ.root_info(), std::vector<int>{-1});  // g = y − 0.5 decreasing
  EXPECT_EQ(integ.time(), tr);
  // CVODE finds the root of g on its interpolant to ~100 ulp of t; what remains is the solution's own error,
  // δy ≤ error_bound, which moves the crossing by δy / |y'| = δy / (k · 0.5).
  const double t_star = std::log(2.0) / k;
  const double dy = error_bound(integ, 0.5);
  EXPECT_NEAR(tr, t_star, dy / (k * 0.5) + 1e-12);
  EXPECT_NEAR(integ.state()[0], 0.5, dy);
  std::printf("root: t error %.3g, bound %.3g\n", tr - t_star, dy / (k * 0.5));
  EXPECT_GT(integ.stats().root_evals, 0);

  // Going on from the root reaches t_out with no second root.
  EXPECT_EQ(integ.advance_to(1.0), 1.0);
  EXPECT_FALSE(integ.root_found());
  EXPECT_EQ(integ.root_info(), std::vector<int>{0});
  EXPECT_NEAR(integ.state()[0], sys.exact(1.0), error_bound(integ, sys.exact(1.0)));
}

TEST(CvodeIntegrator, AfterARootAnEarlierSampleIsInterpolated) {
  // After a root return CVODE's internal time may be past the root; a t_out between the two is reached by
  // interpolation (no stop time can be set behind t_n).
  const double k = 4.0;
  const Decay sys(k, 0.5);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0, tight(1e-8, 1e-12));
  const double tr = integ.advance_to(1.0);
  ASSERT_TRUE(integ.root_found());
  const double tn = integ.stats().current_time;
  ASSERT_GE(tn, tr);
  const double t_mid = tn > tr ? 0.5 * (tr + tn) : tr + 1e-3;
  EXPECT_EQ(integ.advance_to(t_mid), t_mid);
  EXPECT_NEAR(integ.state()[0], sys.exact(t_mid), error_bound(integ, 0.5));
  EXPECT_EQ(integ.advance_to(0.5), 0.5);
}

}  // namespace
}  // namespace stc::sim
