// How the integrator fails: CVODE errors become an IntegratorError that names the flag, the time and the
// step; exceptions from the system surface unchanged; a system that refuses non-physical trial states still
// integrates; bad arguments are InputErrors that name the parameter.
#include <gtest/gtest.h>

#include "tests/common/expect_input_error.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "sim/integrator/cvode_integrator.hpp"
#include "systems.hpp"

namespace stc::sim {
namespace {

using test::Decay;
using test::Heat;
using test::Scalar;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kOne[] = {1.0};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Runs f, which must throw an IntegratorError, and returns it.
template <class F>
IntegratorError integrator_error(F&& f) {
  try {
    f();
  } catch (const IntegratorError& e) {
    return e;
  }
  ADD_FAILURE() << "no IntegratorError";
  return IntegratorError(0, "none", 0.0, 0.0, "");
}

bool is_rhs_failure(const std::string& name) {
  return name == "CV_FIRST_RHSFUNC_ERR" || name == "CV_REPTD_RHSFUNC_ERR" || name == "CV_UNREC_RHSFUNC_ERR";
}

// ---------------------------------------------------------------------------------------------------------
// The right-hand side refuses

TEST(CvodeIntegratorFailure, AlwaysRecoverableFailsAtTheFirstCall) {
  const Scalar sys([](double, double, double&) { return RhsStatus::recoverable; });
  CvodeIntegrator integ(sys, 0.0, kOne);
  const IntegratorError e = integrator_error([&] { integ.advance_to(1.0); });
  // CVODE calls f(t0, y0) before the first step; a recoverable failure there cannot be retried.
  EXPECT_EQ(e.flag_name(), "CV_FIRST_RHSFUNC_ERR");
  EXPECT_EQ(e.flag(), -9);
  EXPECT_EQ(e.t(), 0.0);
  const std::string what = e.what();
  EXPECT_TRUE(contains(what, "CVODE failed: CV_FIRST_RHSFUNC_ERR (flag -9) at t = 0 s, h = ")) << what;
  EXPECT_TRUE(contains(what, "CVode: ")) << what;  // CVODE's own message, captured (not printed)
  EXPECT_LT(sys.calls, 10);
  // The state is left at the last good point.
  EXPECT_EQ(integ.time(), 0.0);
  EXPECT_EQ(integ.state()[0], 1.0);
}

TEST(CvodeIntegratorFailure, RecoverableForeverAfterSomeTimeEndsInAnError) {
  // From the 20th call on, every evaluation is refused: each attempt at the current step fails, CVODE cuts h
  // by 4 each time and gives up after its limit of convergence failures — an error, never a hang.
  long n = 0;
  const Scalar sys([&n](double, double y, double& ydot) {
    ydot = -y;
    return ++n >= 20 ? RhsStatus::recoverable : RhsStatus::ok;
  });
  CvodeIntegrator integ(sys, 0.0, kOne);
  const IntegratorError e = integrator_error([&] { integ.advance_to(10.0); });
  EXPECT_TRUE(is_rhs_failure(e.flag_name())) << e.what();
  EXPECT_EQ(e.flag_name(), "CV_REPTD_RHSFUNC_ERR") << e.what();
  EXPECT_GT(e.t(), 0.0);  // some steps succeeded
  EXPECT_LT(e.t(), 10.0);
  EXPECT_EQ(integ.time(), e.t());
  EXPECT_NE(e.h(), 0.0);
  const std::string what = e.what();
  EXPECT_TRUE(contains(what, "CV_REPTD_RHSFUNC_ERR")) << what;
  EXPECT_TRUE(contains(what, " at t = ")) << what;
  EXPECT_LT(sys.calls, 200);
}

TEST(CvodeIntegratorFailure, RecoverableBeyondATimeEndsInAnError) {
  // A wall in time: no step may reach past t = 0.5. CVODE creeps up to the wall with ever smaller steps and
  // must end in an error (repeated RHS failures, or too much work), in bounded time.
  const Scalar sys([](double t, double y, double& ydot) {
    ydot = -y;
    return t > 0.5 ? RhsStatus::recoverable : RhsStatus::ok;
  });
  IntegratorOptions opt;
  opt.max_steps = 5000;
  CvodeIntegrator integ(sys, 0.0, kOne, opt);
  const IntegratorError e = integrator_error([&] { integ.advance_to(1.0); });
  std::printf("wall at 0.5: %s after %ld RHS calls\n", e.what(), sys.calls);
  EXPECT_TRUE(is_rhs_failure(e.flag_name()) || e.flag_name() == "CV_TOO_MUCH_WORK") << e.what();
  EXPECT_LE(e.t(), 0.5);
  EXPECT_GT(e.t(), 0.4);
  EXPECT_EQ(integ.time(), e.t());
}

TEST(CvodeIntegratorFailure, FatalStatusFails) {
  const Scalar sys([](double t, double y, double& ydot) {
    ydot = -y;
    return t > 0.3 ? RhsStatus::fatal : RhsStatus::ok;
  });
  CvodeIntegrator integ(sys, 0.0, kOne);
  const IntegratorError e = integrator_error([&] { integ.advance_to(1.0); });
  // The RHS is called by the Newton iteration (CV_RHSFUNC_FAIL) or by the difference-quotient Jacobian
  // inside the matrix set-up (CV_LSETUP_FAIL), depending on which first samples t > 0.3.
  EXPECT_TRUE(e.flag_name() == "CV_RHSFUNC_FAIL" || e.flag_name() == "CV_LSETUP_FAIL") << e.what();
  EXPECT_LE(e.t(), 0.3 + 1e-12);
}

// ---------------------------------------------------------------------------------------------------------
// The right-hand side throws

TEST(CvodeIntegratorFailure, ExceptionFromRhsSurfacesUnchanged) {
  const Scalar sys([](double t, double y, double& ydot) {
    if (t > 0.1) throw std::runtime_error("boom at the plant");
    ydot = -y;
    return RhsStatus::ok;
  });
  CvodeIntegrator integ(sys, 0.0, kOne);
  try {
    integ.advance_to(1.0);
    FAIL() << "no exception";
  } catch (const IntegratorError& e) {
    FAIL() << "the original exception was wrapped: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "boom at the plant");
  }
  EXPECT_LE(integ.time(), 0.1 + 1e-12);
  // The integrator is intact: it restarts and runs up to where the system throws again.
  integ.reinit(0.0, kOne);
  EXPECT_EQ(integ.advance_to(0.05), 0.05);
  EXPECT_THROW(integ.advance_to(1.0), std::runtime_error);
}

TEST(CvodeIntegratorFailure, ExceptionTypeIsPreserved) {
  // An InputError from the plant's own checks must still read as an input error (exit code 2).
  const Scalar sys([](double, double, double&) -> RhsStatus { throw InputError("p0_psia", "expected > 0"); });
  CvodeIntegrator integ(sys, 0.0, kOne);
  try {
    integ.advance_to(1.0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "p0_psia");
  }
}

// y' = (−y0, −2 y1) declared with bandwidths 1: CVODE's band difference quotient perturbs one column per RHS
// call, so a Jacobian call sees the previous call's state with exactly one component nudged by ~√ulp. This
// system throws on the first such call: the exception leaves through the linear-solver set-up, a different
// C path from the Newton residual.
class ThrowsInJacobian : public OdeSystem {
 public:
  std::size_t size() const override { return 2; }
  int upper_bandwidth() const override { return 1; }
  int lower_bandwidth() const override { return 1; }
  RhsStatus rhs(double /*t*/, const double* y, double* ydot) const override {
    const bool same0 = y[0] == last_[0], same1 = y[1] == last_[1];
    const bool nudged0 = !same0 && std::fabs(y[0] - last_[0]) < 1e-6 * std::fabs(last_[0]);
    const bool nudged1 = !same1 && std::fabs(y[1] - last_[1]) < 1e-6 * std::fabs(last_[1]);
    if ((nudged0 && same1) || (same0 && nudged1)) {
      thrown = true;
      throw std::runtime_error("thrown in the Jacobian");
    }
    last_[0] = y[0];
    last_[1] = y[1];
    ydot[0] = -y[0];
    ydot[1] = -2.0 * y[1];
    return RhsStatus::ok;
  }
  mutable bool thrown = false;

 private:
  mutable double last_[2] = {kNaN, kNaN};
};

TEST(CvodeIntegratorFailure, ExceptionFromDifferenceQuotientJacobianSurfaces) {
  const ThrowsInJacobian sys;
  const double y0[] = {1.0, 1.0};
  CvodeIntegrator integ(sys, 0.0, y0);
  try {
    integ.advance_to(1.0);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "thrown in the Jacobian");
    EXPECT_EQ(dynamic_cast<const IntegratorError*>(&e), nullptr);
  }
  EXPECT_TRUE(sys.thrown);
}

class ThrowingRoot : public Decay {
 public:
  ThrowingRoot() : Decay(1.0, 0.5) {}
  void roots(double t, const double* y, double* g) const override {
    if (t > 0.2) throw std::out_of_range("root function");
    Decay::roots(t, y, g);
  }
};

TEST(CvodeIntegratorFailure, ExceptionFromRootFunctionSurfaces) {
  const ThrowingRoot sys;
  CvodeIntegrator integ(sys, 0.0, kOne);
  EXPECT_THROW(integ.advance_to(1.0), std::out_of_range);
}

// ---------------------------------------------------------------------------------------------------------
// Non-physical trial states

TEST(CvodeIntegratorFailure, RefusingNonPhysicalTrialStatesStillIntegrates) {
  // y' = −k y stays positive, but CVODE's predictor y0 + h·y0' = y0 (1 − hk) is negative for hk > 1: with a
  // first step of 3/k the very first Newton iterate is non-physical. The system refuses it (as the plant
  // refuses a negative density), CVODE retries with a smaller step, and the answer is unaffected.
  const double k = 50.0;
  long refused = 0;
  const Scalar sys([&](double, double y, double& ydot) {
    if (y < 0.0) {
      ++refused;
      return RhsStatus::recoverable;
    }
    ydot = -k * y;
    return RhsStatus::ok;
  });
  IntegratorOptions opt;
  opt.rtol = 1e-7;
  opt.atol = 1e-12;
  opt.init_step = 3.0 / k;  // shorter than the first sample interval, so no stop time shortens it
  CvodeIntegrator integ(sys, 0.0, kOne, opt);
  double worst = 0.0;
  for (int i = 1; i <= 5; ++i) {
    const double t = 0.1 * i;
    ASSERT_EQ(integ.advance_to(t), t);
    const double ye = std::exp(-k * t);
    worst = std::max(worst, std::fabs(integ.state()[0] - ye) / test::error_bound(integ, ye));
  }
  EXPECT_GT(refused, 0) << "the test did not provoke a non-physical trial state";
  EXPECT_GT(integ.stats().newton_conv_fails, 0);  // each refusal is a (recoverable) convergence failure
  EXPECT_LT(worst, 1.0);
}

TEST(CvodeIntegratorFailure, NonFiniteDerivativeIsTreatedAsRecoverable) {
  // A system that forgot to check its state: √y of a negative trial y gives NaN with status ok. The wrapper
  // never hands a NaN to CVODE; it refuses the trial state like `recoverable`.
  const double k = 50.0;
  const Scalar sys([k](double, double y, double& ydot) {
    ydot = -k * std::sqrt(y) * std::sqrt(y);
    return RhsStatus::ok;
  });
  IntegratorOptions opt;
  opt.rtol = 1e-7;
  opt.atol = 1e-12;
  opt.init_step = 3.0 / k;
  CvodeIntegrator integ(sys, 0.0, kOne, opt);
  ASSERT_EQ(integ.advance_to(0.1), 0.1);
  EXPECT_NEAR(integ.state()[0], std::exp(-k * 0.1), test::error_bound(integ, std::exp(-k * 0.1)));
  EXPECT_GT(integ.stats().newton_conv_fails, 0);
}

// ---------------------------------------------------------------------------------------------------------
// CVODE gives up

TEST(CvodeIntegratorFailure, TooMuchWorkNamesFlagTimeAndStep) {
  const Decay sys(1.0);
  IntegratorOptions opt;
  opt.max_steps = 5;
  opt.max_step = 1e-3;  // 5 steps of at most 1 ms cannot reach 1 s
  CvodeIntegrator integ(sys, 0.0, kOne, opt);
  const IntegratorError e = integrator_error([&] { integ.advance_to(1.0); });
  EXPECT_EQ(e.flag_name(), "CV_TOO_MUCH_WORK");
  EXPECT_EQ(e.flag(), -1);
  EXPECT_GT(e.t(), 0.0);
  EXPECT_LE(e.t(), 5e-3);
  EXPECT_GT(e.h(), 0.0);
  EXPECT_LE(e.h(), 1e-3);
  EXPECT_TRUE(contains(e.what(), "mxstep")) << e.what();  // CVODE's message says what the limit was
  // The budget is per call: the integration goes on from where it stopped.
  const double t_failed = integ.time();
  EXPECT_EQ(t_failed, e.t());
  EXPECT_THROW(integ.advance_to(1.0), IntegratorError);
  EXPECT_GT(integ.time(), t_failed);
}

// ---------------------------------------------------------------------------------------------------------
// Bad arguments

using stc::testing::expect_input_error;

class Sized : public Decay {
 public:
  Sized(std::size_t n, int mu, int ml) : Decay(1.0), n_(n), mu_(mu), ml_(ml) {}
  std::size_t size() const override { return n_; }
  int upper_bandwidth() const override { return mu_; }
  int lower_bandwidth() const override { return ml_; }

 private:
  std::size_t n_;
  int mu_, ml_;
};

TEST(CvodeIntegratorFailure, InvalidOptionsAreInputErrors) {
  const Decay sys(1.0);
  auto with = [&](auto set) {
    IntegratorOptions o;
    set(o);
    return [&sys, o] { CvodeIntegrator integ(sys, 0.0, kOne, o); };
  };
  expect_input_error(with([](IntegratorOptions& o) { o.rtol = 0.0; }), "rtol");
  expect_input_error(with([](IntegratorOptions& o) { o.rtol = -1e-4; }), "rtol");
  expect_input_error(with([](IntegratorOptions& o) { o.rtol = kNaN; }), "rtol");
  expect_input_error(with([](IntegratorOptions& o) { o.rtol = 1e-20; }), "rtol");
  expect_input_error(with([](IntegratorOptions& o) { o.atol = -1.0; }), "atol");
  expect_input_error(with([](IntegratorOptions& o) { o.atol_per_component = {1e-6, 1e-6}; }), "atol_per_component");
  expect_input_error(with([](IntegratorOptions& o) { o.atol_per_component = {-1.0}; }), "atol_per_component");
  expect_input_error(with([](IntegratorOptions& o) { o.max_order = 0; }), "max_order");
  expect_input_error(with([](IntegratorOptions& o) { o.max_order = 6; }), "max_order");
  expect_input_error(with([](IntegratorOptions& o) { o.max_steps = 0; }), "max_steps");
  expect_input_error(with([](IntegratorOptions& o) { o.lsetup_frequency = -1; }), "lsetup_frequency");
  expect_input_error(with([](IntegratorOptions& o) { o.jac_eval_frequency = -1; }), "jac_eval_frequency");
  expect_input_error(with([](IntegratorOptions& o) { o.delta_gamma_max_lsetup = -0.1; }), "delta_gamma_max_lsetup");
  expect_input_error(with([](IntegratorOptions& o) { o.max_step = -1.0; }), "max_step");
  expect_input_error(with([](IntegratorOptions& o) { o.init_step = kNaN; }), "init_step");

  try {
    with([](IntegratorOptions& o) { o.rtol = 0.0; })();
  } catch (const std::invalid_argument& e) {  // InputError is an invalid_argument
    EXPECT_STREQ(e.what(), "rtol: 0 is out of range; expected a finite rtol > 0 (e.g. 1e-4)");
  }
}

TEST(CvodeIntegratorFailure, InvalidSystemsAndStatesAreInputErrors) {
  const Sized empty(0, 0, 0);
  expect_input_error([&] { CvodeIntegrator integ(empty, 0.0, {}); }, "size");
  const Sized wide(3, 3, 0), negative(3, 0, -1);
  const std::vector<double> y3(3, 1.0);
  expect_input_error([&] { CvodeIntegrator integ(wide, 0.0, y3); }, "upper_bandwidth");
  expect_input_error([&] { CvodeIntegrator integ(negative, 0.0, y3); }, "lower_bandwidth");
  const Decay sys(1.0);
  expect_input_error([&] { CvodeIntegrator integ(sys, 0.0, y3); }, "y0");
  const double nan[] = {kNaN};
  expect_input_error([&] { CvodeIntegrator integ(sys, 0.0, nan); }, "y0");
  expect_input_error([&] { CvodeIntegrator integ(sys, kNaN, kOne); }, "t0");
}

TEST(CvodeIntegratorFailure, BackwardsOrNonFiniteTimeIsAnInputError) {
  const Decay sys(1.0);
  CvodeIntegrator integ(sys, 0.0, kOne);
  ASSERT_EQ(integ.advance_to(0.5), 0.5);
  expect_input_error([&] { integ.advance_to(0.25); }, "t_out");
  expect_input_error([&] { integ.advance_to(kNaN); }, "t_out");
  EXPECT_EQ(integ.advance_to(0.75), 0.75);  // still usable
  expect_input_error([&] { integ.reinit(0.0, std::vector<double>(2, 1.0)); }, "y0");
}

TEST(CvodeIntegratorFailure, MovedFromIntegratorIsALogicError) {
  const Decay sys(1.0);
  CvodeIntegrator a(sys, 0.0, kOne);
  CvodeIntegrator b(std::move(a));
  EXPECT_THROW(a.advance_to(1.0), std::logic_error);  // NOLINT(bugprone-use-after-move): the point of the test
  EXPECT_THROW((void)a.state(), std::logic_error);
  EXPECT_EQ(b.advance_to(1.0), 1.0);
}

}  // namespace
}  // namespace stc::sim
