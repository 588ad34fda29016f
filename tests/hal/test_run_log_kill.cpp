// A run log survives its writer's SIGKILL: a child process appends rows at the rig's pace (1 kHz) until the parent
// kills it; the log then opens (HDF5 leaves it marked "open for write", so as a SWMR reader), says that its writer
// never closed it, holds every row up to 1 s before the kill with the values written, and every dataset reads to the
// same length.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "hal/h5_reader.hpp"
#include "hal/run_log.hpp"

namespace stc::hal {
namespace {

constexpr double kRateHz = 1000.0;

/// The child: rows at 1 kHz, forever; `appended` counts them where the parent can see it.
[[noreturn]] void write_until_killed(const std::string& path, std::atomic<std::uint64_t>* appended) {
  RunLogConfig c;
  c.path = path;
  c.truth = false;
  c.chunk_rows = 250;  // what a 1 kHz run uses: a flush every 0.25 s
  RunLog log(c);
  Reading rd;
  TickRecord r;
  r.reading = &rd;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0;; ++k) {
    rd.sample.t_s = static_cast<double>(k) / kRateHz;
    r.k = k;
    r.x_des_in = static_cast<double>(k);
    log.append(r);
    appended->store(k + 1, std::memory_order_release);
    std::this_thread::sleep_until(t0 + std::chrono::microseconds(static_cast<long long>(1e6 * static_cast<double>(k + 1) / kRateHz)));
  }
}

TEST(RunLogKill, EveryRowUpToOneSecondBeforeTheKillIsReadable) {
  const std::string path = (std::filesystem::temp_directory_path() / "stc_test_runlog_killed.h5").string();
  std::filesystem::remove(path);
  auto* appended = static_cast<std::atomic<std::uint64_t>*>(
      mmap(nullptr, sizeof(std::atomic<std::uint64_t>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  ASSERT_NE(appended, MAP_FAILED);
  new (appended) std::atomic<std::uint64_t>(0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) write_until_killed(path, appended);
  // 1.6 s of rows: several flushes, and the kill lands inside a chunk.
  while (appended->load(std::memory_order_acquire) < 1600) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(child, SIGKILL);
  const std::uint64_t at_kill = appended->load(std::memory_order_acquire);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  munmap(appended, sizeof(std::atomic<std::uint64_t>));

  const H5Reader rd(path);
  EXPECT_TRUE(rd.writer_was_open());
  EXPECT_FALSE(rd.has_attribute("samples"));  // the finishing attributes never came
  const auto t = rd.read_vector("time_s");
  const auto x = rd.read_vector("control/x_des_in");
  ASSERT_GE(t.size() + static_cast<std::size_t>(kRateHz), at_kill) << "more than 1 s of rows lost";
  EXPECT_LE(t.size(), at_kill);
  EXPECT_EQ(t.size() % 250, 0u) << "whole chunks only";
  for (const LogColumn& col : run_log_columns()) {
    if (col.truth) continue;
    EXPECT_EQ(rd.read(col.name).rows, t.size()) << col.name;
  }
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_EQ(t[k], static_cast<double>(k) / kRateHz) << k;
    ASSERT_EQ(x[k], static_cast<double>(k)) << k;
  }
  std::filesystem::remove(path);
}

TEST(RunLogKill, AFinishedLogReadsAsClosed) {
  const std::string path = (std::filesystem::temp_directory_path() / "stc_test_runlog_closed.h5").string();
  {
    RunLogConfig c;
    c.path = path;
    c.truth = false;
    RunLog log(c);
    Reading rd;
    TickRecord r;
    r.reading = &rd;
    log.append(r);
    Attributes fin;
    fin.add("samples", 1.0);
    log.finish(fin);
  }
  const H5Reader rd(path);
  EXPECT_FALSE(rd.writer_was_open());
  EXPECT_EQ(rd.read_vector("time_s").size(), 1u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stc::hal
