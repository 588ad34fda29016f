#pragma once
// The open comedi device file, owned: opened by the constructor (a std::runtime_error that says what to check
// when it cannot be), closed exactly once by the destructor, whatever happens between — a ComediDaq whose
// construction fails after the open (a missing subdevice, channel or range) leaves no handle behind. Not
// copyable (two owners would close it twice); movable, the moved-from handle owning nothing.
#include <comedilib.h>

#include <string>
#include <utility>

namespace stc::hal {

class ComediDevice {
 public:
  using OpenFn = comedi_t* (*)(const char*);
  using CloseFn = int (*)(comedi_t*);
  ComediDevice(OpenFn open, CloseFn close, const std::string& path);
  ~ComediDevice() { close(); }
  ComediDevice(const ComediDevice&) = delete;
  ComediDevice& operator=(const ComediDevice&) = delete;
  ComediDevice(ComediDevice&& o) noexcept : dev_(std::exchange(o.dev_, nullptr)), close_(o.close_) {}
  ComediDevice& operator=(ComediDevice&& o) noexcept {
    if (this != &o) {
      close();
      dev_ = std::exchange(o.dev_, nullptr);
      close_ = o.close_;
    }
    return *this;
  }
  comedi_t* get() const noexcept { return dev_; }
  /// Closes now; comedi_close's result (< 0: the driver reported an error; the handle is released anyway).
  int close() noexcept {
    if (!dev_) return 0;
    const int rc = close_(dev_);
    dev_ = nullptr;
    return rc;
  }

 private:
  comedi_t* dev_ = nullptr;
  CloseFn close_ = nullptr;
};

}  // namespace stc::hal
