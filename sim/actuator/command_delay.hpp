#pragma once
// The transport delay of Eq 3.1 acting on the command: a ring buffer of the commands issued at the sample
// instants, each held for one period (the DAC's zero-order hold). Delaying the command, not the angle, keeps
// the actuator's states ordinary ODE states and puts the delay where the rig has it (LabVIEW → MTS servo).
#include <cstddef>
#include <vector>

namespace stc::sim {

class CommandDelay {
 public:
  /// A delay of `delay_samples` periods, the history filled with `held_deg` (the command before the run).
  CommandDelay(std::size_t delay_samples, double held_deg);

  /// Refills the history with `held_deg`.
  void reset(double held_deg);
  /// The command issued at this sample instant t_k. Never allocates.
  void push(double command_deg);
  /// The command acting on the servo over [t_k, t_{k+1}): the one pushed delay_samples() pushes ago.
  double delayed_deg() const { return buf_[(head_ + 1) % buf_.size()]; }
  std::size_t delay_samples() const { return buf_.size() - 1; }

 private:
  std::vector<double> buf_;  // delay + 1 entries; buf_[head_] is the newest
  std::size_t head_ = 0;
};

}  // namespace stc::sim
