#include "hal/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "core/error.hpp"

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

 private:
  void watch() {
    const auto check = std::chrono::nanoseconds(std::max<std::int64_t>(timeout_ns_ / 4, 100'000));
    std::unique_lock<std::mutex> lock(m_);
    while (!done_) {
      cv_.wait_for(lock, check);
      if (done_) break;
      if (!tripped_ && wall_ns() - last_ns_.load(std::memory_order_relaxed) > timeout_ns_) {
        daq_.emergency(safe_);
        tripped_.store(true, std::memory_order_release);
      }
    }
  }
  Daq& daq_;
  control::Command safe_;
  std::int64_t timeout_ns_ = 0;
  std::atomic<std::int64_t> last_ns_{0};
  std::atomic<bool> tripped_{false};
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace

RunSummary run_loop(Daq& daq, control::Controller& controller, Clock& clock, const LoopConfig& cfg,
                    TickSink* log) {
  const std::size_t N = cfg.samples_per_set;
  require_param(N >= 1 && N <= 1000, "samples_per_set", static_cast<double>(N), "1 <= samples_per_set <= 1000");
  const double T = daq.period_s();
  require_param(std::isfinite(T) && T > 0.0, "sample_period_s", T, "a positive sample period");
  require_param(cfg.overrun_limit >= 1, "overrun_limit", cfg.overrun_limit, "overrun_limit >= 1");
  require_param(cfg.watchdog_s == 0.0 || (cfg.watchdog_s >= 1e-3 && cfg.watchdog_s <= 60.0), "watchdog_s",
                cfg.watchdog_s, "0 (off) or 0.001 <= watchdog_s <= 60");
  const std::int64_t period_ns = std::llround(T * 1e9);
  const std::int64_t set_ns = period_ns * static_cast<std::int64_t>(N);
  const double late_s = cfg.late_wake_s >= 0.0 ? cfg.late_wake_s : 0.5 * T;

  // x_Des schedule as tick indices (no time accumulates in floating point).
  std::vector<std::uint64_t> xdes_tick;
  for (const auto& p : cfg.x_des) xdes_tick.push_back(control::tick_of(p.first, T));
  std::size_t xdes_seg = 0;
  auto x_des_at = [&](std::uint64_t k) noexcept {
    if (cfg.x_des.empty()) return std::numeric_limits<double>::quiet_NaN();
    while (xdes_seg + 1 < xdes_tick.size() && xdes_tick[xdes_seg + 1] <= k) ++xdes_seg;
    return cfg.x_des[xdes_seg].second;
  };

  std::vector<Reading> readings(N);
  const bool truth_on = cfg.record_truth && daq.has_truth();
  std::vector<Truth> truths(truth_on ? N : 0);
  std::vector<control::Command> commands(N, cfg.initial);
  std::vector<TickRecord> rows(N);
  const control::Command safe = controller.safe_command();

  RunSummary out;
  controller.reset();
  daq.start(cfg.initial);  // may throw: nothing has run yet
  const std::int64_t wall0 = wall_ns();
  std::unique_ptr<Watchdog> dog;
  if (cfg.watchdog_s > 0.0) dog = std::make_unique<Watchdog>(daq, safe, cfg.watchdog_s);

  const std::int64_t t0 = clock.now_ns();
  std::uint64_t k = 0, set = 0, next_progress = cfg.progress_every;
  bool stop = false;
  while (!stop) {
    if (cfg.samples && k >= cfg.samples) break;
    if (cfg.stop_signal && cfg.stop_signal->load(std::memory_order_relaxed)) {
      out.reason = StopReason::signal;
      break;
    }
    if (dog && dog->tripped()) {
      out.reason = StopReason::watchdog;
      break;
    }
    const std::int64_t target = t0 + static_cast<std::int64_t>(set + 1) * set_ns;
    if (!daq.paced() && !clock.sleep_until(target)) continue;  // a signal: the stop flag decides
    const std::int64_t wake = clock.now_ns();
    const std::int64_t wall_wake = wall_ns();
    const std::int64_t cpu_wake = thread_cpu_ns();
    const std::size_t n = cfg.samples ? static_cast<std::size_t>(std::min<std::uint64_t>(N, cfg.samples - k)) : N;
    const IoStatus st = daq.read(std::span<Reading>(readings.data(), n),
                                 std::span<Truth>(truths.data(), truth_on ? n : 0));
    out.last_io = st;
    if (st == IoStatus::interrupted) continue;  // nothing read; re-check the stop flag
    if (st == IoStatus::device_error || st == IoStatus::end_of_data) {
      out.reason = st == IoStatus::device_error ? StopReason::device_error : StopReason::end_of_data;
      break;
    }
    if (st != IoStatus::ok) ++out.stats.io_errors;
    if (st == IoStatus::dropout) ++out.stats.dropouts;
    for (std::size_t j = 0; j < n; ++j) {
      control::Command c = controller.step(readings[j].sample, x_des_at(k + j));
      TickRecord& r = rows[j];
      r.k = k + j;
      r.reading = &readings[j];
      r.truth = truth_on ? &truths[j] : nullptr;
      r.x_des_in = x_des_at(k + j);
      r.estimates = controller.estimates();
      r.loop_flags = (j == 0 ? kLoopSetStart : 0u) | (st != IoStatus::ok ? kLoopIoError : 0u);
      if (c.request_safe && !stop) {
        out.reason = StopReason::controller;
        stop = true;
      }
      if (stop) c = safe;
      commands[j] = c;
      r.command = c;
    }
    daq.write(std::span<const control::Command>(commands.data(), n));
    const std::int64_t end = clock.now_ns();
    const double exec_cpu_s = static_cast<double>(thread_cpu_ns() - cpu_wake) * 1e-9;
    if (dog) dog->beat();
    const double lat_s = static_cast<double>(wake - target) * 1e-9;
    const double exec_s = static_cast<double>(end - wake) * 1e-9;
    out.stats.wake_latency_s.add(lat_s);
    out.stats.exec_s.add(exec_s);
    out.stats.exec_cpu_s.add(exec_cpu_s);
    out.stats.wall_exec_s.add(static_cast<double>(wall_ns() - wall_wake) * 1e-9);
    ++out.stats.sets;
    std::uint32_t set_flags = 0;
    if (lat_s > late_s) {
      set_flags |= kLoopLateWake;
      ++out.stats.late_wakes;
    }
    const bool overrun = end > target + set_ns;
    if (overrun) {
      set_flags |= kLoopOverrun;
      ++out.stats.overruns;
    }
    for (std::size_t j = 0; j < n; ++j) {
      rows[j].loop_flags |= set_flags;
      rows[j].wake_latency_s = lat_s;
      rows[j].exec_s = exec_s;
      rows[j].exec_cpu_s = clock.is_virtual() ? 0.0 : exec_cpu_s;  // a virtual-clock log stays byte-identical
      if (log) log->append(rows[j]);
    }
    k += n;
    ++set;
    if (cfg.progress && k >= next_progress) {
      cfg.progress(k, cfg.samples);
      next_progress = k + cfg.progress_every;
    }
    if (overrun && cfg.overrun_policy == OverrunPolicy::safe && out.stats.overruns >= cfg.overrun_limit) {
      out.reason = StopReason::overruns;
      break;
    }
    if (overrun && cfg.overrun_policy == OverrunPolicy::skip) {
      // Catch up: every set whose instant has passed is read and logged as skipped, the commands held.
      const std::int64_t now = clock.now_ns();
      while (now > t0 + static_cast<std::int64_t>(set + 1) * set_ns && !(cfg.samples && k >= cfg.samples)) {
        const std::size_t m =
            cfg.samples ? static_cast<std::size_t>(std::min<std::uint64_t>(N, cfg.samples - k)) : N;
        const IoStatus s2 = daq.read(std::span<Reading>(readings.data(), m),
                                     std::span<Truth>(truths.data(), truth_on ? m : 0));
        if (s2 == IoStatus::device_error || s2 == IoStatus::end_of_data) {
          out.reason = s2 == IoStatus::device_error ? StopReason::device_error : StopReason::end_of_data;
          stop = true;
          break;
        }
        for (std::size_t j = 0; j < m; ++j) {
          TickRecord& r = rows[j];
          r.k = k + j;
          r.reading = &readings[j];
          r.truth = truth_on ? &truths[j] : nullptr;
          r.x_des_in = x_des_at(k + j);
          r.estimates = controller.estimates();
          r.command = commands[std::min(j, n - 1)];
          r.loop_flags = kLoopSkipped | (j == 0 ? kLoopSetStart : 0u);
          r.wake_latency_s = 0.0;
          r.exec_s = 0.0;
          if (log) log->append(r);
        }
        daq.write(std::span<const control::Command>(commands.data(), n));
        k += m;
        ++set;
        ++out.stats.skipped_sets;
      }
    }
  }
  if (out.reason == StopReason::signal && cfg.stop_signal) out.signal = cfg.stop_signal->load();
  // The safe state, whatever ended the run: the ramp retracted.
  std::fill(commands.begin(), commands.end(), safe);
  daq.write(commands);
  daq.emergency(safe);
  dog.reset();
  daq.stop();
  out.final_command = safe;
  out.samples = k;
  out.wall_s = static_cast<double>(wall_ns() - wall0) * 1e-9;
  return out;
}

}  // namespace stc::hal
