// LiveFeed (hal/live_feed.hpp): the rows binned to the view's 20 ms frames at the source, pushed without waiting.
#include "hal/live_feed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stc::hal {

LiveFeed::LiveFeed(double sample_rate_hz)
    : dt_s_(1.0 / sample_rate_hz),
      bin_rows_(static_cast<std::uint64_t>(std::max(1.0, std::round(kBin_s * sample_rate_hz)))) {}

LiveFeed::Held LiveFeed::hold(const TickRecord& r) noexcept {
  Held h;
  h.k = r.k;
  h.has_reading = r.reading != nullptr;
  if (h.has_reading) h.sample = r.reading->sample;
  h.has_truth = r.truth != nullptr;
  h.x_truth_in = h.has_truth ? r.truth->x_le_in : 0.0;
  h.x_meas_in = r.estimates.x_meas_in;
  h.x_des_in = r.x_des_in;
  h.phi_cmd_deg = r.command.phi_cmd_deg;
  return h;
}

LiveSample LiveFeed::make(const Held& h) const noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  LiveSample s;
  s.k = h.k;
  s.t_s = static_cast<double>(h.k) * dt_s_;
  s.x_meas_in = h.x_meas_in;
  s.x_des_in = h.x_des_in;
  s.x_truth_in = h.has_truth ? h.x_truth_in : nan;
  s.phi_cmd_deg = h.phi_cmd_deg;
  s.phi_meas_deg = h.has_reading ? h.sample.phi_meas_deg : nan;
  for (std::size_t i = 0; i < s.p_psia.size(); ++i)
    s.p_psia[i] = h.has_reading ? static_cast<float>(h.sample.p_psia[i]) : std::numeric_limits<float>::quiet_NaN();
  return s;
}

void LiveFeed::push_bin(LiveSample s) noexcept {
  s.loop_flags = lf_, s.cmd_flags = cf_, s.stack_flags = sf_, s.overruns = overruns_, s.unstarted = unstarted_;
  lf_ = cf_ = sf_ = overruns_ = 0;
  unstarted_ = have_ = false;
  if (!ring_.push(s)) dropped_.fetch_add(1, std::memory_order_relaxed);
}

void LiveFeed::append(const TickRecord& r) noexcept {
  lf_ |= r.loop_flags;
  cf_ |= r.command.flags;
  sf_ |= r.estimates.stack_flags;
  unstarted_ = unstarted_ || (r.truth && r.truth->unstarted);
  // An overrun flags every row of its set: counted once, at the set's first row.
  if ((r.loop_flags & (kLoopOverrun | kLoopSetStart)) == (kLoopOverrun | kLoopSetStart)) ++overruns_;
  have_ = true;
  last_ = hold(r);
  if ((r.k + 1) % bin_rows_ == 0) push_bin(make(last_));
}

void LiveFeed::flush() noexcept {
  if (have_) push_bin(make(last_));
}

}  // namespace stc::hal
