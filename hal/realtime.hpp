#pragma once
// Optional real-time setup of the loop's thread (docs/notes.md): SCHED_FIFO at a priority and mlockall(MCL_CURRENT
// | MCL_FUTURE). Without the privilege (CAP_SYS_NICE / an rtprio limit, CAP_IPC_LOCK / a memlock limit) the
// request fails with a message that says what to change, rather than silently running without.
#include <string>

namespace stc::hal {

struct RealtimeRequest {
  int fifo_priority = 0;  ///< 1–99; 0: leave the scheduler alone
  bool lock_memory = false;
};

struct RealtimeResult {
  bool ok = true;
  std::string message;  ///< empty when nothing was requested; else what was done or why it failed
};

RealtimeResult apply_realtime(const RealtimeRequest& r);

/// Keeps freed memory in the process instead of returning it to the kernel (glibc mallopt: no mmap for
/// large blocks, no trimming). The run log's compressor allocates and frees a few hundred kB per chunk; with
/// mmap/munmap each time, the page faults and TLB shoot-downs cost the loop's thread milliseconds (measured:
/// 34 ms per 250-row chunk on a 2-vCPU VM, 1 ms without). Standard real-time practice (no page faults after
/// start-up); process-wide, called by the run commands before the loop starts. Idempotent.
void keep_freed_memory() noexcept;

}  // namespace stc::hal
