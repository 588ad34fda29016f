// The fixed-rate loop (hal/run_loop.hpp holds the contract): each set's steps (read, step, write, timing and flags,
// rows to the log) as helpers over buffers sized before the first wake, the watchdog thread, the skip policy's
// catch-up, and the safe command written and emergency() called however the run ends.
#include "hal/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "core/error.hpp"
#include "hal/fault_text.hpp"

namespace stc::hal {

const char* to_string(OverrunPolicy p) noexcept {
  switch (p) {
    case OverrunPolicy::warn: return "warn";
    case OverrunPolicy::skip: return "skip";
    case OverrunPolicy::safe: return "safe";
  }
  return "?";
}

const char* to_string(StopReason r) noexcept {
  switch (r) {
    case StopReason::completed: return "completed";
    case StopReason::signal: return "signal";
    case StopReason::overruns: return "overruns";
    case StopReason::watchdog: return "watchdog";
    case StopReason::device_error: return "device_error";
    case StopReason::end_of_data: return "end_of_data";
    case StopReason::controller: return "controller";
  }
  return "?";
}

int RunSummary::exit_code() const noexcept {
  if (!safe_confirmed) return 3;
  switch (reason) {
    case StopReason::completed:
    case StopReason::end_of_data: return 0;
    case StopReason::signal: return 128 + signal;
    default: return 1;
  }
}

namespace {

std::int64_t wall_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// This thread's CPU time: beside the loop clock's exec time it tells what the code spent from what the
/// machine took (preemption, a hypervisor's steal), which the wall clock counts alike.
std::int64_t thread_cpu_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

/// The watchdog: a thread that retracts the ramp when the loop's heartbeat (the wall time of the last set
/// finished) is older than the timeout. It only reads atomics and calls Daq::emergency.
class Watchdog {
 public:
  Watchdog(Daq& daq, control::Command safe, double timeout_s) : daq_(daq), safe_(safe) {
    timeout_ns_ = static_cast<std::int64_t>(timeout_s * 1e9);
    beat();
    thread_ = std::thread([this] { watch(); });
  }
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(m_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void beat() noexcept { last_ns_.store(wall_ns(), std::memory_order_relaxed); }
  bool tripped() const noexcept { return tripped_.load(std::memory_order_acquire); }
  /// Whether its emergency write failed (the device did not confirm the safe command).
  bool emergency_failed() const noexcept { return failed_.load(std::memory_order_acquire); }

 private:
  void watch() {
    const auto check = std::chrono::nanoseconds(std::max<std::int64_t>(timeout_ns_ / 4, 100'000));
    std::unique_lock<std::mutex> lock(m_);
    while (!done_) {
      cv_.wait_for(lock, check);
      if (done_) break;
      if (!tripped_ && wall_ns() - last_ns_.load(std::memory_order_relaxed) > timeout_ns_) {
        if (daq_.emergency(safe_) != IoStatus::ok) failed_.store(true, std::memory_order_release);
        tripped_.store(true, std::memory_order_release);
      }
    }
  }
  Daq& daq_;
  control::Command safe_;
  std::int64_t timeout_ns_ = 0;
  std::atomic<std::int64_t> last_ns_{0};
  std::atomic<bool> tripped_{false}, failed_{false};
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

/// The loop's constants, from the config and the device's period.
struct LoopTiming {
  std::size_t N = 0;        ///< samples per set
  double T = 0.0;           ///< sample period, s
  std::int64_t set_ns = 0;  ///< one set's span on the loop clock
  double late_s = 0.0;      ///< a wake later than this after its instant is flagged
};

/// Checks the config (InputError naming the parameter, in the order below) and derives the loop's constants.
LoopTiming loop_timing(const Daq& daq, const LoopConfig& cfg) {
  LoopTiming lt;
  lt.N = cfg.samples_per_set;
  require_param(lt.N >= 1 && lt.N <= 1000, "samples_per_set", static_cast<double>(lt.N),
                "1 <= samples_per_set <= 1000");
  lt.T = daq.period_s();
  require_param(std::isfinite(lt.T) && lt.T > 0.0, "sample_period_s", lt.T, "a positive sample period");
  require_param(cfg.overrun_limit >= 1, "overrun_limit", cfg.overrun_limit, "overrun_limit >= 1");
  require_param(cfg.watchdog_s == 0.0 || (cfg.watchdog_s >= 1e-3 && cfg.watchdog_s <= 60.0), "watchdog_s",
                cfg.watchdog_s, "0 (off) or 0.001 <= watchdog_s <= 60");
  const std::int64_t period_ns = std::llround(lt.T * 1e9);
  lt.set_ns = period_ns * static_cast<std::int64_t>(lt.N);
  lt.late_s = cfg.late_wake_s >= 0.0 ? cfg.late_wake_s : 0.5 * lt.T;
  return lt;
}

/// The x_Des schedule as tick indices (no time accumulates in floating point). at() is asked in tick order,
/// so the segment only moves forward; it does not allocate.
class XDesSchedule {
 public:
  XDesSchedule(const control::RampProgram& program, double T) : program_(program) {
    for (const auto& p : program_) tick_.push_back(control::tick_of(p.first, T));
  }
  /// The set point at tick k; NaN without a program.
  double at(std::uint64_t k) noexcept {
    if (program_.empty()) return std::numeric_limits<double>::quiet_NaN();
    while (seg_ + 1 < tick_.size() && tick_[seg_ + 1] <= k) ++seg_;
    return program_[seg_].second;
  }

 private:
  const control::RampProgram& program_;
  std::vector<std::uint64_t> tick_;
  std::size_t seg_ = 0;
};

/// One set's buffers, sized once before the first wake: nothing on the per-set path allocates.
struct SetBuffers {
  SetBuffers(std::size_t N, const LoopConfig& cfg, const Daq& daq)
      : readings(N),
        truth_on(cfg.record_truth && daq.has_truth()),
        truths(truth_on ? N : 0),
        commands(N, cfg.initial),
        rows(N) {}
  std::vector<Reading> readings;
  const bool truth_on;
  std::vector<Truth> truths;
  std::vector<control::Command> commands;
  std::vector<TickRecord> rows;
};

/// What a run works with, fixed from the first wake on; the per-set helpers below take it by reference.
struct RunParts {
  Daq& daq;
  control::Controller& controller;
  Clock& clock;
  const LoopConfig& cfg;
  TickSink* log;
  const LoopTiming& timing;
  XDesSchedule& xdes;
  SetBuffers& buf;
  const control::Command& safe;
  Watchdog* dog;    ///< null: no watchdog
  std::int64_t t0;  ///< the loop clock at the start: set s is due at t0 + (s + 1)·set_ns
};

/// A failed call on the loop's path: which, for which set and samples, its status and the device's words
/// (copied at once: the next call on the device may replace them; a fixed buffer, nothing allocates).
struct LoopFault {
  const char* call = nullptr;  ///< null: none; else "read", "write", "catch-up read", "catch-up write"
  std::uint64_t set = 0, first = 0, n = 0;
  IoStatus status = IoStatus::ok;
  FaultText detail;
};

/// Where the loop stands: samples done, sets done (skipped ones included), the next progress report, the stop,
/// and the fault that stopped it.
struct LoopState {
  std::uint64_t k = 0, set = 0, next_progress = 0;
  bool stop = false;
  LoopFault fault;
};

/// Records the failed `call` on the set that starts at sample `first` and stops the run as a device error.
void record_fault(const Daq& daq, const char* call, IoStatus st, std::uint64_t first, std::size_t n, LoopState& ls,
                  RunSummary& out) noexcept {
  LoopFault& f = ls.fault;
  f.call = call;
  f.set = ls.set;
  f.first = first;
  f.n = n;
  f.status = st;
  f.detail.set(daq.fault());
  out.reason = StopReason::device_error;
  ls.stop = true;
}

/// One set's instants: its deadline, and its wake on the loop clock, the wall clock and the thread's CPU clock.
struct SetTimes {
  std::int64_t target, wake, wall_wake, cpu_wake;
};

/// Whether the run ends before the next set: all samples done (completed), a stop signal, the watchdog.
bool stop_before_set(const RunParts& run, std::uint64_t k, RunSummary& out) noexcept {
  if (run.cfg.samples && k >= run.cfg.samples) return true;
  if (run.cfg.stop_signal && run.cfg.stop_signal->load(std::memory_order_relaxed)) {
    out.reason = StopReason::signal;
    return true;
  }
  if (run.dog && run.dog->tripped()) {
    out.reason = StopReason::watchdog;
    return true;
  }
  return false;
}

/// The samples of the set that starts at sample k: N, or what is left of `cfg.samples`.
std::size_t set_size(const RunParts& run, std::uint64_t k) noexcept {
  const LoopConfig& cfg = run.cfg;
  const std::size_t N = run.timing.N;
  return cfg.samples ? static_cast<std::size_t>(std::min<std::uint64_t>(N, cfg.samples - k)) : N;
}

/// Reads the next `n` samples, and their truth where it is recorded, into the set's buffers.
IoStatus read_set(const RunParts& run, std::size_t n) noexcept {
  SetBuffers& b = run.buf;
  return run.daq.read(std::span<Reading>(b.readings.data(), n),
                      std::span<Truth>(b.truths.data(), b.truth_on ? n : 0));
}

/// Whether a read's status ends the run: the device failed, or the replay data ended.
bool ends_run(IoStatus st) noexcept { return st == IoStatus::device_error || st == IoStatus::end_of_data; }

/// The stop reason of a status for which ends_run().
StopReason stop_reason_of(IoStatus st) noexcept {
  return st == IoStatus::device_error ? StopReason::device_error : StopReason::end_of_data;
}

/// Row j of the set that starts at sample k, its fields before the command filled in: the tick, the reading,
/// the truth, the set point (x_Des looked up again) and the controller's estimates.
TickRecord& begin_row(const RunParts& run, std::size_t j, std::uint64_t k) noexcept {
  SetBuffers& b = run.buf;
  TickRecord& r = b.rows[j];
  r.k = k + j;
  r.reading = &b.readings[j];
  r.truth = b.truth_on ? &b.truths[j] : nullptr;
  r.x_des_in = run.xdes.at(k + j);
  r.estimates = run.controller.estimates();
  return r;
}

/// Steps the controller over the set's `n` samples, filling in their commands and rows. A controller's request
/// for the safe state stops the run, and from that sample on the safe command is what is written.
void step_set(const RunParts& run, std::uint64_t k, std::size_t n, IoStatus st, bool& stop,
              RunSummary& out) noexcept {
  for (std::size_t j = 0; j < n; ++j) {
    control::Command c = run.controller.step(run.buf.readings[j].sample, run.xdes.at(k + j));
    TickRecord& r = begin_row(run, j, k);
    r.loop_flags = (j == 0 ? kLoopSetStart : 0u) | (st != IoStatus::ok ? kLoopIoError : 0u);
    if (c.request_safe && !stop) {
      out.reason = StopReason::controller;
      stop = true;
    }
    if (stop) c = run.safe;
    run.buf.commands[j] = c;
    r.command = c;
  }
}

/// After the set's write: the watchdog's heartbeat, the set's timing into the statistics and into its `n`
/// rows with the flags it earned (a late wake, an overrun), the rows to the log. Returns whether it overran.
bool finish_set(const RunParts& run, const SetTimes& tm, std::size_t n, LoopStats& stats) noexcept {
  const std::int64_t end = run.clock.now_ns();
  const double exec_cpu_s = static_cast<double>(thread_cpu_ns() - tm.cpu_wake) * 1e-9;
  if (run.dog) run.dog->beat();
  const double lat_s = static_cast<double>(tm.wake - tm.target) * 1e-9;
  const double exec_s = static_cast<double>(end - tm.wake) * 1e-9;
  stats.wake_latency_s.add(lat_s);
  stats.exec_s.add(exec_s);
  stats.exec_cpu_s.add(exec_cpu_s);
  stats.wall_exec_s.add(static_cast<double>(wall_ns() - tm.wall_wake) * 1e-9);
  ++stats.sets;
  std::uint32_t set_flags = 0;
  if (lat_s > run.timing.late_s) {
    set_flags |= kLoopLateWake;
    ++stats.late_wakes;
  }
  const bool overrun = end > tm.target + run.timing.set_ns;
  if (overrun) {
    set_flags |= kLoopOverrun;
    ++stats.overruns;
  }
  std::vector<TickRecord>& rows = run.buf.rows;
  for (std::size_t j = 0; j < n; ++j) {
    rows[j].loop_flags |= set_flags;
    rows[j].wake_latency_s = lat_s;
    rows[j].exec_s = exec_s;
    rows[j].exec_cpu_s = run.clock.is_virtual() ? 0.0 : exec_cpu_s;  // a virtual-clock log stays byte-identical
    if (run.log) run.log->append(rows[j]);
  }
  return overrun;
}

/// Calls cfg.progress once `progress_every` more samples are done.
void report_progress(const LoopConfig& cfg, LoopState& ls) {
  if (cfg.progress && ls.k >= ls.next_progress) {
    cfg.progress(ls.k, cfg.samples);
    ls.next_progress = ls.k + cfg.progress_every;
  }
}

/// Policy skip, after an overrun of a set of `n` samples: catch up. Every set whose instant has passed is read
/// and logged as skipped, the controller not stepped, that set's commands held (written again); a failed
/// device or the end of the data stops the run.
void catch_up(const RunParts& run, std::size_t n, LoopState& ls, RunSummary& out) noexcept {
  const LoopConfig& cfg = run.cfg;
  const std::int64_t now = run.clock.now_ns();
  while (now > run.t0 + static_cast<std::int64_t>(ls.set + 1) * run.timing.set_ns &&
         !(cfg.samples && ls.k >= cfg.samples)) {
    const std::size_t m = set_size(run, ls.k);
    const IoStatus s2 = read_set(run, m);
    if (s2 == IoStatus::device_error) {
      record_fault(run.daq, "catch-up read", s2, ls.k, m, ls, out);
      break;
    }
    if (ends_run(s2)) {
      out.reason = stop_reason_of(s2);
      ls.stop = true;
      break;
    }
    for (std::size_t j = 0; j < m; ++j) {
      TickRecord& r = begin_row(run, j, ls.k);
      r.command = run.buf.commands[std::min(j, n - 1)];
      r.loop_flags = kLoopSkipped | (j == 0 ? kLoopSetStart : 0u);
      r.wake_latency_s = 0.0;
      r.exec_s = 0.0;
      r.exec_cpu_s = 0.0;  // nothing computed for it (the buffer's row still holds the overrun set's time)
    }
    const IoStatus w = run.daq.write(std::span<const control::Command>(run.buf.commands.data(), n));
    if (w != IoStatus::ok) record_fault(run.daq, "catch-up write", w, ls.k, m, ls, out);
    for (std::size_t j = 0; j < m; ++j) {
      if (w != IoStatus::ok) run.buf.rows[j].loop_flags |= kLoopWriteError;
      if (run.log) run.log->append(run.buf.rows[j]);
    }
    ls.k += m;
    ++ls.set;
    ++out.stats.skipped_sets;
    if (ls.stop) break;
  }
}

/// What the end of the run wrote and whether the device confirmed it.
struct SafeEnd {
  IoStatus write = IoStatus::ok, emergency = IoStatus::ok;
  FaultText write_detail, emergency_detail, watchdog_detail;
  bool watchdog_failed = false;
};

/// The safe state, whatever ended the run: the safe command written for the whole set, then the emergency
/// path (which a device honours even when its buffered write failed).
void go_safe(Daq& daq, SetBuffers& buf, const control::Command& safe, SafeEnd& end) noexcept {
  std::fill(buf.commands.begin(), buf.commands.end(), safe);
  end.write = daq.write(buf.commands);
  if (end.write != IoStatus::ok) end.write_detail.set(daq.fault());
  end.emergency = daq.emergency(safe);
  if (end.emergency != IoStatus::ok) end.emergency_detail.set(daq.emergency_fault());
}

/// ": the device's words", or nothing when it had none.
std::string detail_of(const FaultText& t) {
  return t.view().empty() ? std::string() : ": " + std::string(t.view());
}

/// RunSummary::message after the run (it may allocate now): the stop, the failed call, the safe state.
std::string describe_stop(const RunSummary& out, const LoopState& ls, const SafeEnd& end, double watchdog_s) {
  std::string m;
  const LoopFault& f = ls.fault;
  if (f.call)
    m = std::string(f.call) + " of set " + std::to_string(f.set) + " (samples " + std::to_string(f.first) + "-" +
        std::to_string(f.first + f.n - 1) + ") failed: " + to_string(f.status) + detail_of(f.detail);
  else if (out.reason == StopReason::end_of_data)
    m = "the recorded samples ended after " + std::to_string(ls.k);
  else if (out.reason == StopReason::watchdog)
    m = "no set finished within the watchdog's " + std::to_string(watchdog_s) + " s (wall time)";
  else if (out.reason == StopReason::overruns)
    m = std::to_string(out.stats.overruns) + " overruns (policy safe)";
  else if (out.reason == StopReason::controller)
    m = "the controller requested the safe state";
  else if (out.reason == StopReason::signal)
    m = "stopped by signal " + std::to_string(out.signal);
  auto add = [&m](const std::string& s) { m += (m.empty() ? "" : "; ") + s; };
  if (end.write != IoStatus::ok)
    add(std::string("the safe command's write failed: ") + to_string(end.write) + detail_of(end.write_detail));
  if (end.emergency != IoStatus::ok)
    add(std::string("the emergency write of the safe command failed: ") + to_string(end.emergency) +
        detail_of(end.emergency_detail) + "; the safe state may not have been reached");
  if (end.watchdog_failed)
    add("the watchdog's emergency write failed" + detail_of(end.watchdog_detail) +
        "; the safe state may not have been reached");
  return m;
}

/// One set: the read (a device error or the end of the data stops the run), the controller's steps, the
/// write (a failure stops the run, the set logged and flagged), the timing and the rows. Returns whether it
/// overran; false too when nothing was read.
bool run_set(const RunParts& run, const SetTimes& times, LoopState& ls, RunSummary& out) noexcept {
  const std::size_t n = set_size(run, ls.k);
  const IoStatus st = read_set(run, n);
  out.last_io = st;
  if (st == IoStatus::interrupted) return false;  // nothing read; re-check the stop flag
  if (st == IoStatus::device_error) {
    record_fault(run.daq, "read", st, ls.k, n, ls, out);
    return false;
  }
  if (ends_run(st)) {
    out.reason = stop_reason_of(st);
    ls.stop = true;
    return false;
  }
  if (st != IoStatus::ok) ++out.stats.io_errors;
  if (st == IoStatus::dropout) ++out.stats.dropouts;
  step_set(run, ls.k, n, st, ls.stop, out);
  const IoStatus w = run.daq.write(std::span<const control::Command>(run.buf.commands.data(), n));
  if (w != IoStatus::ok) {
    record_fault(run.daq, "write", w, ls.k, n, ls, out);
    for (std::size_t j = 0; j < n; ++j) run.buf.rows[j].loop_flags |= kLoopWriteError;
  }
  const bool overrun = finish_set(run, times, n, out.stats);
  ls.k += n;
  ++ls.set;
  return overrun;
}

}  // namespace

RunSummary run_loop(Daq& daq, control::Controller& controller, Clock& clock, const LoopConfig& cfg,
                    TickSink* log) {
  const LoopTiming timing = loop_timing(daq, cfg);
  XDesSchedule xdes(cfg.x_des, timing.T);
  SetBuffers buf(timing.N, cfg, daq);
  const control::Command safe = controller.safe_command();

  RunSummary out;
  controller.reset();
  daq.start(cfg.initial);  // may throw: nothing has run yet
  const std::int64_t wall0 = wall_ns();
  std::unique_ptr<Watchdog> dog;
  if (cfg.watchdog_s > 0.0) dog = std::make_unique<Watchdog>(daq, safe, cfg.watchdog_s);

  const std::int64_t t0 = clock.now_ns();
  const RunParts run{daq, controller, clock, cfg, log, timing, xdes, buf, safe, dog.get(), t0};
  LoopState ls;
  ls.next_progress = cfg.progress_every;
  while (!ls.stop) {
    if (stop_before_set(run, ls.k, out)) break;
    const std::int64_t target = t0 + static_cast<std::int64_t>(ls.set + 1) * timing.set_ns;
    if (!daq.paced() && !clock.sleep_until(target)) continue;  // a signal: the stop flag decides
    const SetTimes times{target, clock.now_ns(), wall_ns(), thread_cpu_ns()};  // braced: the clocks read in this order
    const std::uint64_t k_before = ls.k;
    const bool overrun = run_set(run, times, ls, out);
    if (ls.k == k_before) continue;  // nothing read (interrupted, or the run stopped)
    report_progress(cfg, ls);
    if (ls.fault.call) break;  // the write failed: the safe state now
    if (overrun && cfg.overrun_policy == OverrunPolicy::safe && out.stats.overruns >= cfg.overrun_limit) {
      out.reason = StopReason::overruns;
      break;
    }
    if (overrun && cfg.overrun_policy == OverrunPolicy::skip) catch_up(run, timing.N, ls, out);
  }
  if (out.reason == StopReason::signal && cfg.stop_signal) out.signal = cfg.stop_signal->load();
  SafeEnd end;
  go_safe(daq, buf, safe, end);
  end.watchdog_failed = dog && dog->emergency_failed();
  if (end.watchdog_failed) end.watchdog_detail.set(daq.emergency_fault());
  dog.reset();
  daq.stop();
  if (end.write != IoStatus::ok && out.reason == StopReason::completed) out.reason = StopReason::device_error;
  out.safe_confirmed = end.emergency == IoStatus::ok && !end.watchdog_failed;
  out.message = describe_stop(out, ls, end, cfg.watchdog_s);
  out.final_command = safe;
  out.samples = ls.k;
  out.wall_s = static_cast<double>(wall_ns() - wall0) * 1e-9;
  return out;
}

}  // namespace stc::hal
