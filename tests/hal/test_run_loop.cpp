// The fixed-rate loop's logic on a virtual clock with injected lateness and execution time (deadlines cannot
// be tested on a stock kernel, docs/notes.md): sets, schedules, overruns and the three policies, the stop flag,
// the watchdog, device errors. Expected values follow from the definitions in hal/run_loop.hpp, counted by
// hand for each case.
#include <gtest/gtest.h>

#include <ctime>

#include "fakes.hpp"
#include "core/error.hpp"
#include "hal/run_loop.hpp"

namespace stc::hal {
namespace {

using test::EchoController;
using test::FakeDaq;
using test::Rows;

/// What every case starts from: a fake device, a controller that echoes the tick, a virtual clock, a log and the
/// loop's default configuration; each case changes only what it tests.
class RunLoop : public ::testing::Test {
 protected:
  FakeDaq daq;
  EchoController c;
  VirtualClock clock;
  MonotonicClock wall;  // for the cases that need real time (the watchdog, the pacing)
  Rows log;
  LoopConfig cfg;

  RunSummary run() { return run_loop(daq, c, clock, cfg, &log); }
  RunSummary run_on_wall_clock() { return run_loop(daq, c, wall, cfg, &log); }
};

TEST_F(RunLoop, ReadsStepsAndWritesInSetsOfN) {
  cfg.samples_per_set = 20;
  cfg.samples = 110;  // 5 full sets and one of 10
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::completed);
  EXPECT_EQ(s.exit_code(), 0);
  EXPECT_EQ(s.samples, 110u);
  ASSERT_EQ(daq.read_sizes.size(), 6u);
  EXPECT_EQ(daq.read_sizes.back(), 10u);
  ASSERT_EQ(daq.writes.size(), 7u);  // one per set and the final safe write
  for (std::size_t j = 0; j < 20; ++j) EXPECT_EQ(daq.writes[2][j], 40.0 + static_cast<double>(j) + 0.5);
  EXPECT_EQ(daq.writes.back().front(), -7.0);  // the safe state
  EXPECT_EQ(daq.emergencies.load(), 1);
  EXPECT_EQ(s.final_command.phi_cmd_deg, -7.0);
  ASSERT_EQ(log.rows.size(), 110u);
  for (std::size_t k = 0; k < 110; ++k) {
    EXPECT_EQ(log.rows[k].k, k);
    EXPECT_EQ(log.rows[k].cmd, static_cast<double>(k) + 0.5);
    EXPECT_EQ((log.rows[k].flags & kLoopSetStart) != 0, k % 20 == 0) << k;
  }
  EXPECT_EQ(s.stats.sets, 6u);
  EXPECT_EQ(s.stats.overruns, 0u);
  EXPECT_EQ(clock.now_ns(), 6 * 20'000'000);  // the virtual clock jumped to each set's instant
  EXPECT_TRUE(daq.started && daq.stopped);
}

TEST_F(RunLoop, XDesScheduleByTick) {
  cfg.samples = 10;
  cfg.x_des = {{0.0, 5.0}, {0.003, 15.0}, {0.0071, 12.0}};  // ticks 0, 3, ceil(7.1) = 8
  run();
  const std::vector<double> want = {5, 5, 5, 15, 15, 15, 15, 15, 12, 12};
  EXPECT_EQ(c.x_des_seen, want);
}

TEST_F(RunLoop, OverrunWarnCountsAndFlagsTheSet) {
  cfg.samples_per_set = 4;
  cfg.samples = 40;  // 10 sets of 4 ms
  // Execution time: 5 ms in set 2 (ticks 8-11), 3.9 ms in set 5 (within its 4 ms budget), 4.5 ms in set 7.
  c.hook = [&](std::uint64_t k) {
    if (k == 8) clock.advance(5'000'000);
    if (k == 20) clock.advance(3'900'000);
    if (k == 28) clock.advance(4'500'000);
  };
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::completed);
  EXPECT_EQ(s.stats.overruns, 2u);
  for (const auto& r : log.rows) EXPECT_EQ((r.flags & kLoopOverrun) != 0, r.k / 4 == 2 || r.k / 4 == 7) << r.k;
  EXPECT_DOUBLE_EQ(s.stats.exec_s.max, 5e-3);
  // Set 2 woke at 12 ms and ended at 17 ms: set 3 (due at 16 ms) starts at once, 1 ms late (warn keeps the
  // grid); set 8 starts 0.5 ms late, which is not more than half a period.
  EXPECT_NE(log.rows[12].flags & kLoopLateWake, 0u);
  EXPECT_EQ(s.stats.late_wakes, 1u);
}

TEST_F(RunLoop, OverrunSafeEndsTheRunAtTheKthOverrun) {
  cfg.samples_per_set = 2;
  cfg.samples = 100;
  cfg.overrun_policy = OverrunPolicy::safe;
  cfg.overrun_limit = 3;
  c.hook = [&](std::uint64_t k) {
    if (k % 10 == 0) clock.advance(2'500'000);  // sets 0, 5, 10, ... overrun their 2 ms
  };
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::overruns);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.stats.overruns, 3u);
  EXPECT_EQ(s.samples, 22u);  // the third overrun is set 10 (ticks 20-21)
  EXPECT_EQ(daq.writes.back().front(), -7.0);
  EXPECT_EQ(daq.emergency_deg, -7.0);
}

TEST_F(RunLoop, OverrunSkipLogsTheMissedSetsAndKeepsTheGrid) {
  cfg.samples_per_set = 1;
  cfg.samples = 20;
  cfg.overrun_policy = OverrunPolicy::skip;
  c.hook = [&](std::uint64_t k) {
    if (k == 5) clock.advance(3'500'000);  // tick 5 wakes at 6 ms, ends at 9.5 ms: instants 7, 8, 9 ms passed
  };
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::completed);
  EXPECT_EQ(s.stats.overruns, 1u);
  EXPECT_EQ(s.stats.skipped_sets, 3u);
  ASSERT_EQ(log.rows.size(), 20u);
  for (std::uint64_t k = 0; k < 20; ++k) EXPECT_EQ((log.rows[k].flags & kLoopSkipped) != 0, k >= 6 && k <= 8) << k;
  for (std::uint64_t k = 6; k <= 8; ++k) EXPECT_EQ(log.rows[k].cmd, 5.5);  // the last command held
  EXPECT_EQ(c.k, 17u);  // the controller saw 20 − 3 samples
  EXPECT_EQ(log.rows[9].cmd, 9.5);
}

TEST_F(RunLoop, CaughtUpSetsLogNoComputeTime) {
  cfg.samples_per_set = 1;
  cfg.samples = 20;
  cfg.overrun_policy = OverrunPolicy::skip;
  // The controller's 5th step or later (its own count: on a loaded machine sets skipped before it shift it
  // against the loop's ticks, so the busy row is found by its time, not by this index).
  std::uint64_t busy_k = 0;
  c.hook = [&](std::uint64_t k) {
    if (k < 5 || busy_k) return;
    busy_k = k;
    // 4 ms of this thread's CPU (a busy wait, not a sleep; the thread's clock, as the loop measures it): the
    // set overruns and its row carries the time.
    auto thread_cpu_s = [] {
      timespec ts{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    };
    const double cpu0 = thread_cpu_s();
    while (thread_cpu_s() - cpu0 < 4e-3) {
    }
  };
  const RunSummary s = run_on_wall_clock();
  EXPECT_EQ(s.reason, StopReason::completed);
  ASSERT_GE(s.stats.skipped_sets, 1u);
  ASSERT_EQ(log.rows.size(), 20u);
  ASSERT_GE(busy_k, 5u);
  std::size_t busy_rows = 0;
  for (const auto& r : log.rows) {
    if (r.flags & kLoopSkipped) {
      EXPECT_EQ(r.exec_cpu_s, 0.0) << r.k;  // was the overrun set's 4 ms
    } else if (r.exec_cpu_s >= 3e-3) {
      ++busy_rows;  // the overrun set's own row carries its time
    }
  }
  EXPECT_GE(busy_rows, 1u);
}

TEST_F(RunLoop, LateWakesAreFlagged) {
  cfg.samples = 10;
  clock.lateness = [](std::int64_t t) -> std::int64_t { return t == 4'000'000 ? 700'000 : 100'000; };
  const RunSummary s = run();
  EXPECT_EQ(s.stats.late_wakes, 1u);  // 0.7 ms > half a period; 0.1 ms is not
  EXPECT_NEAR(s.stats.wake_latency_s.max, 7e-4, 1e-15);
  for (const auto& r : log.rows) EXPECT_EQ((r.flags & kLoopLateWake) != 0, r.k == 3) << r.k;
}

TEST_F(RunLoop, StopSignalEndsAfterTheSetWithTheSafeCommand) {
  std::atomic<int> flag{0};
  cfg.samples_per_set = 5;
  cfg.samples = 1000;
  cfg.stop_signal = &flag;
  c.hook = [&](std::uint64_t k) {
    if (k == 42) flag.store(2);
  };
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::signal);
  EXPECT_EQ(s.signal, 2);
  EXPECT_EQ(s.exit_code(), 130);
  EXPECT_EQ(s.samples, 45u);  // the set of tick 42 (40-44) completes and is logged
  EXPECT_EQ(log.rows.size(), 45u);
  EXPECT_EQ(daq.writes.back(), std::vector<double>(5, -7.0));
}

TEST_F(RunLoop, ControllerRequestsTheSafeState) {
  cfg.samples_per_set = 4;
  cfg.samples = 100;
  c.request_safe_tick = 9;
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::controller);
  EXPECT_EQ(s.samples, 12u);
  EXPECT_EQ(log.rows[8].cmd, 8.5);
  EXPECT_EQ(log.rows[9].cmd, -7.0);  // from the request on, the set carries the safe command
  EXPECT_EQ(log.rows[11].cmd, -7.0);
}

TEST_F(RunLoop, DeviceErrorGoesSafe) {
  cfg.samples = 100;
  daq.on_read = [](std::uint64_t set) { return set == 7 ? IoStatus::device_error : IoStatus::ok; };
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::device_error);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.samples, 7u);
  EXPECT_EQ(daq.emergency_deg, -7.0);
}

TEST_F(RunLoop, AReadFailureNamesTheSetAndTheDevicesWords) {
  cfg.samples = 100;
  cfg.samples_per_set = 5;
  daq.fault_text = "fake AI: buffer overflow";
  daq.on_read = [](std::uint64_t set) { return set == 7 ? IoStatus::device_error : IoStatus::ok; };
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::device_error);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.samples, 35u);
  EXPECT_EQ(log.rows.size(), 35u);  // every set before the failed read
  EXPECT_EQ(s.message, "read of set 7 (samples 35-39) failed: device error: fake AI: buffer overflow");
  EXPECT_TRUE(s.safe_confirmed);
  ASSERT_EQ(daq.writes.size(), 8u);  // 7 sets and the safe set
  EXPECT_EQ(daq.writes.back(), std::vector<double>(5, -7.0));
  EXPECT_EQ(daq.emergencies.load(), 1);
}

TEST_F(RunLoop, AWriteFailureStopsIntoTheSafeStateWithTheSetLogged) {
  cfg.samples = 100;
  cfg.samples_per_set = 10;
  daq.fault_text = "fake AO: comedi_data_write: cable unplugged";
  daq.on_write = [](std::uint64_t w) { return w == 3 ? IoStatus::device_error : IoStatus::ok; };
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::device_error);
  EXPECT_EQ(s.exit_code(), 1);
  EXPECT_EQ(s.samples, 40u);  // sets 0-3: the failed set was read and stepped, so it is logged
  ASSERT_EQ(log.rows.size(), 40u);
  for (std::size_t k = 0; k < 40; ++k) EXPECT_EQ((log.rows[k].flags & kLoopWriteError) != 0, k >= 30) << k;
  EXPECT_EQ(log.rows[35].cmd, 35.5);  // what the controller computed (the device did not take it)
  EXPECT_EQ(s.message, "write of set 3 (samples 30-39) failed: device error: fake AO: comedi_data_write: cable unplugged");
  ASSERT_EQ(daq.writes.size(), 5u);  // no set after the failure; the safe set
  EXPECT_EQ(daq.writes.back(), std::vector<double>(10, -7.0));
  EXPECT_EQ(daq.emergencies.load(), 1);
  EXPECT_EQ(daq.emergency_deg, -7.0);
  EXPECT_EQ(c.k, 40u);  // the controller was not stepped after the failure
  EXPECT_TRUE(daq.stopped);
}

TEST_F(RunLoop, ACatchUpWriteFailureStopsTheRunToo) {
  cfg.samples_per_set = 1;
  cfg.samples = 20;
  cfg.overrun_policy = OverrunPolicy::skip;
  c.hook = [&](std::uint64_t k) {
    if (k == 5) clock.advance(3'500'000);  // instants 7, 8, 9 ms passed: catch-up from tick 6
  };
  daq.on_write = [](std::uint64_t w) { return w == 6 ? IoStatus::device_error : IoStatus::ok; };  // the first catch-up write
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::device_error);
  EXPECT_EQ(s.samples, 7u);
  ASSERT_EQ(log.rows.size(), 7u);
  EXPECT_EQ(log.rows[6].flags & (kLoopSkipped | kLoopWriteError), kLoopSkipped | kLoopWriteError);
  EXPECT_EQ(log.rows[5].flags & kLoopWriteError, 0u);
  EXPECT_EQ(s.message, "catch-up write of set 6 (samples 6-6) failed: device error");  // the fake had no words
  EXPECT_EQ(daq.read_sizes.size(), 7u);  // no catch-up read after the failure
  EXPECT_EQ(daq.writes.back(), std::vector<double>(1, -7.0));
}

TEST_F(RunLoop, AFailedSafeWriteAfterACompletedRunIsADeviceError) {
  cfg.samples = 10;
  cfg.samples_per_set = 10;
  daq.on_write = [](std::uint64_t w) { return w == 1 ? IoStatus::device_error : IoStatus::ok; };  // the safe set
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::device_error);
  EXPECT_EQ(s.exit_code(), 1);  // the emergency path confirmed the safe command
  EXPECT_TRUE(s.safe_confirmed);
  EXPECT_EQ(s.message, "the safe command's write failed: device error");
  EXPECT_EQ(daq.emergencies.load(), 1);
}

TEST_F(RunLoop, AFailedEmergencyWriteSaysTheSafeStateMayNotBeReached) {
  cfg.samples = 100;
  cfg.samples_per_set = 10;
  daq.fault_text = "fake AO: gone";
  daq.on_write = [](std::uint64_t w) { return w >= 2 ? IoStatus::device_error : IoStatus::ok; };
  daq.emergency_status = IoStatus::device_error;
  const RunSummary s = run();
  EXPECT_EQ(s.reason, StopReason::device_error);
  EXPECT_FALSE(s.safe_confirmed);
  EXPECT_EQ(s.exit_code(), 3);
  EXPECT_EQ(s.message, "write of set 2 (samples 20-29) failed: device error: fake AO: gone; the safe command's write "
                       "failed: device error: fake AO: gone; the emergency write of the safe command failed: "
                       "device error: fake AO: gone; the safe state may not have been reached");
  EXPECT_EQ(s.samples, 30u);
}

TEST_F(RunLoop, WatchdogRetractsTheRampWhenASetHangs) {
  cfg.samples = 200;
  cfg.watchdog_s = 0.05;
  daq.on_read = [&](std::uint64_t set) {
    if (set == 10) std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a hung device
    return IoStatus::ok;
  };
  const RunSummary s = run_on_wall_clock();
  EXPECT_EQ(s.reason, StopReason::watchdog);
  EXPECT_EQ(s.samples, 11u);  // the hung set finishes, then the loop sees the trip
  EXPECT_GE(daq.emergencies.load(), 2);  // the watchdog's and the final one
  EXPECT_EQ(daq.emergency_deg, -7.0);
}

TEST_F(RunLoop, AFailedWatchdogEmergencyIsReported) {
  cfg.samples = 200;
  cfg.watchdog_s = 0.05;
  daq.emergency_status = IoStatus::device_error;
  daq.on_read = [&](std::uint64_t set) {
    if (set == 10) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    return IoStatus::ok;
  };
  const RunSummary s = run_on_wall_clock();
  EXPECT_EQ(s.reason, StopReason::watchdog);
  EXPECT_FALSE(s.safe_confirmed);
  EXPECT_EQ(s.exit_code(), 3);
  EXPECT_NE(s.message.find("the watchdog's emergency write failed"), std::string::npos) << s.message;
}

TEST_F(RunLoop, RealClockPacesTheSets) {
  cfg.samples_per_set = 10;
  cfg.samples = 50;  // 5 sets of 10 ms
  const auto t0 = wall.now_ns();
  const RunSummary s = run_on_wall_clock();
  const double elapsed_s = static_cast<double>(wall.now_ns() - t0) * 1e-9;
  EXPECT_EQ(s.samples, 50u);
  EXPECT_GE(elapsed_s, 0.050);  // absolute sleeps: never early
  EXPECT_GE(s.stats.wake_latency_s.min, 0.0);
}

TEST_F(RunLoop, RejectsABadConfigBeforeStarting) {
  cfg.samples_per_set = 0;
  EXPECT_THROW(run(), InputError);
  EXPECT_FALSE(daq.started);
}

}  // namespace
}  // namespace stc::hal
