// CVODE behind CvodeIntegrator. Set-up order as in SUNDIALS' examples/cvode/serial/cvAdvDiff_bnd.c:
// context → N_Vector → CVodeCreate(BDF) → error handler → CVodeInit → tolerances → user data → options →
// band matrix → band linear solver (LAPACK's or SUNDIALS') → CVodeSetLinearSolver → (no CVodeSetJacFn: CVODE's band
// difference-quotient Jacobian) → CVodeRootInit.
#include "sim/integrator/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sundials/sundials_version.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "core/format.hpp"
#include "sim/integrator/lapack_band_solver.hpp"
#include "sim/integrator/serial_vector_ops.hpp"

static_assert(std::is_same_v<sunrealtype, double>, "stc expects SUNDIALS built with double precision");
static_assert(std::is_same_v<sunindextype, long int> || std::is_same_v<sunindextype, long long int>,
              "stc expects SUNDIALS built with 64-bit indices");

namespace stc::sim {

// ---------------------------------------------------------------------------------------------------------
// IntegratorError

namespace {

std::string format_error(int flag, const std::string& name, double t, double h, const std::string& detail) {
  std::ostringstream os;
  os.precision(10);  // enough for a time of 1000 s to show microseconds; %g-like, no trailing zeros
  os << "CVODE failed: " << name << " (flag " << flag << ") at t = " << t << " s, h = " << h << " s";
  if (!detail.empty()) os << ": " << detail;
  return os.str();
}

}  // namespace

IntegratorError::IntegratorError(int flag, std::string flag_name, double t, double h, std::string detail)
    : std::runtime_error(format_error(flag, flag_name, t, h, detail)),
      flag_(flag),
      flag_name_(std::move(flag_name)),
      t_(t),
      h_(h),
      detail_(std::move(detail)) {}

// ---------------------------------------------------------------------------------------------------------
// RAII owners of the SUNDIALS objects

namespace {

struct ContextFree {
  void operator()(SUNContext c) const noexcept { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
struct SolverFree {
  void operator()(SUNLinearSolver s) const noexcept { SUNLinSolFree(s); }
};
struct CvodeFree {
  void operator()(void* mem) const noexcept { CVodeFree(&mem); }
};
struct CFree {
  void operator()(char* p) const noexcept { std::free(p); }
};

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverFree>;
using CvodePtr = std::unique_ptr<void, CvodeFree>;

// Which table names a flag: CVODE's own functions return CV_* flags, the linear-solver interface (cvode_ls.h)
// returns CVLS_* flags, which reuse the same small negative numbers with other meanings.
enum class FlagKind { cvode, cvls };

std::string flag_name(int flag, FlagKind kind) {
  // Both return malloc'd memory that the caller must free().
  std::unique_ptr<char, CFree> name(kind == FlagKind::cvode ? CVodeGetReturnFlagName(flag)
                                                            : CVodeGetLinReturnFlagName(flag));
  return name ? std::string(name.get()) : std::string("flag ") + std::to_string(flag);
}

std::string number(double v) { return format_g(v, 10); }

bool all_finite(std::span<const double> v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Impl

struct CvodeIntegrator::Impl {
  // Declaration order is destruction order reversed: CVODE memory goes first, the context last.
  const OdeSystem* sys;
  IntegratorOptions options;
  std::size_t n;
  ContextPtr ctx;
  VectorPtr y;        // CVODE's yout: the state handed out by state()
  MatrixPtr a;        // band Newton matrix I − γJ (CVODE owns its contents, we own the object)
  SolverPtr ls;       // band LU: detail::make_lapack_band_solver or SUNLinSol_Band
  CvodePtr mem;
  double t = 0.0;     // the time of y
  bool root_found = false;
  std::vector<int> roots;         // CVodeGetRootInfo's buffer, sized once: advance_to() does not allocate
  bool ls_counters_stale = false; // after CVodeReInit, until the next CVode call: see stats()
  std::exception_ptr pending;     // exception thrown by the system, carried across CVODE's C frames
  std::string last_error;         // CVODE's message for the latest error (captured, not printed)
  std::string last_warning;       // and for the latest warning (e.g. "t + h = t"): kept quiet, inspectable
                                  // in a debugger; a real-time loop must not write to stderr

  Impl(const OdeSystem& s, const IntegratorOptions& o) : sys(&s), options(o), n(s.size()) {}

  // Throws the IntegratorError for a failed set-up or solver call.
  [[noreturn]] void fail(int flag, FlagKind kind, const char* call, double t_at, double h_at) {
    // CVODE's message starts with the function that raised it; without one, name the call that failed.
    std::string detail = last_error.empty() ? std::string(call) : std::move(last_error);
    last_error.clear();
    throw IntegratorError(flag, flag_name(flag, kind), t_at, h_at, std::move(detail));
  }
  // Set-up calls: failure is reported at (t0, h = 0).
  void check(int flag, const char* call, double t0, FlagKind kind = FlagKind::cvode) {
    if (flag < 0) fail(flag, kind, call, t0, 0.0);
  }
  template <class P>
  void check_alloc(const P& p, const char* call, double t0) {
    if (!p) fail(CV_MEM_FAIL, FlagKind::cvode, call, t0, 0.0);
  }
  // Queries after set-up can only fail with a null memory pointer, which the pimpl rules out; checked anyway.
  void check_get(int flag, const char* call, FlagKind kind = FlagKind::cvode) {
    if (flag < 0) fail(flag, kind, call, t, 0.0);
  }

  std::span<double> y_data() { return {N_VGetArrayPointer(y.get()), n}; }

  // The constructor's steps, called in this order (the set-up order at the top of this file); each throws
  // IntegratorError at (t0, h = 0) when a call fails.
  void create_context(double t0);
  void create_state(std::span<const double> y0, double t0);
  void create_cvode(double t0);
  void set_tolerances(const IntegratorOptions& opt, double t0);
  void set_step_options(const IntegratorOptions& opt, double t0);
  void attach_band_solver(const OdeSystem& ode, const IntegratorOptions& opt, double t0);
  void init_roots(const OdeSystem& ode, double t0);

  // The C callbacks (members, to reach the private Impl; see below).
  static int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept;
  static int root_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) noexcept;
#if SUNDIALS_VERSION_MAJOR < 7
  static void error_handler(int error_code, const char* module, const char* function, char* msg,
                            void* user_data) noexcept;
#else
  static void error_handler(int line, const char* function, const char* file, const char* msg, SUNErrCode code,
                            void* user_data, SUNContext ctx) noexcept;
#endif
};

// The C callbacks. Exceptions must not cross CVODE's C frames (undefined behaviour, in practice
// std::terminate or a leak of CVODE's state): every one is caught, parked in Impl::pending, and reported to
// CVODE as an unrecoverable failure (−1), after which CVode returns and advance_to() rethrows it.

int CvodeIntegrator::Impl::rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept {
  auto* self = static_cast<Impl*>(user_data);
  try {
    double* f = N_VGetArrayPointer(ydot);
    switch (self->sys->rhs(t, N_VGetArrayPointer(y), f)) {
      case RhsStatus::ok: break;
      case RhsStatus::recoverable: return 1;  // CVODE cuts the step and tries again
      case RhsStatus::fatal: return -1;
      default: return -1;  // a value outside the enum: a bug in the system, refuse to go on
    }
    // The contract says never NaN; a derivative that overflowed at an extreme trial state is what
    // `recoverable` is for. A NaN handed to CVODE would poison the error norm (every comparison false) and
    // the step would fail obscurely; N comparisons per call cost nothing beside the RHS itself.
    for (std::size_t i = 0; i < self->n; ++i)
      if (!std::isfinite(f[i])) return 1;
    return 0;
  } catch (...) {
    self->pending = std::current_exception();  // no allocation: the exception object already exists
    return -1;
  }
}

int CvodeIntegrator::Impl::root_callback(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) noexcept {
  auto* self = static_cast<Impl*>(user_data);
  try {
    self->sys->roots(t, N_VGetArrayPointer(y), g);
    return 0;
  } catch (...) {
    self->pending = std::current_exception();
    return -1;  // CV_RTFUNC_FAIL
  }
}

// CVODE's errors and warnings come here instead of going to stderr; the message lands in the
// IntegratorError. Allocation here is fine: it is the failure path, not the RHS path.
#if SUNDIALS_VERSION_MAJOR < 7
void CvodeIntegrator::Impl::error_handler(int error_code, const char* /*module*/, const char* function, char* msg,
                                          void* user_data) noexcept {
  auto* self = static_cast<Impl*>(user_data);
  try {
    std::string text = std::string(function ? function : "?") + ": " + (msg ? msg : "");
    if (error_code == CV_WARNING)
      self->last_warning = std::move(text);
    else
      self->last_error = std::move(text);
  } catch (...) {
    // Out of memory while reporting: the flag still reaches the IntegratorError, only the text is lost.
  }
}
#else
// SUNDIALS 7 removed CVodeSetErrHandlerFn: errors go through the context's handler stack (warnings through
// its logger). Not compiled on this project's Debian 12 machines (SUNDIALS 6.4.1).
void CvodeIntegrator::Impl::error_handler(int /*line*/, const char* function, const char* /*file*/, const char* msg,
                                          SUNErrCode /*code*/, void* user_data, SUNContext /*ctx*/) noexcept {
  auto* self = static_cast<Impl*>(user_data);
  try {
    self->last_error = std::string(function ? function : "?") + ": " + (msg ? msg : "");
  } catch (...) {
  }
}
#endif

namespace {

void validate(const OdeSystem& sys, double t0, std::span<const double> y0, const IntegratorOptions& o) {
  const std::size_t n = sys.size();
  if (n == 0) throw InputError("size", "the system has 0 states; expected at least 1");
  // N_Vector lengths and band widths are sunindextype (64-bit); CVODE's root count is an int.
  const int mu = sys.upper_bandwidth(), ml = sys.lower_bandwidth();
  const auto max_bw = static_cast<long long>(n) - 1;
  if (mu < 0 || mu > max_bw)
    throw InputError("upper_bandwidth", std::to_string(mu) + " is out of range; expected 0 <= upper_bandwidth <= " +
                                            std::to_string(max_bw) + " (size() - 1)");
  if (ml < 0 || ml > max_bw)
    throw InputError("lower_bandwidth", std::to_string(ml) + " is out of range; expected 0 <= lower_bandwidth <= " +
                                            std::to_string(max_bw) + " (size() - 1)");
  if (sys.num_roots() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InputError("num_roots", "too many root functions; expected at most INT_MAX");
  if (!std::isfinite(t0)) throw InputError("t0", number(t0) + " is not finite; expected a finite time in s");
  if (y0.size() != n)
    throw InputError("y0", "has " + std::to_string(y0.size()) + " values; expected size() = " + std::to_string(n));
  if (!all_finite(y0)) throw InputError("y0", "holds a non-finite value; expected finite initial states");

  if (!(std::isfinite(o.rtol) && o.rtol > 0.0))
    throw InputError("rtol", number(o.rtol) + " is out of range; expected a finite rtol > 0 (e.g. 1e-4)");
  if (o.rtol < 1e-15)  // below ~ 5 ulp CVODE cannot meet the test; it would clamp silently
    throw InputError("rtol", number(o.rtol) + " is below machine precision; expected rtol >= 1e-15");
  if (o.atol_per_component.empty()) {
    if (!(std::isfinite(o.atol) && o.atol >= 0.0))
      throw InputError("atol", number(o.atol) + " is out of range; expected a finite atol >= 0");
  } else {
    if (o.atol_per_component.size() != n)
      throw InputError("atol_per_component", "has " + std::to_string(o.atol_per_component.size()) +
                                                 " values; expected none (scalar atol) or size() = " +
                                                 std::to_string(n));
    for (double a : o.atol_per_component)
      if (!(std::isfinite(a) && a >= 0.0))
        throw InputError("atol_per_component", number(a) + " is out of range; expected finite values >= 0");
  }
  if (o.max_order < 1 || o.max_order > 5)
    throw InputError("max_order", std::to_string(o.max_order) + " is out of range; expected 1 <= max_order <= 5 (BDF)");
  if (o.max_steps <= 0)
    throw InputError("max_steps", std::to_string(o.max_steps) + " is out of range; expected max_steps > 0");
  if (o.lsetup_frequency < 0)
    throw InputError("lsetup_frequency",
                     std::to_string(o.lsetup_frequency) + " is out of range; expected >= 0 (0 = CVODE's default)");
  if (o.jac_eval_frequency < 0)
    throw InputError("jac_eval_frequency",
                     std::to_string(o.jac_eval_frequency) + " is out of range; expected >= 0 (0 = CVODE's default)");
  if (!(std::isfinite(o.delta_gamma_max_lsetup) && o.delta_gamma_max_lsetup >= 0.0))
    throw InputError("delta_gamma_max_lsetup", number(o.delta_gamma_max_lsetup) +
                                                   " is out of range; expected >= 0 (0 = CVODE's default)");
  if (!(std::isfinite(o.max_step) && o.max_step >= 0.0))
    throw InputError("max_step", number(o.max_step) + " is out of range; expected >= 0 s (0 = no cap)");
  if (!(std::isfinite(o.init_step) && o.init_step >= 0.0))
    throw InputError("init_step", number(o.init_step) + " is out of range; expected >= 0 s (0 = CVODE's estimate)");
  switch (o.linear_solver) {
    case LinearSolverKind::lapack_band:
      // LAPACK indexes with 32-bit ints; SUNDIALS' own band LU has no such limit.
      if (!detail::lapack_band_fits(static_cast<long long>(n), mu, ml))
        throw InputError("linear_solver", "lapack_band cannot hold a band matrix of " + std::to_string(n) +
                                              " states and bandwidths " + std::to_string(mu) + ", " +
                                              std::to_string(ml) + " (LAPACK's 32-bit indices); expected sundials_band");
      break;
    case LinearSolverKind::sundials_band: break;
    default:
      throw InputError("linear_solver", std::to_string(static_cast<int>(o.linear_solver)) +
                                            " is not a LinearSolverKind; expected lapack_band or sundials_band");
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// The constructor's steps

// The SUNDIALS context, owned; from SUNDIALS 7 on its error handler is ours (before that CVODE's, see
// create_cvode()).
void CvodeIntegrator::Impl::create_context(double t0) {
  SUNContext c = nullptr;
#if SUNDIALS_VERSION_MAJOR < 7
  check(SUNContext_Create(nullptr, &c), "SUNContext_Create", t0);
#else
  check(SUNContext_Create(SUN_COMM_NULL, &c), "SUNContext_Create", t0);
#endif
  ctx.reset(c);
#if SUNDIALS_VERSION_MAJOR >= 7
  check(SUNContext_ClearErrHandlers(c), "SUNContext_ClearErrHandlers", t0);
  check(SUNContext_PushErrHandler(c, Impl::error_handler, this), "SUNContext_PushErrHandler", t0);
#endif
}

// The state vector y, with the fused and optimised vector operations, holding y0.
void CvodeIntegrator::Impl::create_state(std::span<const double> y0, double t0) {
  y.reset(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
  check_alloc(y, "N_VNew_Serial", t0);
  // SUNDIALS' fused vector operations (one loop for a linear combination instead of one call per term):
  // the same arithmetic in the same order, fewer passes over y (CVodeGetDky, the Nordsieck updates).
  check(N_VEnableFusedOps_Serial(y.get(), SUNTRUE), "N_VEnableFusedOps_Serial", t0);
  detail::install_serial_vector_ops(y.get());  // the same kernels, optimised (Debian builds SUNDIALS at -O0)
  std::copy(y0.begin(), y0.end(), y_data().begin());
}

// CVODE's memory (BDF), its messages captured (before SUNDIALS 7), initialised at (t0, y).
void CvodeIntegrator::Impl::create_cvode(double t0) {
  mem.reset(CVodeCreate(CV_BDF, ctx.get()));
  check_alloc(mem, "CVodeCreate", t0);
#if SUNDIALS_VERSION_MAJOR < 7
  // First, so that the messages of every later call are captured rather than printed.
  check(CVodeSetErrHandlerFn(mem.get(), Impl::error_handler, this), "CVodeSetErrHandlerFn", t0);
#endif
  check(CVodeInit(mem.get(), Impl::rhs_callback, t0, y.get()), "CVodeInit", t0);
}

// rtol with the scalar atol, or with the per-component one.
void CvodeIntegrator::Impl::set_tolerances(const IntegratorOptions& opt, double t0) {
  if (opt.atol_per_component.empty()) {
    check(CVodeSStolerances(mem.get(), opt.rtol, opt.atol), "CVodeSStolerances", t0);
  } else {
    // CVODE copies it: ours can go at the end of this scope.
    VectorPtr atol(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
    check_alloc(atol, "N_VNew_Serial", t0);
    std::copy(opt.atol_per_component.begin(), opt.atol_per_component.end(), N_VGetArrayPointer(atol.get()));
    check(CVodeSVtolerances(mem.get(), opt.rtol, atol.get()), "CVodeSVtolerances", t0);
  }
}

// The order and step caps, and the set-up heuristics the options change from CVODE's defaults.
void CvodeIntegrator::Impl::set_step_options(const IntegratorOptions& opt, double t0) {
  void* cvode = mem.get();
  check(CVodeSetMaxOrd(cvode, opt.max_order), "CVodeSetMaxOrd", t0);
  check(CVodeSetMaxNumSteps(cvode, opt.max_steps), "CVodeSetMaxNumSteps", t0);
  // Zero keeps CVODE's default for each of these (no cap, estimated first step, default set-up heuristics).
  if (opt.max_step > 0.0) check(CVodeSetMaxStep(cvode, opt.max_step), "CVodeSetMaxStep", t0);
  if (opt.init_step > 0.0) check(CVodeSetInitStep(cvode, opt.init_step), "CVodeSetInitStep", t0);
  if (opt.lsetup_frequency > 0)
    check(CVodeSetLSetupFrequency(cvode, opt.lsetup_frequency), "CVodeSetLSetupFrequency", t0);
  if (opt.delta_gamma_max_lsetup > 0.0)
    check(CVodeSetDeltaGammaMaxLSetup(cvode, opt.delta_gamma_max_lsetup), "CVodeSetDeltaGammaMaxLSetup", t0);
}

// The band Newton matrix and its LU (the chosen kind), attached to CVODE, and the Jacobian's reuse.
void CvodeIntegrator::Impl::attach_band_solver(const OdeSystem& ode, const IntegratorOptions& opt, double t0) {
  // Band storage with the system's half-bandwidths; SUNBandMatrix adds the mu + ml super-diagonals the LU
  // fill-in needs. CVODE's default Jacobian for a band matrix is the grouped difference quotient
  // (cvLsBandDQJac): min(mu + ml + 1, N) RHS calls per Jacobian.
  const auto mu = static_cast<sunindextype>(ode.upper_bandwidth());
  const auto ml = static_cast<sunindextype>(ode.lower_bandwidth());
  a.reset(SUNBandMatrix(static_cast<sunindextype>(n), mu, ml, ctx.get()));
  check_alloc(a, "SUNBandMatrix", t0);
  // Both factor the matrix in place with partial pivoting and report an exactly singular one as recoverable
  // (SUNLS_LUFACT_FAIL: CVODE cuts h and retries). The shapes LAPACK cannot index were refused in validate(),
  // so a null solver here is an allocation failure.
  if (opt.linear_solver == LinearSolverKind::lapack_band) {
    ls.reset(detail::make_lapack_band_solver(y.get(), a.get(), ctx.get()));
    check_alloc(ls, "make_lapack_band_solver", t0);
  } else {
    ls.reset(SUNLinSol_Band(y.get(), a.get(), ctx.get()));
    check_alloc(ls, "SUNLinSol_Band", t0);
  }
  check(CVodeSetLinearSolver(mem.get(), ls.get(), a.get()), "CVodeSetLinearSolver", t0, FlagKind::cvls);
  if (opt.jac_eval_frequency > 0)
    check(CVodeSetJacEvalFrequency(mem.get(), opt.jac_eval_frequency), "CVodeSetJacEvalFrequency", t0,
          FlagKind::cvls);
}

// The system's root functions, if it has any, with the buffer advance_to() reads them into.
void CvodeIntegrator::Impl::init_roots(const OdeSystem& ode, double t0) {
  if (const std::size_t nr = ode.num_roots(); nr > 0) {
    roots.assign(nr, 0);
    check(CVodeRootInit(mem.get(), static_cast<int>(nr), Impl::root_callback), "CVodeRootInit", t0);
  }
}

// ---------------------------------------------------------------------------------------------------------
// CvodeIntegrator

CvodeIntegrator::CvodeIntegrator(const OdeSystem& sys, double t0, std::span<const double> y0,
                                 const IntegratorOptions& options) {
  validate(sys, t0, y0, options);
  impl_ = std::make_unique<Impl>(sys, options);
  Impl& s = *impl_;
  s.t = t0;
  s.create_context(t0);
  s.create_state(y0, t0);
  s.create_cvode(t0);
  s.set_tolerances(options, t0);
  s.check(CVodeSetUserData(s.mem.get(), &s), "CVodeSetUserData", t0);  // &s is stable: Impl lives on the heap
  s.set_step_options(options, t0);
  s.attach_band_solver(sys, options, t0);
  s.init_roots(sys, t0);
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

CvodeIntegrator::Impl& CvodeIntegrator::impl() const {
  if (!impl_) throw std::logic_error("CvodeIntegrator: use of a moved-from integrator");
  return *impl_;
}

double CvodeIntegrator::advance_to(double t_out, double t_stop) {
  Impl& s = impl();
  s.root_found = false;
  if (!(std::isfinite(t_out) && t_out >= s.t))
    throw InputError("t_out", number(t_out) + " is out of range; expected t_out >= the current time " + number(s.t) +
                                  " s (CVODE integrates forward)");
  if (!(std::isfinite(t_stop) && t_stop >= t_out))
    throw InputError("t_stop", number(t_stop) + " is out of range; expected t_stop >= t_out = " + number(t_out));
  if (t_out == s.t) return s.t;  // CVODE would refuse a first step of zero length (CV_TOO_CLOSE)
  s.pending = nullptr;
  s.last_error.clear();
  void* mem = s.mem.get();

  // A stop time keeps every step inside the span where the inputs are known (the plant's: one sample
  // interval, or the actuator's delay ahead). With t_stop = t_out CVODE lands on t_out exactly, a true step
  // end. With t_stop > t_out it steps past t_out and interpolates back; a later call whose t_out lies behind
  // CVODE's own time t_n is answered from the same polynomial without stepping, and so is t_out after a
  // root return (roots are located by interpolation inside the last step). A stop time at or behind t_n
  // would be refused, and is not needed: CVODE then does not step.
  sunrealtype tn = s.t;
  s.check_get(CVodeGetCurrentTime(mem, &tn), "CVodeGetCurrentTime");
  if (t_stop > tn) {
    const int flag = CVodeSetStopTime(mem, t_stop);
    if (flag < 0) s.fail(flag, FlagKind::cvode, "CVodeSetStopTime", s.t, 0.0);
  }

  // With CV_NORMAL, one call returns at t_out exactly (CV_TSTOP_RETURN, or CV_SUCCESS with *tret = tout,
  // interpolated when t_n passed it) or at a root. The loop is a guard should a SUNDIALS
  // version return early; it is bounded so that a misbehaving return cannot spin forever.
  for (int call = 0; call < 16; ++call) {
    sunrealtype tret = s.t;
    const int flag = CVode(mem, t_out, s.y.get(), &tret, CV_NORMAL);
    s.ls_counters_stale = false;
    if (flag < 0) {
      // CVODE leaves y and tret at its last successful step.
      s.t = tret;
      if (s.pending) std::rethrow_exception(std::exchange(s.pending, nullptr));
      sunrealtype h = 0.0;
      CVodeGetCurrentStep(mem, &h);  // best effort: we are already reporting a failure
      s.fail(flag, FlagKind::cvode, "CVode", tret, h);
    }
    s.t = tret;
    if (flag == CV_ROOT_RETURN) {
      s.check_get(CVodeGetRootInfo(mem, s.roots.data()), "CVodeGetRootInfo");
      s.root_found = true;
      return s.t;
    }
    if (s.t == t_out) return s.t;
  }
  throw IntegratorError(CV_UNRECOGNIZED_ERR, "CV_UNRECOGNIZED_ERR", s.t, 0.0,
                        "CVode: returned repeatedly without reaching t_out = " + number(t_out));
}

bool CvodeIntegrator::root_found() const { return impl().root_found; }

std::vector<int> CvodeIntegrator::root_info() const {
  const Impl& s = impl();
  if (!s.root_found) return std::vector<int>(s.roots.size(), 0);
  return s.roots;
}

void CvodeIntegrator::reinit(double t0, std::span<const double> y0) {
  Impl& s = impl();
  validate(*s.sys, t0, y0, s.options);
  // reinit(t, state()) restarts from where we are: the source is then our own vector (std::copy onto itself
  // is not allowed).
  if (y0.data() != s.y_data().data()) std::copy(y0.begin(), y0.end(), s.y_data().begin());
  s.check(CVodeReInit(s.mem.get(), t0, s.y.get()), "CVodeReInit", t0);
  s.t = t0;
  s.root_found = false;
  s.ls_counters_stale = true;
  s.pending = nullptr;
  s.last_error.clear();
}

std::span<const double> CvodeIntegrator::state() const {
  Impl& s = impl();
  return {N_VGetArrayPointer(s.y.get()), s.n};
}

double CvodeIntegrator::time() const { return impl().t; }

const IntegratorOptions& CvodeIntegrator::options() const { return impl().options; }

IntegratorStats CvodeIntegrator::stats() const {
  Impl& s = impl();
  void* mem = s.mem.get();
  IntegratorStats st;
  s.check_get(CVodeGetNumSteps(mem, &st.steps), "CVodeGetNumSteps");
  s.check_get(CVodeGetNumRhsEvals(mem, &st.rhs_evals), "CVodeGetNumRhsEvals");
  // CVodeReInit zeroes the integrator's counters at once but the linear solver interface's (Jacobians and
  // their RHS calls) only when the next CVode call initialises it: until then they are the old run's.
  if (!s.ls_counters_stale) {
    s.check_get(CVodeGetNumLinRhsEvals(mem, &st.rhs_evals_jac), "CVodeGetNumLinRhsEvals", FlagKind::cvls);
    s.check_get(CVodeGetNumJacEvals(mem, &st.jac_evals), "CVodeGetNumJacEvals", FlagKind::cvls);
  }
  s.check_get(CVodeGetNumLinSolvSetups(mem, &st.lin_setups), "CVodeGetNumLinSolvSetups");
  s.check_get(CVodeGetNumNonlinSolvIters(mem, &st.newton_iters), "CVodeGetNumNonlinSolvIters");
  s.check_get(CVodeGetNumNonlinSolvConvFails(mem, &st.newton_conv_fails), "CVodeGetNumNonlinSolvConvFails");
  s.check_get(CVodeGetNumErrTestFails(mem, &st.err_test_fails), "CVodeGetNumErrTestFails");
  if (!s.roots.empty()) s.check_get(CVodeGetNumGEvals(mem, &st.root_evals), "CVodeGetNumGEvals");
  s.check_get(CVodeGetLastStep(mem, &st.last_step), "CVodeGetLastStep");
  s.check_get(CVodeGetCurrentStep(mem, &st.current_step), "CVodeGetCurrentStep");
  s.check_get(CVodeGetCurrentTime(mem, &st.current_time), "CVodeGetCurrentTime");
  s.check_get(CVodeGetLastOrder(mem, &st.last_order), "CVodeGetLastOrder");
  return st;
}

}  // namespace stc::sim
