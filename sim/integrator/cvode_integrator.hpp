#pragma once
// The plant's time integrator: SUNDIALS CVODE (variable-order BDF, Newton iteration with a band direct solver
// and CVODE's difference-quotient band Jacobian) behind a small C++ interface. This is the only code in the
// project that includes SUNDIALS headers; they stay in cvode_integrator.cpp behind a pimpl.
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/integrator/ode_system.hpp"

namespace stc::sim {

/// Which LU factorises CVODE's band Newton matrix I − γJ and solves with it. Both are partial-pivoting band
/// LUs on the same SUNBandMatrix storage, so they agree to rounding; the choice is one of speed. At the
/// plant's bandwidth 8 LAPACK's is the faster (with the ATLAS LAPACK Debian selects: factorisation ×1.7,
/// solve ×1.25); at bandwidth 1 the per-column BLAS calls make it slower than SUNDIALS' own.
enum class LinearSolverKind {
  lapack_band,    ///< LAPACK's dgbtrf/dgbtrs (Debian's SUNDIALS has no LAPACK band module of its own)
  sundials_band,  ///< SUNDIALS' SUNLinSol_Band (Debian builds it without optimisation)
};

/// Solver settings. Zero means "CVODE's default" where a field says so. The defaults are the knobs measured
/// on the plant prototype (docs/notes.md): no step cap, Jacobian and matrix set-up reused for long.
struct IntegratorOptions {
  double rtol = 1e-4;                       ///< relative tolerance, 1e-15 ≤ rtol (finite)
  double atol = 1e-6;                       ///< scalar absolute tolerance, ≥ 0 (used when the vector below is empty)
  std::vector<double> atol_per_component;   ///< empty = scalar atol; else size() values, each ≥ 0
  int max_order = 2;                        ///< BDF order cap, 1..5 (BDF3+ loses stability on oscillatory modes)
  long max_steps = 200000;                  ///< steps allowed per advance_to() before CV_TOO_MUCH_WORK, > 0
  int lsetup_frequency = 50;                ///< max steps between Newton matrix set-ups; 0 = CVODE's 20
  int jac_eval_frequency = 200;             ///< max steps between Jacobian evaluations; 0 = CVODE's 51
  double delta_gamma_max_lsetup = 0.0;      ///< relative change of γ = h·l0 forcing a set-up; 0 = CVODE default 0.3
  double max_step = 0.0;                    ///< step-size cap in s; 0 = no cap
  double init_step = 0.0;                   ///< first step in s; 0 = CVODE's estimate
  LinearSolverKind linear_solver = LinearSolverKind::lapack_band;  ///< band LU behind the Newton iteration
};

/// Counters and step data, all read from CVodeGet* at the time of the call. They count from the latest
/// construction or reinit().
struct IntegratorStats {
  long steps = 0;              ///< internal steps taken (CVodeGetNumSteps)
  long rhs_evals = 0;          ///< RHS calls by the integrator proper (CVodeGetNumRhsEvals)
  long rhs_evals_jac = 0;      ///< RHS calls spent on difference-quotient Jacobians (CVodeGetNumLinRhsEvals)
  long jac_evals = 0;          ///< Jacobian evaluations (CVodeGetNumJacEvals)
  long lin_setups = 0;         ///< Newton matrix set-ups / band LU factorisations (CVodeGetNumLinSolvSetups)
  long newton_iters = 0;       ///< nonlinear iterations (CVodeGetNumNonlinSolvIters)
  long newton_conv_fails = 0;  ///< nonlinear convergence failures (CVodeGetNumNonlinSolvConvFails)
  long err_test_fails = 0;     ///< local error test failures (CVodeGetNumErrTestFails)
  long root_evals = 0;         ///< root function evaluations (CVodeGetNumGEvals)
  double last_step = 0.0;      ///< size of the last successful step, s (CVodeGetLastStep)
  double current_step = 0.0;   ///< step size to be attempted next, s (CVodeGetCurrentStep)
  double current_time = 0.0;   ///< CVODE's internal time t_n, s (CVodeGetCurrentTime); ≥ the time of state()
  int last_order = 0;          ///< BDF order of the last successful step (CVodeGetLastOrder)
};

/// CVODE refused to set up or to go on. what() reads
/// "CVODE failed: CV_CONV_FAILURE (flag -4) at t = 0.0123 s, h = 1.2e-09 s: CVode: <CVODE's own message>".
class IntegratorError : public std::runtime_error {
 public:
  IntegratorError(int flag, std::string flag_name, double t, double h, std::string detail);

  int flag() const noexcept { return flag_; }                          ///< CVODE's (or CVLS's) return flag
  const std::string& flag_name() const noexcept { return flag_name_; } ///< e.g. "CV_REPTD_RHSFUNC_ERR"
  double t() const noexcept { return t_; }                             ///< time reached when it failed, s
  double h() const noexcept { return h_; }                             ///< step size when it failed, s (0 at set-up)
  const std::string& detail() const noexcept { return detail_; }       ///< the failing call and CVODE's message

 private:
  int flag_;
  std::string flag_name_;
  double t_;
  double h_;
  std::string detail_;
};

/// One CVODE integration of one OdeSystem. Owns its SUNContext (so one integrator per thread is
/// thread-safe), state vector, band matrix, band linear solver (IntegratorOptions::linear_solver) and CVODE
/// memory.
///
/// The system is held by reference and must outlive the integrator. Non-copyable; movable (the CVODE
/// objects live behind a pointer, so their address — which CVODE holds as user data — does not change).
/// A moved-from integrator may only be destroyed or assigned to; any other call throws std::logic_error.
///
/// Errors: bad arguments → stc::InputError (a std::invalid_argument) naming the parameter; a CVODE failure
/// → IntegratorError; an exception thrown by OdeSystem::rhs() or roots() → that same exception, rethrown
/// unchanged by advance_to() *instead of* an IntegratorError (so an InputError from the plant's parameters
/// still reads as an input error). After any failure state() and time() hold the last successful step;
/// reinit() restarts cleanly.
class CvodeIntegrator {
 public:
  CvodeIntegrator(const OdeSystem& sys, double t0, std::span<const double> y0,
                  const IntegratorOptions& options = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;

  /// Integrates to t_out ≥ time() and returns the time reached: exactly t_out (CVODE stops there, it never
  /// steps past it), or the time of a root, earlier, when root_found(). Calling it again after a root goes
  /// on from the root. t_out == time() returns at once.
  double advance_to(double t_out) { return advance_to(t_out, t_out); }

  /// The same, but CVODE may step past t_out up to t_stop ≥ t_out (the last instant where the system's
  /// inputs are known and smooth): state() is then CVODE's dense output at t_out (CVodeGetDky, the step's
  /// interpolating polynomial, accurate to the local error test), and a later t_out that the steps already
  /// cover costs an interpolation and no step. t_stop < t_out is InputError.
  double advance_to(double t_out, double t_stop);

  /// Whether the last advance_to() stopped at a root, and which: root_info()[i] is +1 (g_i increasing),
  /// −1 (decreasing) or 0 (g_i did not cross zero).
  bool root_found() const;
  std::vector<int> root_info() const;

  /// Restarts at (t0, y0) with the same system, options and root functions (CVodeReInit): the step-size
  /// history, Jacobian and every counter of stats() start again from zero, as if newly constructed.
  void reinit(double t0, std::span<const double> y0);

  /// The current y at time(): a view into the integrator's own vector, valid until its next non-const call.
  std::span<const double> state() const;
  double time() const;
  IntegratorStats stats() const;
  const IntegratorOptions& options() const;

 private:
  struct Impl;
  Impl& impl() const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stc::sim
