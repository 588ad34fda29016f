#pragma once
// What both flow solvers do the same way around their CVODE integrator: statistics carried across the
// re-initialisations of a mode switch, and CVODE failures reported in seconds rather than solver units.
#include <string>

#include "core/error.hpp"
#include "sim/flow/flow_solver.hpp"

#include "sim/flow/scales.hpp"
#include "sim/integrator/cvode_integrator.hpp"

namespace stc::sim {

inline void accumulate(IntegratorStats& into, const IntegratorStats& s) {
  into.steps += s.steps;
  into.rhs_evals += s.rhs_evals;
  into.rhs_evals_jac += s.rhs_evals_jac;
  into.jac_evals += s.jac_evals;
  into.lin_setups += s.lin_setups;
  into.newton_iters += s.newton_iters;
  into.newton_conv_fails += s.newton_conv_fails;
  into.err_test_fails += s.err_test_fails;
  into.root_evals += s.root_evals;
}

/// The operating points either solver accepts (InputError naming the key otherwise).
inline void validate_operating_point(const OperatingPoint& op) {
  if (!(op.p0_psia > 0.0 && op.p0_psia <= 100.0))
    throw InputError("p0_psia", std::to_string(op.p0_psia) + " is out of range; expected 0 < p0_psia <= 100");
  if (!(op.t0_R > 300.0 && op.t0_R < 800.0))
    throw InputError("t0_R", std::to_string(op.t0_R) + " is out of range; expected 300 < t0_R < 800");
}

/// `integrator.advance_to(t_s)` with a failure's times converted from solver units to seconds.
inline double advance_in_seconds(CvodeIntegrator& integrator, const Scales& sc, double t_s) {
  try {
    return sc.time_s(integrator.advance_to(sc.time_nd(t_s)));
  } catch (const IntegratorError& e) {
    throw IntegratorError(e.flag(), e.flag_name(), sc.time_s(e.t()), sc.time_s(e.h()),
                          e.detail() + " [CVODE's own times are in solver units of " +
                              std::to_string(sc.t_ref_s * 1e3) + " ms]");
  }
}

}  // namespace stc::sim
