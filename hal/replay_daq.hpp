#pragma once
// The `replay` backend: a recorded run log played back sample by sample (regression on logged data). It
// delivers the recorded volts and codes, converted by the same channel map as live, so a deterministic
// controller given the same scenario reproduces the recorded commands bit for bit; the commands written are
// kept for comparison with the log's actuator/phi_cmd_deg. Not paced; run it on the virtual clock.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/channel_map.hpp"
#include "hal/daq.hpp"

namespace stc::hal {

class ReplayDaq final : public Daq {
 public:
  /// Reads the whole log (time_s, readings/volts, readings/counts, actuator/phi_cmd_deg and the
  /// sample_rate_hz attribute); InputError naming the file and the dataset when something is missing.
  explicit ReplayDaq(const std::string& path, const ChannelMap& channels = {});
  std::string_view name() const noexcept override { return "replay"; }
  double period_s() const noexcept override { return period_s_; }
  void start(const control::Command& initial) override;
  IoStatus read(std::span<Reading> out, std::span<Truth> truth) noexcept override;
  IoStatus write(std::span<const control::Command> commands) noexcept override;
  IoStatus emergency(const control::Command&) noexcept override { return IoStatus::ok; }  // nothing to retract
  void stop() noexcept override {}

  std::size_t samples() const noexcept { return time_s_.size(); }
  const std::vector<double>& recorded_commands_deg() const noexcept { return recorded_cmd_; }
  const std::vector<double>& written_commands_deg() const noexcept { return written_; }

 private:
  ChannelMap channels_;
  double period_s_ = 1e-3;
  std::vector<double> time_s_, volts_, recorded_cmd_, written_;
  std::vector<std::int32_t> counts_;
  std::size_t next_ = 0;
};

}  // namespace stc::hal
