// The comedi device handle of hal/comedi_device.hpp: the open, and its one-line error that says what to check.
#include "hal/comedi_device.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace stc::hal {

ComediDevice::ComediDevice(OpenFn open, CloseFn close, const std::string& path) : close_(close) {
  errno = 0;
  dev_ = open(path.c_str());
  if (!dev_) {
    const int e = errno;
    throw std::runtime_error("cannot open the DAQ device '" + path + "': " +
                             (e ? std::strerror(e) : "comedi_open failed") +
                             " (is the board's comedi driver loaded, e.g. `comedi_config " + path +
                             " ni_pcimio`, and may this user read and write the device file?)");
  }
}

}  // namespace stc::hal
