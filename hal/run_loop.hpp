#pragma once
// The fixed-rate loop (docs/design.md, "The HAL and the loop"; docs/notes.md, "Real-time loop on Linux").
//
// One set of N samples per wake (§6.6: the rig read 20 samples, computed 20 commands, sent them):
//   wake at t_start + (s + 1)·N·T (absolute; a paced device blocks in read() instead)
//   → daq.read(N) → N × controller.step(sample, x_Des) → daq.write(N commands) → N rows to the run log.
// Statistics: wake latency (wake − its instant) and execution time (wake → write done), on the loop's clock;
// the wall-clock execution time beside them (in a virtual-clock run the loop clock does not move by itself).
// An overrun is a set whose work ended after the next set's instant. Policy (Simulink Real-Time's overload
// options, LabVIEW RT's "finished late"): warn (count, flag, carry on — the next wake is already due),
// skip (the sets whose instants passed are read and logged as skipped, the controller not stepped, the last
// commands held: the grid is kept and no sample is lost), safe (the K-th overrun puts the ramp to its safe
// angle and ends the run). The watchdog is a thread that retracts the ramp through Daq::emergency when the
// loop has not finished a set for `watchdog_s` of wall time (a hung device or solver). SIGINT/SIGTERM (the
// stop flag of hal/signals.hpp), a device error (a failed read or a failed write, in a set or in the skip
// policy's catch-up), the end of replay data or a controller's request end the run the same way: the safe
// command written, Daq::emergency called, the rows up to the stop logged (a set whose write failed is logged,
// flagged), and RunSummary::message saying what failed. Nothing here allocates after construction of the
// buffers, before the first wake, until the run has stopped.
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "controller/control/controller.hpp"
#include "hal/clock.hpp"
#include "hal/daq.hpp"

namespace stc::hal {

enum class OverrunPolicy { warn, skip, safe };
const char* to_string(OverrunPolicy p) noexcept;

enum class StopReason { completed, signal, overruns, watchdog, device_error, end_of_data, controller };
const char* to_string(StopReason r) noexcept;

/// Bits of the per-sample loop flags (logged as loop/flags).
enum LoopFlag : std::uint32_t {
  kLoopOverrun = 1u << 0,   ///< this sample's set finished after the next set's instant
  kLoopLateWake = 1u << 1,  ///< the set woke more than `late_wake_s` after its instant
  kLoopSkipped = 1u << 2,   ///< read during catch-up (policy skip): the controller did not see it
  kLoopIoError = 1u << 3,   ///< the read of this set returned a status other than ok
  kLoopSetStart = 1u << 4,  ///< the first sample of a set
  kLoopWriteError = 1u << 5,  ///< the write of this sample's set failed (the run stops into the safe state)
};

/// One logged row.
struct TickRecord {
  std::uint64_t k = 0;
  const Reading* reading = nullptr;
  const Truth* truth = nullptr;  ///< null when the backend has none or truth is not recorded
  control::Command command;
  control::Estimates estimates;
  double x_des_in = std::numeric_limits<double>::quiet_NaN();
  std::uint32_t loop_flags = 0;
  double wake_latency_s = 0.0;  ///< of this sample's set, loop clock
  double exec_s = 0.0;          ///< of this sample's set, loop clock
  double exec_cpu_s = 0.0;      ///< of this sample's set, the loop thread's CPU time (what the code spent)
};

class TickSink {
 public:
  virtual ~TickSink() = default;
  virtual void append(const TickRecord& r) noexcept = 0;
};

struct LoopConfig {
  std::size_t samples_per_set = 1;
  std::uint64_t samples = 0;  ///< samples to run; 0: until stopped or the data ends
  control::RampProgram x_des; ///< (t_s from the first sample, in); empty: NaN
  control::Command initial;   ///< held by the actuator when the device starts
  OverrunPolicy overrun_policy = OverrunPolicy::warn;
  unsigned overrun_limit = 10;    ///< policy safe: the K-th overrun ends the run
  double late_wake_s = -1.0;      ///< a wake later than this is flagged; < 0: half a sample period
  double watchdog_s = 0.0;        ///< 0: no watchdog
  bool record_truth = true;
  const std::atomic<int>* stop_signal = nullptr;  ///< non-zero: stop (the signal's number)
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;  ///< every `progress_every` samples
  std::uint64_t progress_every = 500;
};

struct Stat {
  std::uint64_t n = 0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  void add(double x) noexcept {
    ++n;
    sum += x;
    if (x < min) min = x;
    if (x > max) max = x;
  }
  double mean() const noexcept { return n ? sum / static_cast<double>(n) : 0.0; }
};

struct LoopStats {
  Stat wake_latency_s, exec_s, wall_exec_s, exec_cpu_s;  ///< per set (exec_cpu_s: the thread's CPU time)
  std::uint64_t sets = 0, overruns = 0, skipped_sets = 0, late_wakes = 0, io_errors = 0, dropouts = 0;
};

struct RunSummary {
  std::uint64_t samples = 0;
  StopReason reason = StopReason::completed;
  int signal = 0;
  IoStatus last_io = IoStatus::ok;
  LoopStats stats;
  control::Command final_command;  ///< what was commanded last (the safe command)
  double wall_s = 0.0;
  /// Why the run stopped, in words: the failed call (read or write, which set and samples), its status and
  /// the device's own message, and a safe state the device did not confirm. Empty when the run completed.
  std::string message;
  /// False when an emergency write (the loop's, or the watchdog's) failed: the ramp may not be retracted.
  bool safe_confirmed = true;
  /// 0 completed (or replay data ended), 128 + signal after SIGINT/SIGTERM, 1 any other stop; 3 whenever the
  /// safe state was not confirmed (it wins over the others: the operator must check the ramp).
  int exit_code() const noexcept;
};

/// Runs until `config.samples` samples, a stop signal or a fault. Throws only from daq.start() (before
/// anything runs) and for a bad config (InputError).
RunSummary run_loop(Daq& daq, control::Controller& controller, Clock& clock, const LoopConfig& config,
                    TickSink* log);

}  // namespace stc::hal
