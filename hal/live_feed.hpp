#pragma once
// What the loop hands to a live view (`stc run --live`, `stc-rig --live`): the view draws one frame per 20 ms of
// run time, so the feed decimates at the source. Every row's flags are OR-ed into the current 20 ms bin (an
// overrun, a clipped command or an unstart inside a bin is never lost) and its overruns counted; the bin's last
// row becomes one LiveSample, pushed into a lock-free single-producer ring (core/spsc_ring.hpp) from the loop's
// own thread. Per row that is a few ORs and a copy of about 190 bytes; per bin two atomics more: no lock, no
// allocation, no system call on the loop's path. When the reader falls behind by a whole ring (8192 frames,
// 160 s of run) the newest are dropped and counted, never waited for.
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
  std::uint32_t loop_flags = 0, cmd_flags = 0, stack_flags = 0;  ///< OR-ed over the samples it stands for
  std::uint32_t overruns = 0;                                     ///< the overrun sets among them
  bool unstarted = false;
};

class LiveFeed final : public TickSink {
 public:
  static constexpr std::size_t kCapacity = 8192;
  static constexpr double kBin_s = 0.02;  ///< the view's frame: one per 20 ms of run time
  explicit LiveFeed(double sample_rate_hz);

  /// The loop's thread: the row's flags into its bin; the bin's last row into the ring as the bin's sample
  /// (dropped and counted when the ring is full).
  void append(const TickRecord& r) noexcept override;
  /// The loop's thread, after the last row: the partial bin, if any, into the ring.
  void flush() noexcept;
  /// A sample made elsewhere, pushed as it is (`stc view` reads them from a log, the server bins them); false
  /// when the ring is full (nothing counted: such a producer may wait and push again).
  bool push(const LiveSample& s) noexcept { return ring_.push(s); }
  /// The reader's thread.
  bool pop(LiveSample& s) noexcept { return ring_.pop(s); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  /// What flush() needs of the open bin's last row, copied (the row's buffers belong to the loop, and flush()
  /// comes after it has returned): plain values, converted only when the bin is pushed.
  struct Held {
    std::uint64_t k = 0;
    control::Sample sample;
    bool has_reading = false, has_truth = false;
    double x_meas_in = 0.0, x_des_in = 0.0, x_truth_in = 0.0, phi_cmd_deg = 0.0;
  };
  static Held hold(const TickRecord& r) noexcept;
  LiveSample make(const Held& h) const noexcept;
  void push_bin(LiveSample s) noexcept;

  double dt_s_;
  std::uint64_t bin_rows_;  ///< rows per bin (20 at 1 kHz)
  std::uint32_t lf_ = 0, cf_ = 0, sf_ = 0, overruns_ = 0;
  bool unstarted_ = false;
  bool have_ = false;
  Held last_;  ///< the open bin's last row (for flush)
  SpscRing<LiveSample, kCapacity> ring_;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace stc::hal
