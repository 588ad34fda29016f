// The replay backend (hal/replay_daq.hpp): the run log's times, volts, codes (when present) and commands read at
// construction, the period from its sample_rate_hz attribute or its first time step; writes keep one command per
// replayed sample, so the loop's final safe write is not among them.
#include "hal/replay_daq.hpp"

#include <cmath>

#include "core/error.hpp"
#include "hal/h5_reader.hpp"

namespace stc::hal {

ReplayDaq::ReplayDaq(const std::string& path, const ChannelMap& channels) : channels_(channels) {
  H5Reader r(path);
  time_s_ = r.read_vector("time_s");
  const H5Table v = r.read("readings/volts");
  if (v.columns != kChannels || v.rows != time_s_.size())
    throw InputError("file", "readings/volts in '" + path + "' is not " + std::to_string(time_s_.size()) + " x 17");
  volts_ = v.values;
  if (r.has("readings/counts")) {
    const H5Table c = r.read("readings/counts");
    counts_.reserve(c.values.size());
    for (double x : c.values) counts_.push_back(static_cast<std::int32_t>(x));
  }
  recorded_cmd_ = r.read_vector("actuator/phi_cmd_deg");
  if (r.has_attribute("sample_rate_hz")) period_s_ = 1.0 / r.attribute_number("sample_rate_hz");
  else if (time_s_.size() > 1) period_s_ = time_s_[1] - time_s_[0];
  if (!(period_s_ > 0.0 && std::isfinite(period_s_)))
    throw InputError("file", "cannot tell the sample period of '" + path + "'");
  written_.reserve(time_s_.size());
}

void ReplayDaq::start(const control::Command&) {
  next_ = 0;
  written_.clear();
}

IoStatus ReplayDaq::read(std::span<Reading> out, std::span<Truth>) noexcept {
  if (next_ + out.size() > time_s_.size()) return IoStatus::end_of_data;
  IoStatus st = IoStatus::ok;
  for (Reading& rd : out) {
    for (std::size_t c = 0; c < kChannels; ++c) {
      rd.volts[c] = volts_[next_ * kChannels + c];
      rd.counts[c] = counts_.empty() ? 0 : counts_[next_ * kChannels + c];
      if (std::isnan(rd.volts[c])) st = IoStatus::dropout;
    }
    channels_.to_sample(time_s_[next_], rd.volts, rd.sample);
    ++next_;
  }
  return st;
}

IoStatus ReplayDaq::write(std::span<const control::Command> commands) noexcept {
  // Only the commands computed from replayed samples count; the loop's final safe write is not one.
  for (const auto& c : commands)
    if (written_.size() < next_) written_.push_back(c.phi_cmd_deg);
  return IoStatus::ok;
}

}  // namespace stc::hal
