// ControlStack::step allocates nothing (it runs on the loop's real-time path), in every variant, with sets of N
// and through an unstart; the scheduled variants with P0 sweeping across their schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controller/stack/control_stack.hpp"
#include "tests/common/counting_new.hpp"
#include "tests/controller/stack/surrogate.hpp"

namespace stc::control {
namespace {

TEST(ControlStackRealTime, StepDoesNotAllocate) {
  for (StackVariant v : {StackVariant::rig, StackVariant::literal, StackVariant::lqr, StackVariant::lqg}) {
    Tare tare;
    tare.p_psia.fill(4.0);
    StackConfig c;
    c.variant = v;
    SchedulePoint lo, hi;  // Eq 5.19's map is monotone on [16, 20] deg
    lo.p0_psia = 15.0;
    hi.p0_psia = 23.0;
    for (SchedulePoint* p : {&lo, &hi}) {
      p->forward = c.forward;
      p->phi_min_deg = 16.0;
      p->phi_max_deg = 20.0;
      p->le_x_in = {4.0, 16.0};
      p->le_tau_s = {0.06, 0.055};
    }
    c.feedback.schedule = {lo, hi};
    c.samples_per_set = 20;
    ControlStack stack(c, &tare);
    stack.engage(17.0);
    std::vector<Sample> samples;
    for (int k = 0; k < 3000; ++k) {
      Sample s = test::RampProfile{8.0 + 4.0 * std::sin(0.002 * k)}.sample();
      s.phi_meas_deg = 17.0;
      s.p0_psia = 19.0 + 5.0 * std::sin(0.003 * k);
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
