// The controller seam: the open-loop program by tick (no floating-point time), clipping, the safe command;
// the integral controller's sign, clamp and bumpless start, with a stub estimator.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/control/controller.hpp"
#include "core/error.hpp"

namespace stc::control {
namespace {

TEST(OpenLoop, PlaysTheProgramByTick) {
  OpenLoopConfig c;
  c.program = {{0.0, 0.0}, {0.003, 17.0}, {0.0055, 30.0}};  // ticks 0, 3, 6 (ceil of 5.5); 30 clipped to 25
  c.sample_period_s = 1e-3;
  OpenLoopController ol(c);
  std::vector<double> got;
  std::vector<std::uint32_t> flags;
  for (int k = 0; k < 8; ++k) {
    const Command cmd = ol.step(Sample{}, 0.0);
    got.push_back(cmd.phi_cmd_deg);
    flags.push_back(cmd.flags);
  }
  EXPECT_EQ(got, (std::vector<double>{0, 0, 0, 17, 17, 17, 25, 25}));
  EXPECT_EQ(flags[6] & kCmdClipped, kCmdClipped);
  EXPECT_EQ(flags[5] & kCmdClipped, 0u);
  EXPECT_EQ(ol.safe_command().phi_cmd_deg, 0.0);
  EXPECT_EQ(ol.safe_command().flags, kCmdSafe);
  ol.reset();
  EXPECT_EQ(ol.step(Sample{}, 0.0).phi_cmd_deg, 0.0);
  EXPECT_TRUE(std::isnan(ol.estimates().x_meas_in));
}

TEST(OpenLoop, RejectsBadPrograms) {
  OpenLoopConfig c;
  EXPECT_THROW(OpenLoopController{c}, InputError);  // empty
  c.program = {{0.1, 17.0}};
  EXPECT_THROW(OpenLoopController{c}, InputError);  // does not start at 0
  c.program = {{0.0, 17.0}, {0.0, 18.0}};
  EXPECT_THROW(OpenLoopController{c}, InputError);
  c.program = {{0.0, 17.0}};
  c.safe_angle_deg = 30.0;
  EXPECT_THROW(OpenLoopController{c}, InputError);
}

/// x_Meas = the sample's phi_meas_deg field (a stub: the test decides what the "measurement" is).
class StubEstimator final : public LeEstimator {
 public:
  std::string_view name() const override { return "stub"; }
  double update(const Sample& s) override { return finish(s.phi_meas_deg, kLeOk, 0); }
  void reset() override { reset_output(0.0); }
};

TEST(Integral, IntegratesTheErrorWithTheRightSignAndClamps) {
  OpenLoopConfig p;
  p.program = {{0.0, 17.0}};
  p.sample_period_s = 1e-3;
  IntegralConfig ic;
  ic.ki_deg_per_in_s = 2.0;  // 0.002 deg per in per sample
  ic.phi_min_deg = 9.0;
  ic.phi_max_deg = 21.0;
  ic.start_s = 0.002;  // ticks 0, 1 open loop
  IntegralController c(p, ic, std::make_unique<StubEstimator>());
  Sample s;
  s.phi_meas_deg = 14.0;  // x_Meas 14 in against x_Des 12: the LE is downstream → raise the ramp
  EXPECT_EQ(c.step(s, 12.0).phi_cmd_deg, 17.0);
  EXPECT_EQ(c.step(s, 12.0).phi_cmd_deg, 17.0);
  EXPECT_DOUBLE_EQ(c.step(s, 12.0).phi_cmd_deg, 17.0 + 0.002 * 2.0);       // bumpless from 17
  EXPECT_DOUBLE_EQ(c.step(s, 12.0).phi_cmd_deg, 17.0 + 2 * 0.002 * 2.0);
  EXPECT_EQ(c.estimates().x_meas_in, 14.0);
  s.phi_meas_deg = 2012.0;  // 2000 in of error: one step of +4 deg → clamped at 21
  const Command hi = c.step(s, 12.0);
  EXPECT_EQ(hi.phi_cmd_deg, 21.0);
  EXPECT_EQ(hi.flags & kCmdClipped, kCmdClipped);
  s.phi_meas_deg = 12.0 - 1000.0;  // back down: −2 deg per step, no wind-up beyond the clamp
  EXPECT_DOUBLE_EQ(c.step(s, 12.0).phi_cmd_deg, 19.0);
}

TEST(Integral, NeedsAnEstimator) {
  OpenLoopConfig p;
  p.program = {{0.0, 17.0}};
  EXPECT_THROW(IntegralController(p, IntegralConfig{}, nullptr), InputError);
}

}  // namespace
}  // namespace stc::control
