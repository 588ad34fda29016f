// The loop thread's real-time setup (hal/realtime.hpp): SCHED_FIFO, then mlockall, each failure returned with its
// remedy in the message; and keep_freed_memory(), which keeps glibc's malloc from handing freed memory back.
#include "hal/realtime.hpp"

#include <malloc.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace stc::hal {

RealtimeResult apply_realtime(const RealtimeRequest& r) {
  RealtimeResult out;
  if (r.fifo_priority != 0) {
    if (r.fifo_priority < 1 || r.fifo_priority > 99) {
      out.ok = false;
      out.message = "SCHED_FIFO priority " + std::to_string(r.fifo_priority) + " is out of range; expected 1-99";
      return out;
    }
    sched_param p{};
    p.sched_priority = r.fifo_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) {
      const int e = errno;
      out.ok = false;
      out.message = "cannot switch to SCHED_FIFO priority " + std::to_string(r.fifo_priority) + ": " +
                    std::strerror(e) +
                    (e == EPERM ? " (run as root, grant CAP_SYS_NICE, or set an rtprio limit in "
                                  "/etc/security/limits.conf; or leave realtime.fifo_priority at 0)"
                                : "");
      return out;
    }
    out.message = "SCHED_FIFO priority " + std::to_string(r.fifo_priority);
  }
  if (r.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
      const int e = errno;
      out.ok = false;
      out.message = std::string("cannot lock memory (mlockall): ") + std::strerror(e) +
                    (e == EPERM || e == ENOMEM ? " (grant CAP_IPC_LOCK or raise the memlock limit, ulimit -l; or set "
                                                 "realtime.lock_memory: false)"
                                               : "");
      return out;
    }
    out.message += out.message.empty() ? "memory locked" : ", memory locked";
  }
  return out;
}

void keep_freed_memory() noexcept {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
}

}  // namespace stc::hal
