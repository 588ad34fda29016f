#pragma once
// What both flow solvers do the same way around their CVODE integrator: one integration that the mode
// switches (formation, swallow) re-initialise, with the statistics of the earlier re-initialisations carried;
// CVODE failures reported in seconds rather than solver units; the operating points either accepts.
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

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

/// The integration of one flow RHS. The system and options are fixed at the first start().
class FlowIntegration {
 public:
  /// Starts (the first time) or re-initialises at (t_nd, y); the ended integration's statistics are kept.
  void start(const OdeSystem& sys, const IntegratorOptions& options, double t_nd, std::span<const double> y) {
    if (integrator_) {
      accumulate(carried_, integrator_->stats());
      integrator_->reinit(t_nd, y);
    } else {
      integrator_ = std::make_unique<CvodeIntegrator>(sys, t_nd, y, options);
    }
  }
  /// Re-initialises at the current time and state: after a switch that the RHS sees as a discontinuity.
  void restart_here() {
    const std::vector<double> y(integrator_->state().begin(), integrator_->state().end());
    accumulate(carried_, integrator_->stats());
    integrator_->reinit(integrator_->time(), y);
  }
  void forget_history() { carried_ = {}; }
  explicit operator bool() const { return integrator_ != nullptr; }
  CvodeIntegrator& operator*() const { return *integrator_; }
  CvodeIntegrator* operator->() const { return integrator_.get(); }

  IntegratorStats stats() const {
    IntegratorStats s = integrator_ ? integrator_->stats() : IntegratorStats{};
    accumulate(s, carried_);
    return s;
  }
  double time_s(const Scales& sc) const { return integrator_ ? sc.time_s(integrator_->time()) : 0.0; }
  FlowSnapshot snapshot(const OperatingPoint& op, const Scales& sc, int outlet_mode, const char* who) const {
    if (!integrator_) throw std::logic_error(std::string(who) + "::snapshot before reset");
    return {op, time_s(sc), outlet_mode, std::vector<double>(integrator_->state().begin(), integrator_->state().end())};
  }

 private:
  std::unique_ptr<CvodeIntegrator> integrator_;
  IntegratorStats carried_{};
};

/// The operating points either solver accepts (InputError naming the key otherwise).
inline void validate_operating_point(const OperatingPoint& op) {
  if (!(op.p0_psia > 0.0 && op.p0_psia <= 100.0))
    throw InputError("p0_psia", std::to_string(op.p0_psia) + " is out of range; expected 0 < p0_psia <= 100");
  if (!(op.t0_R > 300.0 && op.t0_R < 800.0))
    throw InputError("t0_R", std::to_string(op.t0_R) + " is out of range; expected 300 < t0_R < 800");
}

/// `integrator.advance_to(t_s, t_stop_s)` with a failure's times converted from solver units to seconds.
inline double advance_in_seconds(CvodeIntegrator& integrator, const Scales& sc, double t_s, double t_stop_s) {
  try {
    return sc.time_s(integrator.advance_to(sc.time_nd(t_s), sc.time_nd(t_stop_s)));
  } catch (const IntegratorError& e) {
    throw IntegratorError(e.flag(), e.flag_name(), sc.time_s(e.t()), sc.time_s(e.h()),
                          e.detail() + " [CVODE's own times are in solver units of " +
                              std::to_string(sc.t_ref_s * 1e3) + " ms]");
  }
}

}  // namespace stc::sim
