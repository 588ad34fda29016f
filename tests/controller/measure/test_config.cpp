// Bad parameters are InputErrors naming the parameter and saying what was expected.
#include <gtest/gtest.h>

#include <limits>

#include "controller/measure/le_estimator.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

using stc::testing::expect_input_error;

TEST(MeasureConfig, DefaultsAreTheRigsAndValid) {
  const MeasureConfig c;
  EXPECT_NO_THROW(validate(c));
  EXPECT_DOUBLE_EQ(c.stations.x_in[0], 2.566);
  EXPECT_NEAR(c.stations.x_in[13], 18.010, 1e-12);
  EXPECT_EQ(c.stations.back_pressure_station, 13u);
  EXPECT_EQ(SigmaParams{}.window, 250u);
  EXPECT_EQ(PsdParams{}.window, 512u);
}

TEST(MeasureConfig, BadValues) {
  expect_input_error([] {
    MeasureConfig c;
    c.stations.x_in[5] = c.stations.x_in[4];
    validate(c);
  }, "station_x_in");
  expect_input_error([] {
    MeasureConfig c;
    c.stations.used = 1u << 3;
    validate(c);
  }, "stations_used");
  expect_input_error([] {
    MeasureConfig c;
    c.screen.p_max_psia[2] = -1.0;
    validate(c);
  }, "p_max_psia");
  expect_input_error([] {
    MeasureConfig c;
    c.sample_rate_hz = 0.0;
    validate(c);
  }, "sample_rate_hz");
  expect_input_error([] {
    MeasureConfig c;
    c.edges.no_crossing_in = std::numeric_limits<double>::quiet_NaN();
    validate(c);
  }, "no_crossing_in");
  // A non-increasing position on an unused station is fine.
  MeasureConfig c;
  c.stations.used = 0b01'0101'0101'0101;
  c.stations.x_in[1] = 0.0;
  EXPECT_NO_THROW(validate(c));
}

TEST(MethodParams, BadValues) {
  const MeasureConfig c;
  expect_input_error([&] { RiseEstimator(c, RiseParams{1.0}); }, "xi");
  expect_input_error([&] { RatioEstimator(c, RatioParams{-1.0}, Tare{}); }, "pr_des");
  expect_input_error([&] {
    SigmaParams p;
    p.window = 2;
    SigmaEstimator(c, p);
  }, "sigma_window");
  expect_input_error([&] {
    SigmaParams p;
    p.upper = 4.0;
    SigmaEstimator(c, p);
  }, "sigma_upper");
  expect_input_error([&] {
    PsdParams p;
    p.window = 10;
    PsdEstimator(c, p);
  }, "psd_window");
  expect_input_error([&] {
    PsdParams p;
    p.split = 0.0;
    PsdEstimator(c, p);
  }, "psd_split");
}

}  // namespace
}  // namespace stc::control
