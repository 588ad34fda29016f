// The two band LUs behind the Newton iteration (IntegratorOptions::linear_solver): LAPACK's dgbtrf/dgbtrs,
// the default, and SUNDIALS' SUNLinSol_Band. Both factor the same band matrix with partial pivoting, so on
// the same system they must give the same solution within the integration's accuracy and statistics of the
// same order (the two solves agree to rounding; the rounding then takes the step sequences apart, so the
// solutions differ by the integrations' own global errors). An exactly singular Newton matrix must
// be a recoverable failure on both — CVODE cuts the step and retries — never a crash or a hard error.
//
// The systems cover both symmetric and asymmetric bandwidths (a KL/KU mix-up in the LAPACK call would go
// unseen with mu = ml) and matrices smaller than their fill-in (N − 1 < mu + ml). The factorisation itself,
// entry by entry, is tested in test_lapack_band_solver.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "sim/integrator/cvode_integrator.hpp"
#include "systems.hpp"

namespace stc::sim {
namespace {

using test::Decay;
using test::error_bound;
using test::Heat;
using test::Oscillator;

const char* name(LinearSolverKind k) { return k == LinearSolverKind::lapack_band ? "lapack" : "sundials"; }

IntegratorOptions with_solver(LinearSolverKind k, double rtol = 1e-7, double atol = 1e-10) {
  IntegratorOptions o;
  o.rtol = rtol;
  o.atol = atol;
  o.linear_solver = k;
  return o;
}

double max_abs(std::span<const double> v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

/// u_t + c u_x = D u_xx on (0, 1), u = 0 at both ends, on M interior points: second-order upwind advection
/// (3u_i − 4u_{i−1} + u_{i−2}) / 2h and central diffusion. Its Jacobian is non-symmetric with true
/// bandwidths mu = 1, ml = 2; `mu`, `ml` set the declared ones (≥ those).
class AdvectionDiffusion : public OdeSystem {
 public:
  AdvectionDiffusion(std::size_t points, int mu, int ml) : m_(points), mu_(mu), ml_(ml) {
    const double h = 1.0 / static_cast<double>(m_ + 1);
    a_ = kC / (2.0 * h);
    d_ = kD / (h * h);
  }
  std::size_t size() const override { return m_; }
  int upper_bandwidth() const override { return mu_; }
  int lower_bandwidth() const override { return ml_; }
  RhsStatus rhs(double /*t*/, const double* u, double* ut) const override {
    auto at = [&](std::size_t i, int offset) {  // u_{i+offset}, 0 outside the grid
      const auto j = static_cast<long>(i) + offset;
      return j >= 0 && j < static_cast<long>(m_) ? u[j] : 0.0;
    };
    for (std::size_t i = 0; i < m_; ++i)
      ut[i] = -a_ * (3.0 * u[i] - 4.0 * at(i, -1) + at(i, -2)) + d_ * (at(i, -1) - 2.0 * u[i] + at(i, 1));
    return RhsStatus::ok;
  }
  std::vector<double> initial() const {  // a smooth bump in the left half
    std::vector<double> u(m_, 0.0);
    for (std::size_t i = 0; i < m_; ++i) {
      const double x = static_cast<double>(i + 1) / static_cast<double>(m_ + 1);
      if (x < 0.5) u[i] = std::pow(std::sin(2.0 * std::numbers::pi * x), 2);
    }
    return u;
  }

 private:
  static constexpr double kC = 1.0, kD = 0.01;
  std::size_t m_;
  int mu_, ml_;
  double a_, d_;
};

// Runs `sys` from u0 on both solvers to the same sample times and checks that they agree: at every sample
// within 100 local tolerances rtol·max|y| + atol, and in the statistics within 20 %. Two correct integrations
// whose step sequences part at a rounding differ by their global errors, measured at 0.06-15 tolerances here
// (15: the undamped oscillator after two periods); a bandwidth mixed up or a wrong pivot gives differences of
// order one, 10⁵-10⁷ tolerances, and Newton iterations that fail to converge.
void expect_same_on_both(const OdeSystem& sys, const std::vector<double>& u0, double dt, int samples,
                         const char* label) {
  CvodeIntegrator lapack(sys, 0.0, u0, with_solver(LinearSolverKind::lapack_band));
  CvodeIntegrator sundials(sys, 0.0, u0, with_solver(LinearSolverKind::sundials_band));
  const IntegratorOptions& o = lapack.options();
  double worst = 0.0;  // max difference / tolerance
  for (int k = 1; k <= samples; ++k) {
    const double t = dt * k;
    ASSERT_EQ(lapack.advance_to(t), t);
    ASSERT_EQ(sundials.advance_to(t), t);
    const auto a = lapack.state(), b = sundials.state();
    double diff = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) diff = std::max(diff, std::fabs(a[i] - b[i]));
    worst = std::max(worst, diff / (o.rtol * max_abs(b) + o.atol));
  }
  const IntegratorStats sa = lapack.stats(), sb = sundials.stats();
  std::printf("%s: max |lapack - sundials| = %.3g of the tolerance; steps %ld/%ld, setups %ld/%ld, "
              "newton %ld/%ld, conv fails %ld/%ld\n",
              label, worst, sa.steps, sb.steps, sa.lin_setups, sb.lin_setups, sa.newton_iters, sb.newton_iters,
              sa.newton_conv_fails, sb.newton_conv_fails);
  EXPECT_LE(worst, 100.0) << label;
  auto same_order = [&](long x, long y, const char* what) {
    EXPECT_GE(static_cast<double>(x), 0.8 * static_cast<double>(y)) << label << ": " << what;
    EXPECT_LE(static_cast<double>(x), 1.25 * static_cast<double>(y)) << label << ": " << what;
  };
  same_order(sa.steps, sb.steps, "steps");
  same_order(sa.lin_setups, sb.lin_setups, "Newton matrix set-ups");
  same_order(sa.newton_iters, sb.newton_iters, "Newton iterations");
  same_order(sa.jac_evals, sb.jac_evals, "Jacobians");
  // Linear problems with the exact (difference-quotient) Jacobian: a wrong factorisation would show here
  // first, as Newton iterations that fail to converge.
  EXPECT_EQ(sa.newton_conv_fails, sb.newton_conv_fails) << label;
}

// ---------------------------------------------------------------------------------------------------------

TEST(CvodeIntegratorLinearSolver, LapackIsTheDefault) {
  EXPECT_EQ(IntegratorOptions{}.linear_solver, LinearSolverKind::lapack_band);
  const Decay sys(1.0);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0);
  EXPECT_EQ(integ.options().linear_solver, LinearSolverKind::lapack_band);
}

TEST(CvodeIntegratorLinearSolver, HeatEquationAgreesAndIsExactOnBoth) {
  // The heat equations of test_accuracy.cpp: tridiagonal, declared at the plant's bandwidth 8 (the band
  // holds zeros beyond the first diagonals), and two interleaved chains (couplings at ±2 only).
  struct Case {
    Heat sys;
    std::vector<Heat::Mode> modes;
    const char* label;
  };
  const std::vector<Case> cases = {
      {Heat(50, 1, 1), {{0, 1, 1.0}, {0, 3, 0.5}, {0, 40, 0.2}}, "heat N=50 bw 1"},
      {Heat(60, 1, 8), {{0, 1, 1.0}, {0, 3, 0.5}, {0, 50, 0.2}}, "heat N=60 bw 8"},
      {Heat(25, 2, 2), {{0, 1, 1.0}, {0, 20, 0.3}, {1, 2, 0.8}, {1, 5, 0.4}}, "heat 2x25 interleaved bw 2"},
  };
  for (const Case& c : cases) {
    const std::vector<double> u0 = c.sys.exact(c.modes, 0.0);
    expect_same_on_both(c.sys, u0, 0.01, 10, c.label);
    // And each is right against the exact solution (maximum principle: |u| ≤ max|u0| bounds the scale).
    for (LinearSolverKind k : {LinearSolverKind::lapack_band, LinearSolverKind::sundials_band}) {
      CvodeIntegrator integ(c.sys, 0.0, u0, with_solver(k));
      ASSERT_EQ(integ.advance_to(0.1), 0.1);
      const std::vector<double> ue = c.sys.exact(c.modes, 0.1);
      double err = 0.0;
      for (std::size_t i = 0; i < ue.size(); ++i) err = std::max(err, std::fabs(integ.state()[i] - ue[i]));
      EXPECT_LT(err, error_bound(integ, max_abs(u0))) << c.label << " on " << name(k);
    }
  }
}

TEST(CvodeIntegratorLinearSolver, AsymmetricBandwidthsAgree) {
  // Non-symmetric Jacobian, mu ≠ ml: the true bandwidths (1, 2), and wider declared ones either way round.
  const AdvectionDiffusion exact_band(60, 1, 2), wide_upper(60, 4, 2), wide_lower(60, 1, 5);
  expect_same_on_both(exact_band, exact_band.initial(), 0.02, 15, "advection-diffusion mu 1 ml 2");
  expect_same_on_both(wide_upper, wide_upper.initial(), 0.02, 15, "advection-diffusion mu 4 ml 2");
  expect_same_on_both(wide_lower, wide_lower.initial(), 0.02, 15, "advection-diffusion mu 1 ml 5");
}

TEST(CvodeIntegratorLinearSolver, MatricesSmallerThanTheirFillInAgree) {
  // N = 1 (a 1×1 band) and N = 2 with mu = ml = 1: the fill-in rows (mu + ml = 2 > N − 1) lie partly outside
  // the matrix — LAPACK's LDAB ≥ 2·KL + KU + 1 still holds with SUNDIALS' storage.
  const Decay decay(10.0);
  expect_same_on_both(decay, {1.0}, 0.05, 10, "decay N=1");
  const Oscillator osc(2.0 * std::numbers::pi);
  expect_same_on_both(osc, {1.0, 0.0}, 0.1, 20, "oscillator N=2");
}

TEST(CvodeIntegratorLinearSolver, InvalidKindIsAnInputError) {
  const Decay sys(1.0);
  const double y0[] = {1.0};
  IntegratorOptions o;
  o.linear_solver = static_cast<LinearSolverKind>(7);
  try {
    CvodeIntegrator integ(sys, 0.0, y0, o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "linear_solver");
    EXPECT_NE(std::string(e.what()).find("expected lapack_band or sundials_band"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------------------
// A singular Newton matrix

/// y0' = y1' = −H (y0 + y1), y2' = −y2, from (1, −1, 1): y0 + y1 stays exactly 0, so y = (1, −1, e^{−t}).
/// The difference-quotient Jacobian computes rows 0 and 1 from one expression, so they are equal bit for
/// bit, J ≈ −H in the 2×2 block; the Newton matrix I − γJ there is (1 + γH, γH; γH, 1 + γH). Once γH ≥ 2^54
/// the 1s are below half an ulp and the two rows are identical: singular purely because the step is too
/// large for the stiffness, which is what CVODE's recovery (cut h, new Jacobian, retry) is for. Whether the
/// LU then meets an exactly zero pivot depends on one rounding — the multiplier x·(1/x) is 1 or 1 − 2^−53 —
/// so some of these matrices factor (with a tiny pivot; the block's residual is 0, so Newton still
/// converges) and the others fail. With H = 1e20 many set-ups at γ ≳ 1.8e-4 s fail (124 of 201 below); with
/// H = 1e300 all ten tries of the first step do (each retry scales γ by exactly 1/4, keeping the rounding).
/// The block never produces a non-converging Newton iteration, so every convergence failure counted is a
/// singular factorisation.
class SingularWhenStepIsLarge : public OdeSystem {
 public:
  explicit SingularWhenStepIsLarge(double stiffness) : h_(stiffness) {}
  std::size_t size() const override { return 3; }
  int upper_bandwidth() const override { return 1; }
  int lower_bandwidth() const override { return 1; }
  RhsStatus rhs(double /*t*/, const double* y, double* ydot) const override {
    ydot[0] = -h_ * (y[0] + y[1]);
    ydot[1] = -h_ * (y[0] + y[1]);
    ydot[2] = -y[2];
    return RhsStatus::ok;
  }

 private:
  double h_;
};

class CvodeIntegratorSingular : public ::testing::TestWithParam<LinearSolverKind> {};

TEST_P(CvodeIntegratorSingular, SingularNewtonMatrixIsRetriedWithASmallerStep) {
  const double y0[] = {1.0, -1.0, 1.0};
  IntegratorOptions o;
  o.linear_solver = GetParam();
  // Control: at H = 1 the matrix is never singular and Newton never fails.
  const SingularWhenStepIsLarge mild(1.0);
  CvodeIntegrator control(mild, 0.0, y0, o);
  ASSERT_EQ(control.advance_to(0.05), 0.05);
  EXPECT_EQ(control.stats().newton_conv_fails, 0);

  const SingularWhenStepIsLarge stiff(1e20);
  CvodeIntegrator integ(stiff, 0.0, y0, o);
  ASSERT_EQ(integ.advance_to(0.05), 0.05);  // no exception: every singular LU was recovered from
  const IntegratorStats st = integ.stats();
  std::printf("%s: singular LU retried: %ld conv fails in %ld steps, %ld set-ups\n", name(GetParam()),
              st.newton_conv_fails, st.steps, st.lin_setups);
  EXPECT_GT(st.newton_conv_fails, 0);  // the singular factorisations, each followed by a smaller step
  EXPECT_EQ(integ.state()[0], 1.0);    // exact: the block's residual is 0 and the solves return 0
  EXPECT_EQ(integ.state()[1], -1.0);
  EXPECT_NEAR(integ.state()[2], std::exp(-0.05), error_bound(integ, 1.0));
}

TEST_P(CvodeIntegratorSingular, AlwaysSingularEndsInAConvergenceFailureNotACrash) {
  const SingularWhenStepIsLarge sys(1e300);
  const double y0[] = {1.0, -1.0, 1.0};
  IntegratorOptions o;
  o.linear_solver = GetParam();
  CvodeIntegrator integ(sys, 0.0, y0, o);
  try {
    integ.advance_to(1.0);
    FAIL() << "no IntegratorError";
  } catch (const IntegratorError& e) {
    // Recoverable failures until CVODE's limit of 10 per step (CV_CONV_FAILURE); an unrecoverable linear
    // solver error would have been CV_LSETUP_FAIL at the first try.
    EXPECT_EQ(e.flag_name(), "CV_CONV_FAILURE") << e.what();
    EXPECT_EQ(e.t(), 0.0);
  }
  EXPECT_EQ(integ.stats().newton_conv_fails, 10);
  EXPECT_EQ(integ.time(), 0.0);
  // The integrator is intact: a restart on the same system fails the same way, no worse.
  integ.reinit(0.0, y0);
  EXPECT_THROW(integ.advance_to(1.0), IntegratorError);
}

INSTANTIATE_TEST_SUITE_P(BothSolvers, CvodeIntegratorSingular,
                         ::testing::Values(LinearSolverKind::lapack_band, LinearSolverKind::sundials_band),
                         [](const ::testing::TestParamInfo<LinearSolverKind>& p) {
                           return std::string(name(p.param));
                         });

}  // namespace
}  // namespace stc::sim
