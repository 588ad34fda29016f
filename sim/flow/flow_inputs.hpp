#pragma once
// What drives the flow from outside, as smooth functions of time (docs/physics.md §5–§6: forcing inside the ODE
// must be C¹, or BDF pays in error-test failures). The plant composes them from the actuator, the
// stochastic forcing and the run sequence; tests and the steady solver use constants.

namespace stc::sim {

class FlowInputs {
 public:
  virtual ~FlowInputs() = default;
  virtual double phi_deg(double t_s) const = 0;           ///< the ramp angle the flow sees
  virtual double p0_set_psia(double t_s) const = 0;       ///< the regulator's set point
  virtual double throat_noise(double /*t_s*/) const { return 0.0; }  ///< n_A, relative
  virtual double hole_open(double /*t_s*/) const { return 0.0; }     ///< bleed hole opening, 0..1
};

/// Constant inputs: steady solutions, static maps, tests.
class ConstantInputs final : public FlowInputs {
 public:
  ConstantInputs(double phi_deg, double p0_psia) : phi_(phi_deg), p0_(p0_psia) {}
  double phi_deg(double) const override { return phi_; }
  double p0_set_psia(double) const override { return p0_; }
  double hole_open(double) const override { return hole_; }
  void set_phi_deg(double phi) { phi_ = phi; }
  void set_p0_psia(double p0) { p0_ = p0; }
  void set_hole_open(double h) { hole_ = h; }

 private:
  double phi_, p0_, hole_ = 0.0;
};

}  // namespace stc::sim
