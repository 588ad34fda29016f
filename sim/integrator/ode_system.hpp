#pragma once
// A continuous system dy/dt = f(t, y) as the integrator sees it. The plant (sim/flow) implements this
// interface; only sim/integrator knows that CVODE is behind it, so nothing here names a SUNDIALS type.
#include <cstddef>

namespace stc::sim {

/// What a right-hand side evaluation tells the integrator.
enum class RhsStatus {
  ok = 0,           ///< ydot is valid
  recoverable = 1,  ///< non-physical state (NaN, negative density or pressure): CVODE retries with a smaller step
  fatal = -1,       ///< give up: the integration fails with an IntegratorError
};

/// A continuous system dy/dt = f(t, y) of fixed size.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  virtual std::size_t size() const = 0;
  /// Jacobian half-bandwidths (mupper, mlower): ∂f_i/∂y_j is zero unless −mlower ≤ j − i ≤ mupper.
  /// size() − 1 for both means dense. The difference-quotient Jacobian costs min(mu + ml + 1, size())
  /// right-hand side evaluations, so declare no more than the true bandwidths.
  virtual int upper_bandwidth() const = 0;
  virtual int lower_bandwidth() const = 0;

  /// ydot = f(t, y); y and ydot hold size() values. Called many times per step, also at trial states that
  /// CVODE may reject: it must not allocate, must return `recoverable` for a non-physical state (NaN,
  /// negative density/pressure) and must never write NaN. It may throw: the integrator catches the exception
  /// and rethrows it from advance_to().
  virtual RhsStatus rhs(double t, const double* y, double* ydot) const = 0;

  /// Optional root functions g_i(t, y), i < num_roots() (CVodeRootInit): advance_to() stops where one
  /// changes sign.
  virtual std::size_t num_roots() const { return 0; }
  virtual void roots(double /*t*/, const double* /*y*/, double* /*g*/) const {}
};

}  // namespace stc::sim
