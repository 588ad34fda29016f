// score_run: the metrics of one run over stated samples, on hand-made signals whose answers follow by hand. The tare
// before the loop closes is not scored, the three e_RMS use the same samples, and a step at the window's first
// sample counts while one before it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hal/run_metrics.hpp"

namespace stc::hal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RunScore, TheTareIsNotScoredAndTheThreeErrorsShareTheirSamples) {
  // Samples 0-3: the tare (no train: the truth reads the duct's end, no estimate); the loop closes at sample 4.
  const std::vector<double> x_des(10, 5.0);
  const std::vector<double> x_true = {24, 24, 24, 24, 6, 4, 6, 4, 6, 4};
  const std::vector<double> x_meas = {kNaN, kNaN, kNaN, kNaN, 5.5, 4.5, 5.5, kNaN, 5.5, 4.5};
  const std::vector<double> unstarted = {0, 1, 0, 0, 0, 0, 0, 0, 1, 1};
  const std::vector<double> phi = {0, 0, 0, 0, 10, 12, 14, 16, 17, 17.5};
  const RunScore m = score_run({x_des, x_meas, x_true, unstarted, phi}, 4, 1e-3);
  EXPECT_EQ(m.from_k, 4u);
  // Scored: samples 4, 5, 6, 8, 9 (sample 7 has no estimate, so neither error counts it).
  EXPECT_EQ(m.samples_scored, 5u);
  EXPECT_EQ(m.samples_without_estimate, 1u);
  EXPECT_DOUBLE_EQ(m.e_rms_truth_vs_des_in, 1.0);   // errors +1 −1 +1 +1 −1
  EXPECT_DOUBLE_EQ(m.e_rms_meas_vs_des_in, 0.5);    // ±0.5 each
  EXPECT_DOUBLE_EQ(m.e_rms_meas_vs_truth_in, 0.5);  // ∓0.5 each
  EXPECT_EQ(m.unstarts, 2u);                        // the whole run: the tare's one and the late one
  EXPECT_DOUBLE_EQ(m.phi_cmd_final_deg, 17.5);      // the controller's last command, not a safe 0
  EXPECT_DOUBLE_EQ(m.x_le_final_in, 4.0);
  EXPECT_TRUE(m.steps.empty());
  EXPECT_TRUE(std::isnan(m.overshoot_max_pct));
}

TEST(RunScore, WithoutAnEstimateTheTruthAloneIsScored) {
  const std::vector<double> x_des = {kNaN, 5, 5, 5};
  const std::vector<double> x_true = {24, 7, 3, 5};
  const std::vector<double> none(4, kNaN), zeros(4, 0.0);
  const RunScore m = score_run({x_des, none, x_true, zeros, zeros}, 0, 1e-3);
  EXPECT_EQ(m.samples_scored, 3u);  // x_Des undefined at sample 0
  EXPECT_EQ(m.samples_without_estimate, 0u);
  EXPECT_DOUBLE_EQ(m.e_rms_truth_vs_des_in, std::sqrt(8.0 / 3.0));  // errors 2, −2, 0
  EXPECT_TRUE(std::isnan(m.e_rms_meas_vs_des_in));
}

TEST(RunScore, StepsAreThoseOfTheWindowIncludingOneAtItsFirstSample) {
  // x_Des steps at sample 2 (before the window) and at sample 6 (its first sample).
  std::vector<double> x_des(40, 4.0), x(40, 4.0);
  for (std::size_t k = 2; k < 6; ++k) x_des[k] = x[k] = 8.0;
  for (std::size_t k = 6; k < 40; ++k) x_des[k] = 12.0;
  for (std::size_t k = 6; k < 40; ++k) x[k] = k < 8 ? 13.0 : 12.0;  // 1 in past the 4 in step: 25 %
  const std::vector<double> none(40, kNaN), zeros(40, 0.0);
  const RunScore m = score_run({x_des, none, x, zeros, zeros}, 6, 1e-3);
  ASSERT_EQ(m.steps.size(), 1u);
  EXPECT_EQ(m.steps[0].index, 6u);
  EXPECT_DOUBLE_EQ(m.steps[0].from_in, 8.0);
  EXPECT_DOUBLE_EQ(m.overshoot_max_pct, 25.0);
}

}  // namespace
}  // namespace stc::hal
