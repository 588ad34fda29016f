// Table G.1, the stations, and the ADC: the pieces the chain's output is built from.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "sim/transducers/adc.hpp"
#include "sim/transducers/calibration.hpp"
#include "sim/transducers/stations.hpp"

namespace stc::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Stations, PositionsAreThoseOfTheReference) {
  EXPECT_DOUBLE_EQ(kStationX_in[0], 2.566);
  EXPECT_NEAR(kStationX_in[13], 18.010, 1e-12);
  EXPECT_NEAR(kStationX_in[6], 9.694, 1e-12);  // "9.7 in" (§4.1.3)
  EXPECT_NEAR(kStationX_in[7], 10.882, 1e-12);  // "10.9 in"
  EXPECT_NEAR(kStationX_in[11], 15.634, 1e-12);  // "15.6 in"
  EXPECT_EQ(kBackPressureStation, 13u);
}

TEST(Calibration, TableG1AsPrintedAndInOrder) {
  for (std::size_t c = 0; c < kCalibratedChannels; ++c) {
    EXPECT_EQ(kTableG1[c].amplifier, static_cast<int>(c / 3 + 1)) << c;
    EXPECT_EQ(kTableG1[c].sensor, static_cast<int>(c % 3 + 1)) << c;
  }
  EXPECT_DOUBLE_EQ(kTableG1[0].slope_psia_per_volt, 4.7394);
  EXPECT_DOUBLE_EQ(kTableG1[0].intercept_psia, 0.0676);
  EXPECT_DOUBLE_EQ(kTableG1[11].intercept_psia, 2.7777);
  EXPECT_DOUBLE_EQ(kTableG1[14].slope_psia_per_volt, 5.6273);
  EXPECT_DOUBLE_EQ(kTableG1[14].intercept_psia, -1.2128);
}

TEST(Calibration, TableG1FitsTheRawDataOfTableG2) {
  // A typo in the table would show against the raw data it was fitted to: Table G.2's voltages at 2 … 20 psia
  // (amplifier 1 sensor 1 printed with 8 values, 2 … 16 psia). Tolerance 0.06 psia: the worst residual of the
  // published fits (the lines were fitted to these points; 3-digit voltages × slope ≤ 6.3 add ≤ 0.003).
  const double volts[15][10] = {
      {0.410, 0.829, 1.251, 1.673, 2.095, 2.518, 2.941, 3.360, kNaN, kNaN},
      {0.651, 1.056, 1.465, 1.875, 2.284, 2.694, 3.103, 3.510, 3.910, 4.320},
      {0.011, 0.354, 0.698, 1.043, 1.389, 1.734, 2.079, 2.425, 2.770, 3.116},
      {0.173, 0.630, 1.089, 1.549, 2.010, 2.471, 2.931, 3.390, 3.850, 4.310},
      {0.449, 0.766, 1.086, 1.406, 1.727, 2.048, 2.369, 2.690, 3.011, 3.330},
      {0.516, 0.905, 1.296, 1.688, 2.080, 2.472, 2.863, 3.250, 3.640, 4.030},
      {0.673, 1.238, 1.807, 2.377, 2.947, 3.510, 4.080, 4.660, 5.230, 5.800},
      {0.616, 1.141, 1.670, 2.199, 2.728, 3.250, 3.780, 4.310, 4.840, 5.370},
      {0.285, 0.795, 1.309, 1.823, 2.339, 2.853, 3.360, 3.880, 4.390, 4.910},
      {0.417, 0.884, 1.353, 1.818, 2.286, 2.754, 3.221, 3.690, 4.150, 4.620},
      {0.506, 1.071, 1.636, 2.201, 2.764, 3.320, 3.890, 4.450, 5.010, 5.580},
      {-0.126, 0.195, 0.512, 0.825, 1.142, 1.459, 1.775, 2.091, 2.407, 2.723},
      {0.257, 0.687, 1.117, 1.543, 1.974, 2.405, 2.836, 3.260, 3.690, 4.120},
      {0.012, 0.393, 0.773, 1.155, 1.535, 1.916, 2.296, 2.676, 3.056, 3.430},
      {0.570, 0.926, 1.282, 1.637, 1.993, 2.349, 2.705, 3.061, 3.410, 3.770},
  };
  for (std::size_t c = 0; c < 15; ++c)
    for (int j = 0; j < 10; ++j) {
      if (std::isnan(volts[c][j])) continue;
      const double p = 2.0 * (j + 1);
      EXPECT_NEAR(psia_from_volts(kTableG1[c], volts[c][j]), p, 0.06) << "channel " << c << " at " << p;
    }
}

TEST(Calibration, InverseIsExact) {
  for (const auto& c : kTableG1)
    for (double p : {0.5, 4.25, 13.28, 24.5}) EXPECT_NEAR(psia_from_volts(c, volts_from_psia(c, p)), p, 1e-13);
}

TEST(Adc, StepIsTwentyVoltsOver65536AndRoundsToNearest) {
  const Adc adc{AdcParams{}};
  const double lsb = 20.0 / 65536.0;
  EXPECT_DOUBLE_EQ(adc.lsb_volts(), lsb);
  EXPECT_EQ(adc.min_counts(), -32768);
  EXPECT_EQ(adc.max_counts(), 32767);
  EXPECT_EQ(adc.counts(0.0), 0);
  EXPECT_EQ(adc.counts(0.49 * lsb), 0);
  EXPECT_EQ(adc.counts(0.51 * lsb), 1);
  EXPECT_EQ(adc.counts(-0.51 * lsb), -1);
  EXPECT_EQ(adc.counts(1000.0 * lsb), 1000);
  EXPECT_DOUBLE_EQ(adc.volts(1000), 1000.0 * lsb);
  // Inside the range the quantisation error is at most half a step; the codes are consecutive.
  for (double v = -9.99; v < 9.99; v += 0.0137) {
    EXPECT_LE(std::fabs(adc.volts(adc.counts(v)) - v), 0.5 * lsb * (1.0 + 1e-9)) << v;
    EXPECT_EQ(adc.counts(v + lsb) - adc.counts(v), 1) << v;
  }
}

TEST(Adc, ClipsAtTheEndCodes) {
  const Adc adc{AdcParams{}};
  EXPECT_EQ(adc.counts(10.0), 32767);
  EXPECT_EQ(adc.counts(1e9), 32767);
  EXPECT_EQ(adc.counts(-10.0), -32768);
  EXPECT_EQ(adc.counts(-1e9), -32768);
  EXPECT_DOUBLE_EQ(adc.volts(32767), 10.0 - 20.0 / 65536.0);
  EXPECT_DOUBLE_EQ(adc.volts(-32768), -10.0);
  EXPECT_EQ(adc.counts(HUGE_VAL), 32767);
  EXPECT_EQ(adc.counts(std::nan("")), Adc::kNoCounts);
  EXPECT_TRUE(std::isnan(adc.volts(Adc::kNoCounts)));
}

TEST(Adc, OtherRanges) {
  const Adc unipolar{AdcParams{12, 0.0, 5.0}};  // a 12-bit 0–5 V board
  EXPECT_DOUBLE_EQ(unipolar.lsb_volts(), 5.0 / 4096.0);
  EXPECT_EQ(unipolar.counts(2.5), 0);
  EXPECT_EQ(unipolar.counts(0.0), -2048);
  EXPECT_DOUBLE_EQ(unipolar.volts(unipolar.counts(4.0)), 2.5 + unipolar.counts(4.0) * 5.0 / 4096.0);
}

TEST(Adc, BadParametersAreInputErrors) {
  auto param_of = [](AdcParams p) -> std::string {
    try {
      Adc adc(p);
    } catch (const InputError& e) {
      return e.param();
    }
    return "";
  };
  EXPECT_EQ(param_of(AdcParams{1, -10, 10}), "bits");
  EXPECT_EQ(param_of(AdcParams{32, -10, 10}), "bits");
  EXPECT_EQ(param_of(AdcParams{16, 10, -10}), "v_max_volts");
  EXPECT_EQ(param_of(AdcParams{16, -10, kNaN}), "v_max_volts");
}

}  // namespace
}  // namespace stc::sim
