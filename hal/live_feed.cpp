// LiveFeed (hal/live_feed.hpp): a logged row reduced to what the live view draws, pushed without waiting.
#include "hal/live_feed.hpp"

#include <limits>

namespace stc::hal {

void LiveFeed::append(const TickRecord& r) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  LiveSample s;
  s.k = r.k;
  s.t_s = static_cast<double>(r.k) * dt_s_;
  s.x_meas_in = r.estimates.x_meas_in;
  s.x_des_in = r.x_des_in;
  s.x_truth_in = r.truth ? r.truth->x_le_in : nan;
  s.unstarted = r.truth && r.truth->unstarted;
  s.phi_cmd_deg = r.command.phi_cmd_deg;
  s.phi_meas_deg = r.reading ? r.reading->sample.phi_meas_deg : nan;
  for (std::size_t i = 0; i < s.p_psia.size(); ++i)
    s.p_psia[i] = r.reading ? static_cast<float>(r.reading->sample.p_psia[i]) : std::numeric_limits<float>::quiet_NaN();
  s.loop_flags = r.loop_flags;
  s.cmd_flags = r.command.flags;
  s.stack_flags = r.estimates.stack_flags;
  if (!ring_.push(s)) dropped_.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace stc::hal
