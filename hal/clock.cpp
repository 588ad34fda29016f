// MonotonicClock (hal/clock.hpp): CLOCK_MONOTONIC read in nanoseconds and slept to with an absolute clock_nanosleep;
// sleep_until() returns false only when a signal interrupted the sleep.
#include "hal/clock.hpp"

#include <cerrno>
#include <ctime>

namespace stc::hal {

std::int64_t MonotonicClock::now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

bool MonotonicClock::sleep_until(std::int64_t t_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  return rc != EINTR;  // returns the error number itself, not -1/errno
}

}  // namespace stc::hal
