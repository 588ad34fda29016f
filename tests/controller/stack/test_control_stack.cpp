// The Ch VI control stack on docs/reference.md's surrogate loop (Eq 3.2 behind 45 samples, Eq 5.19, Eq 5.26):
// the rig-equivalent integral loop reproduces the surrogate study's step overshoots (5.1 / 18.6 / 29.9 % for
// K_I 0.005 / 0.0075 / 0.01, noise-free, step 5 → 15 in; Table 6.1 orders them the same way), the literal
// deadbeat variant does not settle, commands come in sets of N, unstart latches the safe angle, the
// integrator does not wind up, and the same inputs give the same outputs bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "controller/stack/control_stack.hpp"
#include "controller/stack/stack_controller.hpp"
#include "core/error.hpp"
#include "tests/controller/stack/surrogate.hpp"

namespace stc::control {
namespace {

struct StepRun {
  std::vector<double> x, phi_cmd;
  std::vector<std::uint32_t> flags;
};

/// Settles at 5 in, then x_Des steps to 15 in; `n` samples after the step.
StepRun step_5_to_15(const StackConfig& cfg, int n = 4000) {
  // The angle that holds 5 in on the surrogate (Eq 5.19 ≈ 5 → φ from Eq 5.23, refined by bisection on 5.19).
  double lo = 12.0, hi = 21.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (test::Surrogate::map(mid) * 1.0194552529 > 5.0 ? lo : hi) = mid;
  }
  const double phi0 = 0.5 * (lo + hi);
  test::Surrogate plant(phi0);
  ControlStack stack(cfg, nullptr);
  stack.engage(phi0);
  StepRun r;
  double cmd = phi0;
  for (int k = 0; k < 1000; ++k) cmd = stack.step(plant.step(cmd), 5.0).phi_cmd_deg;
  for (int k = 0; k < n; ++k) {
    const StackOutput o = stack.step(plant.step(cmd), 15.0);
    cmd = o.phi_cmd_deg;
    r.x.push_back(plant.x_le_in());
    r.phi_cmd.push_back(cmd);
    r.flags.push_back(o.flags);
  }
  return r;
}

double overshoot_pct(const std::vector<double>& x) {
  const double peak = *std::max_element(x.begin(), x.end());
  return std::max(0.0, (peak - 15.0) / (15.0 - 5.0) * 100.0);
}

TEST(ControlStack, GainsAreTheDissertations) {
  const ControlStack s(StackConfig{}, nullptr);
  const double k[4] = {10.6113, 30.3846, -0.3357, 2.3683};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.k_db()(i), k[i], std::max(1e-4 * std::fabs(k[i]), 0.5e-4));
  EXPECT_NEAR(s.l_s()(0), 35.6822, 35.6822e-4);
  EXPECT_NEAR(s.l_r()(1), 85.0293, 85.0293e-4);
}

TEST(ControlStack, IntegralLoopReproducesTheSurrogateOvershoots) {
  const double ki[3] = {0.005, 0.0075, 0.01}, want[3] = {5.1, 18.6, 29.9};
  double os[3];
  for (int i = 0; i < 3; ++i) {
    StackConfig c;
    c.ki = ki[i];
    const StepRun r = step_5_to_15(c);
    os[i] = overshoot_pct(r.x);
    EXPECT_NEAR(os[i], want[i], 2.0) << "K_I " << ki[i];
    EXPECT_NEAR(r.x.back(), 15.0, 0.05) << "K_I " << ki[i];  // the integral removes the steady error
  }
  EXPECT_LT(os[0], os[1]);  // Table 6.1's order
  EXPECT_LT(os[1], os[2]);
}

TEST(ControlStack, LiteralDeadbeatDoesNotSettle) {
  StackConfig c;
  c.variant = StackVariant::literal;
  const StepRun r = step_5_to_15(c);
  // Unstable or limit-cycling against a command limit (docs/reference.md): the last second does not sit at 15 in.
  double err = 0;
  int clipped = 0;
  for (std::size_t k = r.x.size() - 1000; k < r.x.size(); ++k) {
    err = std::max(err, std::fabs(r.x[k] - 15.0));
    clipped += (r.flags[k] & kStackClipped) != 0;
  }
  EXPECT_TRUE(err > 1.0 || clipped > 100) << "max error " << err << ", clipped " << clipped;
}

TEST(ControlStack, CommandsComeInSetsOfN) {
  StackConfig c;
  c.samples_per_set = 20;
  const StepRun r = step_5_to_15(c, 400);
  for (std::size_t k = 1; k < r.phi_cmd.size(); ++k)
    if (k % 20 != 0) {  // 1000 settling samples: 1000 % 20 == 0
      EXPECT_EQ(r.phi_cmd[k], r.phi_cmd[k - 1]) << k;
    }
  EXPECT_NE(r.phi_cmd[20], r.phi_cmd[19]);
}

TEST(ControlStack, UnstartLatchesTheSafeAngleUntilReset) {
  Tare tare;
  tare.p_psia.fill(4.0);
  StackConfig c;
  c.safe_deg = 0.0;
  ControlStack stack(c, &tare);
  stack.engage(17.0);
  Sample s = test::RampProfile{10.0}.sample();
  s.phi_meas_deg = 17.0;
  for (int k = 0; k < 10; ++k) EXPECT_EQ(stack.step(s, 10.0).flags & kStackUnstart, 0u);
  s.p_psia[0] = 6.5;  // > 1.5 × the tare at station 1
  for (int k = 0; k < 30; ++k) EXPECT_EQ(stack.step(s, 10.0).flags & kStackUnstart, 0u) << k;
  s.p_psia[0] = 4.0;  // a passing excursion (the LE wandering past station 1) resets the count
  EXPECT_EQ(stack.step(s, 10.0).flags & kStackUnstart, 0u);
  s.p_psia[0] = 6.5;
  for (int k = 0; k < c.unstart.debounce - 1; ++k) EXPECT_EQ(stack.step(s, 10.0).flags & kStackUnstart, 0u) << k;
  StackOutput o = stack.step(s, 10.0);
  EXPECT_NE(o.flags & kStackUnstart, 0u);
  EXPECT_EQ(o.phi_cmd_deg, 0.0);
  s.p_psia[0] = 4.0;  // latched: the pressure returning does not re-arm it
  EXPECT_EQ(stack.step(s, 10.0).phi_cmd_deg, 0.0);
  stack.reset_unstart();
  EXPECT_EQ(stack.step(s, 10.0).flags & kStackUnstart, 0u);
}

TEST(ControlStack, NoWindupAtTheLimits) {
  // x_Des = 30 in is beyond the duct: u_I stays in the range the command limits can reach, so when x_Des
  // returns the command moves at once.
  test::Surrogate plant(17.0);
  StackConfig c;
  ControlStack stack(c, nullptr);
  stack.engage(17.0);
  double cmd = 17.0;
  StackOutput o;
  for (int k = 0; k < 5000; ++k) {
    o = stack.step(plant.step(cmd), 30.0);
    cmd = o.phi_cmd_deg;
  }
  // Eq 5.19 is not monotone below ≈ 13°: the largest u_NL the limits reach is its maximum over 9–21°, and
  // the integrator stops there (and the command at that angle through Eq 5.23).
  double u_max = -1e9;
  for (int i = 0; i <= 400; ++i) u_max = std::max(u_max, test::Surrogate::map(9.0 + 12.0 * i / 400.0));
  EXPECT_NE(o.flags & kStackWindup, 0u);
  EXPECT_NEAR(o.u_i, u_max, 1e-12);
  const double phi_held = cmd;
  int k_leave = -1;
  for (int k = 0; k < 2000 && k_leave < 0; ++k) {
    o = stack.step(plant.step(cmd), 10.0);
    cmd = o.phi_cmd_deg;
    if (std::fabs(cmd - phi_held) > 1e-6) k_leave = k;
  }
  EXPECT_GE(k_leave, 0);
  EXPECT_LT(k_leave, 5);  // no wound-up integrator to unwind
}

TEST(ControlStack, SameInputsSameOutputsBitForBit) {
  StackConfig c;
  const StepRun a = step_5_to_15(c, 1500), b = step_5_to_15(c, 1500);
  EXPECT_EQ(a.phi_cmd, b.phi_cmd);
}

TEST(ControlStack, BadParametersAreRefused) {
  StackConfig c;
  c.samples_per_set = 0;
  EXPECT_THROW(ControlStack(c, nullptr), stc::InputError);
  c = StackConfig{};
  c.estimator = "nonsense";
  EXPECT_THROW(ControlStack(c, nullptr), stc::InputError);
  c = StackConfig{};
  c.shock_a = {0.5, 0.2, 0.1};
  EXPECT_THROW(ControlStack(c, nullptr), stc::InputError);
}

}  // namespace
}  // namespace stc::control

namespace stc::control {
namespace {

TEST(StackController, OpenSHoldsTheCommandTheStackGoesOnMeasuring) {
  // Engaged at 0.1 s at 17° with the LE measured far downstream of x_Des: the integral raises the command
  // (after the observers' delay it moves every sample); from open_s = 0.3 s the command stays where it was and
  // x_Meas is still reported (§6.7's control-off runs).
  OpenLoopConfig prog;
  prog.program = {{0.0, 17.0}};
  StackConfig cfg;
  StackController c(prog, cfg, 0.1, 0.0, 0.3);
  Sample s;
  for (std::size_t i = 0; i < kStations; ++i) s.p_psia[i] = kRigStationX_in[i] < 14.0 ? 4.0 : 12.0;
  s.p0_psia = 23.0;
  s.phi_meas_deg = 17.0;
  double at_open = 0.0;
  for (int k = 0; k < 500; ++k) {
    s.p_psia[0] = 4.0 + 1e-3 * (k % 2);  // a live channel (the stuck-station screen would exclude a frozen one)
    const Command cmd = c.step(s, 8.0);
    if (k == 299) at_open = cmd.phi_cmd_deg;
    if (k >= 300) {
      EXPECT_EQ(cmd.phi_cmd_deg, at_open) << k;
      EXPECT_TRUE(std::isfinite(c.estimates().x_meas_in));
    }
  }
  EXPECT_GT(at_open, 17.0);  // the loop did act before it opened
  EXPECT_THROW(StackController(prog, cfg, 0.3, 0.0, 0.2), InputError);
}

}  // namespace
}  // namespace stc::control
