// ControlStack::step allocates nothing (issue 8), in both variants, with sets of N and through an unstart.
#include <gtest/gtest.h>

#include <vector>

#include "controller/stack/control_stack.hpp"
#include "tests/common/counting_new.hpp"
#include "tests/controller/stack/surrogate.hpp"

namespace stc::control {
namespace {

TEST(ControlStackRealTime, StepDoesNotAllocate) {
  for (StackVariant v : {StackVariant::rig, StackVariant::literal}) {
    Tare tare;
    tare.p_psia.fill(4.0);
    StackConfig c;
    c.variant = v;
    c.samples_per_set = 20;
    ControlStack stack(c, &tare);
    stack.engage(17.0);
    std::vector<Sample> samples;
    for (int k = 0; k < 3000; ++k) {
      Sample s = test::RampProfile{8.0 + 4.0 * std::sin(0.002 * k)}.sample();
      s.phi_meas_deg = 17.0;
      if (k > 2500) s.p_psia[0] = 7.0;  // an unstart at the end
      samples.push_back(s);
    }
    double sink = 0;
    long allocations = -1;
    {
      const stc::testing::CountAllocations counter;
      for (const auto& s : samples) sink += stack.step(s, 10.0).phi_cmd_deg;
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0);
    EXPECT_TRUE(std::isfinite(sink));
  }
}

}  // namespace
}  // namespace stc::control
