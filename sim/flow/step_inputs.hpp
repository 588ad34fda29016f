#pragma once
// A ramp step as the flow sees it through the actuator: the exact step response of Eq 3.1,
// 27225/(s + 164.9)² · e^(−0.018 s): φ(t) = φ0 + Δφ [1 − (1 + a τ) e^(−a τ)], τ = t − t_step − 0.018 s.
// C¹ in time, as CVODE needs. The benchmark's and `stc plant bench`'s 17 → 19° step.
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
