// The static models (Eq 4.16–4.17), the tare average and the station screen.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller/measure/le_estimator.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace stc::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PressureSum, Eq416) {
  auto est = make_estimator("p_sum", MeasureConfig{}, nullptr);
  Sample s;
  s.p_psia.fill(100.0 / 14.0);
  // S = 100: 104.08 − 196 + 139 − 34.7 = 12.38.
  EXPECT_NEAR(est->update(s), 12.38, 1e-9);
  s.p_psia.fill(10.0);  // S = 140: 104.08 − 274.4 + 272.44 − 95.2168 = 6.9032
  EXPECT_NEAR(est->update(s), 6.9032, 1e-9);
  EXPECT_EQ(est->flags(), kLeOk);
}

TEST(BackPressure, Eq417OnStation14Only) {
  auto est = make_estimator("p_bp", MeasureConfig{}, nullptr);
  Sample s;
  s.p_psia.fill(kNaN);  // the others do not matter
  s.p_psia[13] = 11.0;  // −218.53 + 496.54 − 261.36 = 16.65
  EXPECT_NEAR(est->update(s), 16.65, 1e-9);
  EXPECT_EQ(est->excluded(), 0u);
  s.p_psia[13] = 12.0;  // −218.53 + 541.68 − 311.04 = 12.11
  EXPECT_NEAR(est->update(s), 12.11, 1e-9);
}

TEST(PressureSum, ARigsOwnCorrelationReplacesEq416) {
  MeasureConfig c;
  c.p_sum = polynomial_params({2.0, 0.05});  // x = 2 + 0.05 S
  c.p_bp = polynomial_params({1.0, 0.0, 0.1});  // x = 1 + 0.1 P_BP^2
  Sample s;
  s.p_psia.fill(10.0);  // S = 140
  EXPECT_NEAR(make_estimator("p_sum", c, nullptr)->update(s), 9.0, 1e-12);
  EXPECT_NEAR(make_estimator("p_bp", c, nullptr)->update(s), 11.0, 1e-12);
}

TEST(PressureSum, CorrelationsOfNoneOrMoreThanFourCoefficientsAreRefused) {
  EXPECT_THROW(polynomial_params({}), InputError);
  EXPECT_THROW(polynomial_params({1, 2, 3, 4, 5}), InputError);
  EXPECT_THROW(polynomial_params({1, std::numeric_limits<double>::infinity()}), InputError);
  const PolynomialParams p = polynomial_params({1, 2, 3, 4});
  EXPECT_EQ(p.degree, 3u);
  EXPECT_EQ(p.c[3], 4.0);
}

TEST(PressureSum, AFailedStationKeepsItsLastGoodReading) {
  auto est = make_estimator("p_sum", MeasureConfig{}, nullptr);
  Sample s;
  s.p_psia.fill(10.0);
  est->update(s);
  s.p_psia[4] = kNaN;
  EXPECT_NEAR(est->update(s), 6.9032, 1e-9);  // S still 140
  EXPECT_EQ(est->flags(), kLeStationExcluded);
  EXPECT_EQ(est->excluded(), 1u << 4);
  // A station that never read well: no sum, the output is held (0 before any estimate).
  auto fresh = make_estimator("p_sum", MeasureConfig{}, nullptr);
  EXPECT_EQ(fresh->update(s), 0.0);
  EXPECT_TRUE(fresh->flags() & kLeTooFewStations);
}

TEST(StationScreen, MissingOutOfRangeAndStuck) {
  ScreenConfig c;
  c.stuck_samples = 3;
  c.p_max_psia[1] = 50.0;
  StationScreen scr(c);
  std::array<double, kStations> p{};
  for (std::size_t i = 0; i < kStations; ++i) p[i] = 5.0 + static_cast<double>(i);
  p[0] = kNaN;
  p[1] = 50.0;  // not below p_max: railed
  p[2] = 0.0;   // not above p_min
  EXPECT_EQ(scr.update(p), 0b111);
  EXPECT_EQ(scr.fault(0), StationFault::missing);
  EXPECT_EQ(scr.fault(1), StationFault::out_of_range);
  EXPECT_EQ(scr.fault(2), StationFault::out_of_range);
  EXPECT_EQ(scr.fault(3), StationFault::none);
  p[0] = 5.0;
  p[1] = 49.0;
  p[2] = 1.0;
  EXPECT_EQ(scr.update(p), 0u);  // every other value repeats now for the 2nd time
  EXPECT_EQ(scr.update(p), static_cast<StationMask>(kAllStations & ~0b111u));  // 3rd: stuck
  EXPECT_EQ(scr.fault(5), StationFault::stuck);
  p[5] += 1e-12;  // any change frees it
  EXPECT_FALSE(has_station(scr.update(p), 5));
}

TEST(Tare, AveragesTheGoodReadingsOnly) {
  ScreenConfig c;
  c.stuck_samples = 0;
  TareEstimator tare(c);
  Sample s;
  for (int k = 0; k < 10; ++k) {
    for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = 4.0 + 0.1 * static_cast<double>(k);  // mean 4.45
    if (k < 3) s.p_psia[2] = kNaN;       // station 3: 7 of 10 good
    if (k < 6) s.p_psia[5] = 200.0;      // station 6: 4 of 10 good (< half)
    tare.add(s);
  }
  const Tare t = tare.result();
  EXPECT_NEAR(t.p_psia[0], 4.45, 1e-12);
  EXPECT_NEAR(t.p_psia[2], (4.3 + 4.4 + 4.5 + 4.6 + 4.7 + 4.8 + 4.9) / 7.0, 1e-12);
  EXPECT_EQ(t.samples[2], 7u);
  EXPECT_TRUE(std::isnan(t.p_psia[5]));
  EXPECT_EQ(t.samples[5], 4u);
  EXPECT_FALSE(std::isnan(tare.result(0.4).p_psia[5]));
}

TEST(Factory, NamesDefaultsAndErrors) {
  const auto& names = estimator_names();
  EXPECT_EQ(names.size(), 12u);
  Tare t;
  t.p_psia.fill(4.0);
  for (const auto& n : names) {
    auto e = make_estimator(n, MeasureConfig{}, &t);
    EXPECT_EQ(e->name(), n);
  }
  EXPECT_THROW(make_estimator("ratio_150", MeasureConfig{}, nullptr), stc::InputError);
  try {
    make_estimator("rise_60", MeasureConfig{}, nullptr);
    ADD_FAILURE();
  } catch (const stc::InputError& e) {
    EXPECT_EQ(e.param(), "method");
    EXPECT_NE(std::string(e.what()).find("rise_50"), std::string::npos);
  }
}

}  // namespace
}  // namespace stc::control
