// Restart, move and ownership: reinit() is a clean restart, a moved integrator keeps working, integrators
// are independent of each other (one context each).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include "sim/integrator/cvode_integrator.hpp"
#include "systems.hpp"

namespace stc::sim {
namespace {

using test::Decay;
using test::Heat;

std::vector<double> run_samples(CvodeIntegrator& integ, int samples) {
  std::vector<double> out;
  for (int k = 1; k <= samples; ++k) {
    integ.advance_to(integ.time() + 1e-3);
    out.insert(out.end(), integ.state().begin(), integ.state().end());
  }
  return out;
}

TEST(CvodeIntegratorLifecycle, ReinitRestartsAsIfNew) {
  const Heat sys(50, 1, 1);
  const std::vector<Heat::Mode> modes = {{0, 1, 1.0}, {0, 40, 0.2}};
  const std::vector<double> u0 = sys.exact(modes, 0.0);

  CvodeIntegrator fresh(sys, 0.0, u0);
  const std::vector<double> first = run_samples(fresh, 30);
  const IntegratorStats st_first = fresh.stats();

  CvodeIntegrator reused(sys, 0.0, u0);
  run_samples(reused, 7);  // some history: step size, order, Jacobian, counters
  reused.reinit(0.0, u0);
  EXPECT_EQ(reused.time(), 0.0);
  EXPECT_EQ(std::vector<double>(reused.state().begin(), reused.state().end()), u0);
  {  // every counter restarts at once, not only after the next step
    const IntegratorStats st = reused.stats();
    EXPECT_EQ(st.steps, 0);
    EXPECT_EQ(st.rhs_evals, 0);
    EXPECT_EQ(st.rhs_evals_jac, 0);
    EXPECT_EQ(st.jac_evals, 0);
    EXPECT_EQ(st.lin_setups, 0);
    EXPECT_EQ(st.newton_iters, 0);
    EXPECT_EQ(st.newton_conv_fails, 0);
    EXPECT_EQ(st.err_test_fails, 0);
    EXPECT_EQ(st.current_time, 0.0);
  }
  const std::vector<double> second = run_samples(reused, 30);
  const IntegratorStats st_second = reused.stats();

  // Bit-identical: deterministic floating point and no state carried over the restart.
  EXPECT_EQ(first, second);
  EXPECT_EQ(st_first.steps, st_second.steps);
  EXPECT_EQ(st_first.rhs_evals, st_second.rhs_evals);
  EXPECT_EQ(st_first.rhs_evals_jac, st_second.rhs_evals_jac);
  EXPECT_EQ(st_first.jac_evals, st_second.jac_evals);
  EXPECT_EQ(st_first.lin_setups, st_second.lin_setups);
  EXPECT_EQ(st_first.newton_iters, st_second.newton_iters);
}

TEST(CvodeIntegratorLifecycle, ReinitAtAnotherTimeAndState) {
  const Decay sys(2.0);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0);
  integ.advance_to(1.0);
  const double y1[] = {4.0};
  integ.reinit(10.0, y1);  // later than any earlier stop time
  EXPECT_EQ(integ.advance_to(10.5), 10.5);
  EXPECT_NEAR(integ.state()[0], 4.0 * std::exp(-1.0), test::error_bound(integ, 4.0 * std::exp(-1.0)));
  integ.reinit(-5.0, y1);  // and earlier
  EXPECT_EQ(integ.advance_to(-4.5), -4.5);
  EXPECT_NEAR(integ.state()[0], 4.0 * std::exp(-1.0), test::error_bound(integ, 4.0 * std::exp(-1.0)));
}

TEST(CvodeIntegratorLifecycle, ReinitFromItsOwnState) {
  // Restarting in place (as after a mode switch of the plant): state() itself may be passed to reinit().
  const Decay sys(1.0);
  const double y0[] = {1.0};
  CvodeIntegrator integ(sys, 0.0, y0);
  integ.advance_to(0.5);
  const double y_half = integ.state()[0];
  // The error carried over the restart decays with y (relative form of error_bound) by e^-0.5 to t = 1.
  const double carried = test::error_bound(integ, std::exp(-0.5)) * std::exp(-0.5);
  integ.reinit(integ.time(), integ.state());
  EXPECT_EQ(integ.time(), 0.5);
  EXPECT_EQ(integ.state()[0], y_half);
  EXPECT_EQ(integ.advance_to(1.0), 1.0);
  EXPECT_NEAR(integ.state()[0], std::exp(-1.0), carried + test::error_bound(integ, std::exp(-1.0)));
}

TEST(CvodeIntegratorLifecycle, MovedIntegratorGoesOn) {
  const Decay sys(1.0);
  const double y0[] = {1.0};
  IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-12;
  CvodeIntegrator a(sys, 0.0, y0, opt);
  a.advance_to(0.5);
  CvodeIntegrator b = std::move(a);  // CVODE's user data (the Impl) did not move
  EXPECT_EQ(b.time(), 0.5);
  EXPECT_EQ(b.advance_to(1.0), 1.0);
  EXPECT_NEAR(b.state()[0], std::exp(-1.0), test::error_bound(b, std::exp(-1.0)));
  CvodeIntegrator c(sys, 0.0, y0);
  c = std::move(b);
  EXPECT_EQ(c.advance_to(2.0), 2.0);
  EXPECT_EQ(c.options().rtol, 1e-8);
}

TEST(CvodeIntegratorLifecycle, IntegratorsOnSeveralThreadsAgree) {
  // One SUNContext per integrator: integrators on different threads share nothing, and each gives the same
  // bits as a single-threaded run.
  const Heat sys(50, 1, 1);
  const std::vector<Heat::Mode> modes = {{0, 1, 1.0}, {0, 3, 0.5}};
  const std::vector<double> u0 = sys.exact(modes, 0.0);
  auto run = [&] {
    CvodeIntegrator integ(sys, 0.0, u0);
    integ.advance_to(0.05);
    return std::vector<double>(integ.state().begin(), integ.state().end());
  };
  const std::vector<double> reference = run();
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back([&r, &run] { r = run(); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, reference);
}

}  // namespace
}  // namespace stc::sim
