// The command delay's ring buffer (sim/actuator/command_delay.hpp): delay_samples + 1 slots filled with the held
// command; push() moves the head on and stores the new command there.
#include "sim/actuator/command_delay.hpp"

#include <algorithm>

namespace stc::sim {

CommandDelay::CommandDelay(std::size_t delay_samples, double held_deg) : buf_(delay_samples + 1, held_deg) {}

void CommandDelay::reset(double held_deg) {
  std::fill(buf_.begin(), buf_.end(), held_deg);
  head_ = 0;
}

void CommandDelay::push(double command_deg) {
  head_ = (head_ + 1) % buf_.size();
  buf_[head_] = command_deg;
}

}  // namespace stc::sim
