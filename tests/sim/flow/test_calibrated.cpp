// The calibrated plant (data/plant_calibration.yaml) against the dissertation's static maps: Eq 5.18
// (Re 7.24e6/ft) within 1.0 in where it gives 2–18 in, formation between 9° and 15°, unstart at high angles,
// and P_BP/P0 against Eq 5.15 where the calibration met it. The full tables are in the calibration file.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/flow_calibration.hpp"
#include "sim/flow/make_flow_solver.hpp"
#include "sim/flow/steady.hpp"
#include "validation/dissertation_maps.hpp"

namespace stc::sim {
namespace {

using validation::kEq5_18;

/// Both solvers carry the one calibration: every check here holds for each.
class CalibratedPlant : public ::testing::TestWithParam<SolverKind> {
 protected:
  FlowConfig config() const {
    FlowConfig c = scenario::calibrated_flow_config();
    c.solver = GetParam();
    return c;
  }
};

std::string solver_name(const ::testing::TestParamInfo<SolverKind>& info) {
  return info.param == SolverKind::fitted ? "fitted" : "captured";
}

TEST_P(CalibratedPlant, RaisedRampFollowsEq5_18) {
  const auto solver = make_flow_solver(config());
  FlowSolver& flow = *solver;
  ConstantInputs in(0.0, kEq5_18.p0_psia);
  const std::vector<double> phis = {8.0, 12.0, 15.0, 17.0, 19.0, 20.0, 22.0};
  const auto res = static_map(flow, in, {kEq5_18.p0_psia, kEq5_18.t0_R}, phis);
  for (std::size_t k = 0; k < phis.size(); ++k) ASSERT_TRUE(res[k].converged) << phis[k];
  // Below the formation angle the duct stays supersonic; the train forms by 9°–15°.
  EXPECT_FALSE(res[0].truth.formed);
  EXPECT_TRUE(res[1].truth.formed);
  for (std::size_t k = 1; k + 1 < phis.size(); ++k) {
    const double want = kEq5_18.x_in(phis[k]);
    SCOPED_TRACE(phis[k]);
    if (want >= 2.0 && want <= 18.0) {
      EXPECT_NEAR(res[k].truth.x_le_in, want, 1.0);
    }
    EXPECT_FALSE(res[k].truth.unstarted);
    EXPECT_NEAR(res[k].truth.mdot_out_kg_s / res[k].truth.mdot_in_kg_s, 1.0, 0.001);
  }
  // The LE moves upstream as the ramp rises (≈ −3 in/deg over 16–20°, docs/physics.md §9).
  EXPECT_LT(res[4].truth.x_le_in, res[3].truth.x_le_in - 4.0);
  // 22° is past the end of the static data (20°): the train is expelled, the unstart flag says so.
  EXPECT_TRUE(res.back().truth.unstarted);
  // P_BP/P0 against Eq 5.15 in the middle of the range, where the calibration meets 0.02.
  for (std::size_t k : {3u, 4u}) {
    const double r = res[k].truth.p_bp_psia / res[k].truth.p0_psia;
    EXPECT_NEAR(r, validation::eq5_15_p_ratio(res[k].truth.x_le_in), 0.02) << phis[k];
  }
}

TEST_P(CalibratedPlant, OpeningTheHoleMovesTheLeadingEdgeUpstream) {
  // Disturbance I (§6.7.1): the top-wall tap at 13.258 in opened with the LE downstream of it. Air leaks in
  // (the duct is below ambient), the mass flow behind the hole grows, and the train moves upstream
  // (docs/physics.md §2: ≈ 0.5 % of the tunnel mass flow moves it ≈ 1.5 D). Mass is conserved with the bleed.
  FlowConfig c = config();
  c.bleed.diameter_in = 0.2;
  const auto solver = make_flow_solver(c);
  FlowSolver& flow = *solver;
  ConstantInputs in(0.0, kEq5_18.p0_psia);
  const auto closed = static_map(flow, in, {kEq5_18.p0_psia, kEq5_18.t0_R}, {15.5}).front();
  ASSERT_TRUE(closed.converged);
  ASSERT_GT(closed.truth.x_le_in, 13.258 + 1.0);
  in.set_hole_open(1.0);
  flow.restart();
  const auto open = run_to_steady(flow);
  ASSERT_TRUE(open.converged);
  const double bleed_fraction = open.truth.mdot_bleed_kg_s / open.truth.mdot_in_kg_s;
  EXPECT_GT(bleed_fraction, 0.001);
  EXPECT_LT(bleed_fraction, 0.02);
  EXPECT_LT(open.truth.x_le_in, closed.truth.x_le_in - 1.0) << "bleed " << bleed_fraction;
  EXPECT_NEAR((open.truth.mdot_in_kg_s + open.truth.mdot_bleed_kg_s) / open.truth.mdot_out_kg_s, 1.0, 0.001);
}

TEST_P(CalibratedPlant, UnstartThenRetractingTheRampRestartsTheDuct) {
  // docs/physics.md §7: a large ramp step unstarts the duct (the flag says so); retracting the ramp restarts it —
  // the train is swallowed and the started tare flow returns.
  const auto solver = make_flow_solver(config());
  FlowSolver& flow = *solver;
  ConstantInputs in(0.0, kEq5_18.p0_psia);
  ASSERT_TRUE(static_map(flow, in, {kEq5_18.p0_psia, kEq5_18.t0_R}, {17.0}).front().truth.formed);
  auto run_until = [&](auto done, double max_s) {
    double t = flow.time_s();
    for (int k = 0; k < static_cast<int>(max_s * 1000); ++k) {
      t += 1e-3;
      flow.advance_to(t);
      if (done(flow.truth())) return true;
    }
    return false;
  };
  in.set_phi_deg(23.0);
  flow.restart();
  EXPECT_TRUE(run_until([](const FlowTruth& t) { return t.unstarted; }, 1.0));
  in.set_phi_deg(0.0);
  flow.restart();
  EXPECT_TRUE(run_until([](const FlowTruth& t) { return !t.formed && !t.unstarted; }, 1.0));
}

TEST_P(CalibratedPlant, AnLeadingEdgeAheadOfStationOneIsStillStarted) {
  // The duct is unstarted when the LE leaves it (x_LE < 0.5 in), not when it passes station 1 (2.57 in): at
  // Eq 5.16's Re and 19.5° the calibrated LE sits at about 1.9 in, inside the duct, with p_1 above its tare.
  const auto solver = make_flow_solver(config());
  FlowSolver& flow = *solver;
  const double p0 = 14.855, t0 = 512.5;
  ConstantInputs in(0.0, p0);
  const auto tare = static_map(flow, in, {p0, t0}, {0.0}).front();
  const auto raised = static_map(flow, in, {p0, t0}, {19.5}).front();
  ASSERT_TRUE(raised.converged);
  ASSERT_TRUE(raised.truth.formed);
  ASSERT_GT(raised.truth.x_le_in, 0.6);
  ASSERT_LT(raised.truth.x_le_in, 2.4);
  EXPECT_GT(raised.truth.p_station_psia[0], 1.5 * tare.truth.p_station_psia[0]);  // the LE is ahead of station 1
  EXPECT_FALSE(raised.truth.unstarted) << raised.truth.x_le_in;
}

INSTANTIATE_TEST_SUITE_P(Solvers, CalibratedPlant, ::testing::Values(SolverKind::fitted, SolverKind::captured),
                         solver_name);

}  // namespace
}  // namespace stc::sim
