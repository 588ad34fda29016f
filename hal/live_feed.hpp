#pragma once
// What the loop hands to a live view (`stc run --live`, `stc-rig --live`): one LiveSample per logged row, pushed
// into a lock-free single-producer ring (core/spsc_ring.hpp) from the loop's own thread. The push copies about
// 200 bytes and touches two atomics: no lock, no allocation, no system call on the loop's path. When the reader
// falls behind by a whole ring (8192 samples, 8 s at 1 kHz) the newest samples are dropped and counted, never
// waited for.
#include <array>
#include <atomic>
#include <cstdint>

#include "controller/measure/sample.hpp"
#include "core/spsc_ring.hpp"
#include "hal/run_loop.hpp"

namespace stc::hal {

/// One sample as the live view shows it (NaN where the run has no such quantity).
struct LiveSample {
  std::uint64_t k = 0;
  double t_s = 0.0;
  double x_meas_in = 0.0, x_des_in = 0.0, x_truth_in = 0.0;
  double phi_cmd_deg = 0.0, phi_meas_deg = 0.0;
  std::array<float, control::kStations> p_psia{};
  std::uint32_t loop_flags = 0, cmd_flags = 0, stack_flags = 0;
  bool unstarted = false;
};

class LiveFeed final : public TickSink {
 public:
  static constexpr std::size_t kCapacity = 8192;
  explicit LiveFeed(double sample_rate_hz) : dt_s_(1.0 / sample_rate_hz) {}

  /// The loop's thread: the row as a LiveSample into the ring (dropped and counted when it is full).
  void append(const TickRecord& r) noexcept override;
  /// A sample made elsewhere (`stc view` reads them from a log); false when the ring is full (nothing counted:
  /// such a producer may wait and push again).
  bool push(const LiveSample& s) noexcept { return ring_.push(s); }
  /// The reader's thread.
  bool pop(LiveSample& s) noexcept { return ring_.pop(s); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  double dt_s_;
  SpscRing<LiveSample, kCapacity> ring_;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace stc::hal
