#pragma once
// A ramp step as the flow sees it through the actuator: the step response of Eq 3.1's double pole and
// delay, a²/(s + a)² · e^(−0.018 s) with a = 164.9: φ(t) = φ0 + Δφ [1 − (1 + a τ) e^(−a τ)], τ = t − t_step −
// 0.018 s. Unit DC gain (Eq 3.1's K = 27225 gives K/a² = 1.0012: its 0.12 % overshoot of the final angle is
// left out so that the step ends exactly at φ1). C¹ in time, as CVODE needs. The plant benchmark's 17 → 19°
// step; sim/actuator/ is the full actuator.
#include <cmath>

#include "sim/flow/flow_inputs.hpp"

namespace stc::sim {

class RampStepInputs final : public FlowInputs {
 public:
  RampStepInputs(double phi0_deg, double phi1_deg, double t_step_s, double p0_psia)
      : phi0_(phi0_deg), phi1_(phi1_deg), t_step_(t_step_s), p0_(p0_psia) {}
  double phi_deg(double t_s) const override {
    const double tau = t_s - t_step_ - kDelay_s;
    if (tau <= 0.0) return phi0_;
    return phi0_ + (phi1_ - phi0_) * (1.0 - (1.0 + kPole * tau) * std::exp(-kPole * tau));
  }
  double p0_set_psia(double) const override { return p0_; }

  static constexpr double kPole = 164.9;     ///< rad/s, Eq 3.1 (double pole)
  static constexpr double kDelay_s = 0.018;  ///< transport delay, Eq 3.1

 private:
  double phi0_, phi1_, t_step_, p0_;
};

}  // namespace stc::sim
