// The stop-signal guard (hal/signals.hpp): one process-wide lock-free atomic that the SIGINT/SIGTERM handler stores the
// signal number in, installed without SA_RESTART; the destructor puts the previous handlers back.
#include "hal/signals.hpp"

namespace stc::hal {
namespace {
std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");
extern "C" void on_stop_signal(int sig) { g_stop.store(sig, std::memory_order_relaxed); }
}  // namespace

StopSignals::StopSignals() {
  g_stop.store(0);
  struct sigaction sa{};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: clock_nanosleep and read return EINTR
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<int>& StopSignals::flag() const noexcept { return g_stop; }
void StopSignals::reset() noexcept { g_stop.store(0); }

}  // namespace stc::hal
