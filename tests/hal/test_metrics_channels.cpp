// Run metrics on hand-made signals, and the channel map against Table G.1 computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/channel_map.hpp"
#include "hal/run_metrics.hpp"

namespace stc::hal {
namespace {

TEST(RunMetrics, ERmsSkipsNonFinite) {
  const std::vector<double> a = {1, 2, 3, NAN, 5}, b = {1, 0, 6, 1, 5};
  EXPECT_DOUBLE_EQ(e_rms(a, b), std::sqrt((0.0 + 4 + 9 + 0) / 4.0));
  EXPECT_TRUE(std::isnan(e_rms({NAN}, {1.0})));
}

TEST(RunMetrics, StepOvershootAndSettling) {
  // x_des 5 → 15 at sample 100; the response: ramps 5 → 17 over 20 samples (peak 2 in past 15: 20 %), holds
  // 17 until sample 150, then 15 from there on. The band is 10 % of 10 in = 1 in; the 10-sample mean enters
  // it for good at the sample where it averages ≤ 16: samples 150..159 mixing 17 and 15 — mean of window
  // ending at i (i in 150..159) is 15 + 2·(159 − i)/10 ≤ 16 when i ≥ 154, so settling = (154 − 100) ms.
  std::vector<double> xd(300, 5.0), x(300, 5.0);
  for (std::size_t i = 100; i < 300; ++i) xd[i] = 15.0;
  for (std::size_t i = 100; i < 120; ++i) x[i] = 5.0 + 12.0 * static_cast<double>(i - 99) / 20.0;
  for (std::size_t i = 120; i < 150; ++i) x[i] = 17.0;
  for (std::size_t i = 150; i < 300; ++i) x[i] = 15.0;
  const auto s = step_responses(xd, x, 1e-3);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].index, 100u);
  EXPECT_EQ(s[0].from_in, 5.0);
  EXPECT_EQ(s[0].to_in, 15.0);
  EXPECT_DOUBLE_EQ(s[0].overshoot, 0.2);
  EXPECT_NEAR(s[0].settling_s, 0.054, 1e-12);
}

TEST(RunMetrics, DownStepAndNoSettling) {
  std::vector<double> xd(100, 15.0), x(100, 15.0);
  for (std::size_t i = 50; i < 100; ++i) {
    xd[i] = 10.0;
    x[i] = i < 60 ? 9.0 : 13.0;  // undershoots 1 in (20 %), then sits 3 in off
  }
  const auto s = step_responses(xd, x, 1e-3);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].overshoot, 0.2);
  EXPECT_TRUE(std::isnan(s[0].settling_s));
}

TEST(RunMetrics, RisingEdges) { EXPECT_EQ(rising_edges({0, 1, 1, 0, 0, 1, 0, 1}), 3u); }

TEST(ChannelMap, TableG1AndTheConditioners) {
  const ChannelMap m;
  std::array<double, kChannels> v{};
  v.fill(1.0);
  v[channel::kT0] = 0.6;
  v[channel::kPhi] = 5.0;
  control::Sample s;
  m.to_sample(0.25, v, s);
  EXPECT_EQ(s.t_s, 0.25);
  EXPECT_DOUBLE_EQ(s.p_psia[0], 4.7394 + 0.0676);     // Table G.1 row 1
  EXPECT_DOUBLE_EQ(s.p_psia[13], 5.2613 + 1.9285);    // row 14: P_BP (amplifier 5, sensor 2)
  EXPECT_DOUBLE_EQ(s.p0_psia, 5.6273 - 1.2128);       // row 15
  EXPECT_DOUBLE_EQ(s.t0_R, 459.67 + 100.0 * 0.6);     // 0 °F at 0 V, 100 °R/V
  EXPECT_DOUBLE_EQ(s.phi_meas_deg, 15.0);             // 3 deg/V
  v[2] = NAN;
  m.to_sample(0.0, v, s);
  EXPECT_TRUE(std::isnan(s.p_psia[2]));
}

}  // namespace
}  // namespace stc::hal
