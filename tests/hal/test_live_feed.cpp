// The live view's loop side: SpscRing (core/spsc_ring.hpp) keeps order, refuses a push when full and loses nothing
// between two threads; LiveFeed (hal/live_feed.hpp) bins the rows to 20 ms frames with their flags kept, flushes
// the open bin, and counts what a full ring drops.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <thread>

#include "core/spsc_ring.hpp"
#include "hal/live_feed.hpp"

namespace stc::hal {
namespace {

TEST(SpscRing, KeepsOrderAndRefusesWhenFull) {
  SpscRing<int, 4> r;
  int v = 0;
  EXPECT_FALSE(r.pop(v));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(r.push(i));
  EXPECT_FALSE(r.push(99));  // full: refused, not overwritten
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(r.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(r.pop(v));
  EXPECT_TRUE(r.push(5));  // the indices wrap
  ASSERT_TRUE(r.pop(v));
  EXPECT_EQ(v, 5);
}

TEST(SpscRing, TwoThreadsLoseNothingAndKeepOrder) {
  SpscRing<std::uint64_t, 64> r;
  constexpr std::uint64_t kN = 200000;
  std::thread producer([&r] {
    for (std::uint64_t i = 0; i < kN;)
      if (r.push(i)) ++i;
  });
  std::uint64_t next = 0, v = 0;
  bool ordered = true;
  while (next < kN)
    if (r.pop(v)) ordered = ordered && v == next++;
  producer.join();
  EXPECT_TRUE(ordered);
  EXPECT_EQ(next, kN);
}

/// A row of a set of one at tick k, with the command k.
struct Rows {
  Reading reading;
  Truth truth;
  TickRecord r;
  Rows() {
    reading.sample.phi_meas_deg = 17.25;
    for (std::size_t i = 0; i < reading.sample.p_psia.size(); ++i) reading.sample.p_psia[i] = 4.0 + static_cast<double>(i);
    truth.x_le_in = 11.5;
    r.reading = &reading;
    r.truth = &truth;
    r.estimates.x_meas_in = 11.0;
    r.x_des_in = 12.0;
  }
  const TickRecord& at(std::uint64_t k) {
    r.k = k;
    r.command.phi_cmd_deg = static_cast<double>(k);
    r.command.flags = k == 5 ? control::kCmdClipped : 0u;
    r.loop_flags = kLoopSetStart | (k == 23 ? kLoopOverrun : 0u);
    truth.unstarted = k == 30;
    return r;
  }
};

TEST(LiveFeed, OneSamplePer20msBinWithTheBinsFlagsAndThePartialBinOnFlush) {
  LiveFeed feed(1000.0);
  Rows rows;
  for (std::uint64_t k = 0; k < 45; ++k) feed.append(rows.at(k));
  LiveSample s;
  ASSERT_TRUE(feed.pop(s));  // ticks 0-19
  EXPECT_EQ(s.k, 19u);
  EXPECT_DOUBLE_EQ(s.t_s, 0.019);
  EXPECT_EQ(s.phi_cmd_deg, 19.0);  // the bin's last row
  EXPECT_EQ(s.cmd_flags, control::kCmdClipped);  // tick 5's, kept
  EXPECT_EQ(s.loop_flags, kLoopSetStart);
  EXPECT_EQ(s.overruns, 0u);
  EXPECT_FALSE(s.unstarted);
  EXPECT_EQ(s.x_meas_in, 11.0);
  EXPECT_EQ(s.x_des_in, 12.0);
  EXPECT_EQ(s.x_truth_in, 11.5);
  EXPECT_EQ(s.phi_meas_deg, 17.25);
  EXPECT_EQ(s.p_psia[13], 17.0f);
  ASSERT_TRUE(feed.pop(s));  // ticks 20-39
  EXPECT_EQ(s.k, 39u);
  EXPECT_EQ(s.loop_flags, kLoopSetStart | kLoopOverrun);
  EXPECT_EQ(s.overruns, 1u);
  EXPECT_TRUE(s.unstarted);  // tick 30's
  EXPECT_EQ(s.cmd_flags, 0u);
  EXPECT_FALSE(feed.pop(s));  // ticks 40-44 are an open bin
  feed.flush();
  ASSERT_TRUE(feed.pop(s));
  EXPECT_EQ(s.k, 44u);
  EXPECT_EQ(s.phi_cmd_deg, 44.0);
  feed.flush();  // nothing open: nothing more
  EXPECT_FALSE(feed.pop(s));
}

TEST(LiveFeed, AFullRingDropsAndCountsTheNewestBins) {
  LiveFeed feed(1000.0);
  Rows rows;
  const std::uint64_t bins = LiveFeed::kCapacity + 3;
  for (std::uint64_t k = 0; k < 20 * bins; ++k) feed.append(rows.at(k));
  EXPECT_EQ(feed.dropped(), 3u);
  LiveSample s;
  ASSERT_TRUE(feed.pop(s));
  EXPECT_EQ(s.k, 19u);  // the oldest kept
}

TEST(LiveFeed, ARowWithoutTruthHasNoTruth) {
  LiveFeed feed(10000.0);  // 200 rows per bin
  Rows rows;
  TickRecord bare = rows.at(199);
  bare.truth = nullptr;
  feed.append(bare);
  LiveSample s;
  ASSERT_TRUE(feed.pop(s));
  EXPECT_TRUE(std::isnan(s.x_truth_in));
  EXPECT_FALSE(s.unstarted);
  EXPECT_DOUBLE_EQ(s.t_s, 0.0199);
}

}  // namespace
}  // namespace stc::hal
