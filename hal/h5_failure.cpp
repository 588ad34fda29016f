// The process-wide note of a failed HDF5 write (hal/h5_failure.hpp) and the exit that skips HDF5's teardown.
#include "hal/h5_failure.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace stc::hal {
namespace {
std::atomic<bool> failed{false};
}

void note_hdf5_write_failure() noexcept { failed.store(true, std::memory_order_relaxed); }
bool hdf5_write_failed() noexcept { return failed.load(std::memory_order_relaxed); }

int exit_code_after_hdf5(int code) {
  if (!hdf5_write_failed()) return code;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace stc::hal
