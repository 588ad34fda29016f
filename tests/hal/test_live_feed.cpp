// The live view's loop side: SpscRing (core/spsc_ring.hpp) keeps order, refuses a push when full and loses nothing
// between two threads; LiveFeed (hal/live_feed.hpp) turns a row into a LiveSample and counts what a full ring drops.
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

TEST(LiveFeed, ARowBecomesASampleAndAFullRingCountsItsDrops) {
  LiveFeed feed(1000.0);
  Reading reading;
  reading.sample.phi_meas_deg = 17.25;
  for (std::size_t i = 0; i < reading.sample.p_psia.size(); ++i) reading.sample.p_psia[i] = 4.0 + static_cast<double>(i);
  Truth truth;
  truth.x_le_in = 11.5;
  truth.unstarted = true;
  TickRecord r;
  r.reading = &reading;
  r.truth = &truth;
  r.command.phi_cmd_deg = 17.5;
  r.command.flags = control::kCmdClipped;
  r.estimates.x_meas_in = 11.0;
  r.x_des_in = 12.0;
  r.loop_flags = kLoopOverrun;
  for (std::uint64_t k = 0; k < LiveFeed::kCapacity + 10; ++k) {
    r.k = k;
    feed.append(r);
  }
  EXPECT_EQ(feed.dropped(), 10u);
  LiveSample s;
  ASSERT_TRUE(feed.pop(s));
  EXPECT_EQ(s.k, 0u);
  ASSERT_TRUE(feed.pop(s));
  EXPECT_EQ(s.k, 1u);
  EXPECT_DOUBLE_EQ(s.t_s, 1e-3);
  EXPECT_EQ(s.x_meas_in, 11.0);
  EXPECT_EQ(s.x_des_in, 12.0);
  EXPECT_EQ(s.x_truth_in, 11.5);
  EXPECT_TRUE(s.unstarted);
  EXPECT_EQ(s.phi_cmd_deg, 17.5);
  EXPECT_EQ(s.phi_meas_deg, 17.25);
  EXPECT_EQ(s.p_psia[13], 17.0f);
  EXPECT_EQ(s.cmd_flags, control::kCmdClipped);
  EXPECT_EQ(s.loop_flags, kLoopOverrun);
  TickRecord bare;  // a backend without truth
  bare.reading = &reading;
  LiveFeed f2(1000.0);
  f2.append(bare);
  ASSERT_TRUE(f2.pop(s));
  EXPECT_TRUE(std::isnan(s.x_truth_in));
  EXPECT_FALSE(s.unstarted);
}

}  // namespace
}  // namespace stc::hal
