// update() allocates nothing (it runs on the loop's real-time path): every method (the template one too), 2000 samples with noise, a
// failed station and a NaN, counted by a replaced global operator new that counts only while a test switches
// counting on.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <vector>

#include "controller/measure/le_estimator.hpp"
#include "template_fixture.hpp"
#include "tests/common/counting_new.hpp"
#include "synthetic.hpp"

namespace stc::control {
namespace {

TEST(MeasureRealTime, UpdateDoesNotAllocate) {
  Tare tare;
  tare.p_psia.fill(4.0);
  std::vector<std::unique_ptr<LeEstimator>> all;
  for (const auto& n : estimator_names()) all.push_back(make_estimator(n, MeasureConfig{}, &tare));
  MeasureConfig with_template;
  with_template.le_template = std::make_shared<const LeTemplate>(test::synthetic_template());
  all.push_back(make_estimator("template", with_template, &tare));
  test::Lcg rng{1};
  std::vector<Sample> samples;
  for (int k = 0; k < 2000; ++k) {
    Sample s = test::RampProfile{9.0 + 2.0 * std::sin(0.003 * k)}.sample();
    for (double& p : s.p_psia) p += 0.05 * rng.next();
    if (k % 97 == 0) s.p_psia[3] = std::numeric_limits<double>::quiet_NaN();
    samples.push_back(s);
  }
  double sink = 0;
  long allocations = -1;
  {
    const stc::testing::CountAllocations counter;
    for (const auto& s : samples)
      for (auto& e : all) sink += e->update(s);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace stc::control
