// ControlStack::step allocates nothing (it runs on the loop's real-time path), in every variant, with sets of N
// and through an unstart; the scheduled variants with P0 sweeping across their schedule. StackController's step
// allocates nothing either, through its tare phase, the engagement tick at start_s and after, in every variant
// and with each family of LE methods; engaging the stack built at construction gives the commands a stack built
// at start_s on the same tare gives; a design that fails is an InputError at construction.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controller/stack/control_stack.hpp"
#include "controller/stack/stack_controller.hpp"
#include "core/error.hpp"
#include "tests/common/counting_new.hpp"
#include "tests/controller/stack/surrogate.hpp"

namespace stc::control {
namespace {

/// A stack configuration of `variant` whose scheduled variants have two P0 points on Eq 5.19's monotone branch.
StackConfig config_of(StackVariant v) {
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
  return c;
}

/// Sample k of a run: the LE wandering about 8 in, a live transducer noise, P0 sweeping the schedule, and an
/// unstart's station-1 rise from `unstart_from` on.
Sample sample_at(int k, int unstart_from) {
  Sample s = test::RampProfile{8.0 + 4.0 * std::sin(0.002 * k)}.sample();
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] += 1e-3 * ((k * 7 + static_cast<int>(i) * 3) % 5);
  s.phi_meas_deg = 17.0;
  s.p0_psia = 19.0 + 5.0 * std::sin(0.003 * k);
  s.t_s = 1e-3 * k;
  if (k >= unstart_from) s.p_psia[0] = 7.0;
  return s;
}

constexpr StackVariant kVariants[] = {StackVariant::rig, StackVariant::literal, StackVariant::lqr, StackVariant::lqg};

TEST(ControlStackRealTime, StepDoesNotAllocate) {
  for (StackVariant v : kVariants) {
    Tare tare;
    tare.p_psia.fill(4.0);
    StackConfig c = config_of(v);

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

TEST(StackControllerRealTime, EngagementAllocatesNothingInAnyVariant) {
  // The tare phase ends at 0.3 s, the stack engages at 0.5 s (tick 500) and runs 1.5 s more, through an unstart;
  // the whole run is counted, the engagement tick included. One method of each family: the ratio (which takes
  // the tare at engagement), the rise, the windowed sigma and PSD (their rings and FFT plans made at
  // construction) and a polynomial.
  OpenLoopConfig prog;
  prog.program = {{0.0, 0.0}, {0.35, 17.0}};
  for (StackVariant v : kVariants)
    for (const char* method : {"ratio_150", "rise_50", "sigma", "psd_50", "p_sum"}) {
      StackConfig c = config_of(v);
      c.estimator = method;
      c.samples_per_set = 20;
      StackController ctl(prog, c, 0.5, 0.3);
      std::vector<Sample> samples;
      for (int k = 0; k < 2000; ++k) samples.push_back(sample_at(k, 1700));
      double sink = 0;
      long allocations = -1;
      {
        const stc::testing::CountAllocations counter;
        for (const auto& s : samples) sink += ctl.step(s, 10.0).phi_cmd_deg;
        allocations = counter.count();
      }
      EXPECT_EQ(allocations, 0) << variant_name(v) << " " << method;
      EXPECT_TRUE(std::isfinite(sink)) << variant_name(v) << " " << method;
      EXPECT_NE(ctl.estimates().stack_flags & kStackUnstart, 0u) << variant_name(v) << " " << method;
    }
}

TEST(StackControllerRealTime, TheStackBuiltAtConstructionActsAsOneBuiltAtStart) {
  // Reference: the tare averaged independently over the tare window (ticks 150-299: the last half of a 0.3 s
  // tare), a ControlStack built then on it and engaged at the program's command at tick 499. The controller's
  // commands from tick 500 on must be the same bits, on a second run after reset() too (the first one's unstart
  // latch cleared).
  OpenLoopConfig prog;
  prog.program = {{0.0, 0.0}, {0.35, 17.0}};
  for (StackVariant v : kVariants) {
    StackConfig c = config_of(v);
    c.estimator = "ratio_150";
    c.unstart.debounce = 50;
    std::vector<Sample> samples;
    for (int k = 0; k < 1500; ++k) samples.push_back(sample_at(k, 1300));
    TareEstimator te(c.measure.screen);
    for (int k = 150; k < 300; ++k) te.add(samples[static_cast<std::size_t>(k)]);
    const Tare tare = te.result();
    ControlStack ref(c, &tare);
    ref.engage(17.0);
    std::vector<double> want;
    for (int k = 500; k < 1500; ++k) want.push_back(ref.step(samples[static_cast<std::size_t>(k)], 10.0).phi_cmd_deg);
    StackController ctl(prog, c, 0.5, 0.3);
    for (int run = 0; run < 2; ++run) {
      ctl.reset();
      std::vector<double> got;
      for (int k = 0; k < 1500; ++k) {
        const double cmd = ctl.step(samples[static_cast<std::size_t>(k)], 10.0).phi_cmd_deg;
        if (k >= 500) got.push_back(cmd);
      }
      EXPECT_EQ(got, want) << variant_name(v) << " run " << run;
    }
    EXPECT_EQ(want.back(), c.safe_deg) << variant_name(v);  // the unstart latched in the reference too
  }
}

TEST(StackControllerRealTime, ADesignThatFailsIsRefusedAtConstruction) {
  OpenLoopConfig prog;
  prog.program = {{0.0, 17.0}};
  StackConfig c = config_of(StackVariant::lqg);
  c.feedback.schedule[1].phi_min_deg = 5.0;  // Eq 5.19 turns on [5, 20]: no inverse on the branch
  try {
    StackController ctl(prog, c, 0.5, 0.3);
    FAIL() << "a non-monotone schedule map was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("static_map"), std::string::npos) << e.what();
  }
  StackConfig r = config_of(StackVariant::rig);
  r.estimator = "ratio_150";
  EXPECT_THROW(StackController(prog, r, 0.5, 0.0), InputError);  // a ratio method without a tare phase
}

}  // namespace
}  // namespace stc::control
