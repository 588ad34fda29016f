#pragma once
// docs/reference.md's surrogate of the rig's loop (Control, the caution): the ramp Eq 3.2 behind 45 samples of
// delay, the static map Eq 5.19 on the measured angle, the shock train's ARX Eq 5.26; the LE shown to the
// stack as a linear pressure rise centred on it, so the 50 %-rise method reads it (to ≈ 1e-4 in).
#include <array>
#include <vector>

#include "controller/measure/sample.hpp"
#include "tests/controller/measure/synthetic.hpp"

namespace stc::control::test {

class Surrogate {
 public:
  explicit Surrogate(double phi0_deg, int delay = 45)
      : cmd_(static_cast<std::size_t>(delay) + 2, phi0_deg), delay_(static_cast<std::size_t>(delay)) {
    phi_ = {phi0_deg, phi0_deg};
    const double u = map(phi0_deg);
    const double x = u * (0.2623 - 0.2361) / (1.0 - 0.6725 - 0.3018);
    x_ = {x, x};
    u_ = {u, u};
  }
  static double map(double phi) { return ((0.0152 * phi - 0.8990) * phi + 14.9685) * phi - 58.0210; }  // Eq 5.19
  /// Applies the command (delayed), advances one sample; returns what the DAQ would deliver.
  Sample step(double cmd_deg) {
    cmd_.push_back(cmd_deg);  // grows with the run: a test helper, not real-time code
    // v(k − 1 − delay) and v(k − 2 − delay): Eq 3.2's own one-sample lag on top of the delay.
    const double v1 = cmd_[cmd_.size() - 2 - delay_], v2 = cmd_[cmd_.size() - 3 - delay_];
    const double phi = 1.6958 * phi_[0] - 0.7189 * phi_[1] + 0.012204 * v1 + 0.0109 * v2;  // Eq 3.2
    phi_ = {phi, phi_[0]};
    const double u = map(phi);
    const double x = 0.6725 * x_[0] + 0.3018 * x_[1] + 0.2623 * u_[0] - 0.2361 * u_[1];  // Eq 5.26
    x_ = {x, x_[0]};
    u_ = {u, u_[0]};
    Sample s = RampProfile{x}.sample();
    // A transducer's own noise (±0.5 mpsi): perfectly constant readings would be screened out as stuck.
    for (double& p : s.p_psia) p += 5e-4 * noise_.next();
    s.phi_meas_deg = phi;
    s.p0_psia = 23.4;
    return s;
  }
  double x_le_in() const { return x_[0]; }
  double phi_deg() const { return phi_[0]; }

 private:
  std::vector<double> cmd_;
  std::size_t delay_ = 45;
  std::array<double, 2> phi_{}, x_{}, u_{};
  Lcg noise_{12345};
};

}  // namespace stc::control::test
