#pragma once
// The loop's clocks. The loop sleeps to absolute instants (no drift: the k-th wake is start + k·period, never
// "now + period"). MonotonicClock: CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME), the real-time mode.
// VirtualClock: simulation as fast as possible — sleeping jumps to the instant; a test can inject lateness
// (the wake comes `late_ns` after the instant) and execution time (advance()) to exercise the overrun logic
// deterministically, since deadlines cannot be tested on a stock kernel (docs/notes.md).
#include <cstdint>
#include <functional>

namespace stc::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() noexcept = 0;
  /// Sleeps until `t_ns` (absolute, this clock). Returns false when a signal interrupted the sleep.
  virtual bool sleep_until(std::int64_t t_ns) noexcept = 0;
  virtual bool is_virtual() const noexcept = 0;
};

class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override;
  bool sleep_until(std::int64_t t_ns) noexcept override;
  bool is_virtual() const noexcept override { return false; }
};

class VirtualClock : public Clock {
 public:
  std::int64_t now_ns() noexcept override { return now_; }
  bool sleep_until(std::int64_t t_ns) noexcept override {
    if (t_ns > now_) now_ = t_ns;
    now_ += wake_lateness_ns(now_);
    return true;
  }
  bool is_virtual() const noexcept override { return true; }
  void advance(std::int64_t ns) noexcept { now_ += ns; }  ///< "execution time" in tests

  /// Lateness injected at a wake (0 by default).
  std::function<std::int64_t(std::int64_t wake_ns)> lateness;

 private:
  std::int64_t wake_lateness_ns(std::int64_t t) { return lateness ? lateness(t) : 0; }
  std::int64_t now_ = 0;
};

}  // namespace stc::hal
