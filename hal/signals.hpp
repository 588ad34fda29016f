#pragma once
// SIGINT/SIGTERM → a stop flag the loop polls once per set (and that interrupts its sleep: the handlers are
// installed without SA_RESTART). The handler only stores the signal number into a lock-free atomic, which is
// async-signal-safe. The previous handlers come back when the guard goes.
#include <atomic>
#include <csignal>

namespace stc::hal {

class StopSignals {
 public:
  StopSignals();   ///< installs the handlers for SIGINT and SIGTERM
  ~StopSignals();  ///< restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  const std::atomic<int>& flag() const noexcept;
  static void reset() noexcept;  ///< clears the flag (tests)

 private:
  struct sigaction old_int_{}, old_term_{};
};

}  // namespace stc::hal
