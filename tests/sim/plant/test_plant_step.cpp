// The 17 → 19° ramp step through the real actuator (Eq 3.1 with its 18-sample delay) at Re ≈ 7.1e6/ft
// (P0 23.41 psia, T0 512 °R, Table 5.1 runs 5.13–5.16): the target — the LE's 63 %
// response 30–80 ms after the actuator has moved (the ramp ARX's pole 0.980 at 1 kHz is τ ≈ 50 ms), and
// P_BP leading the LE.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <vector>

#include "tests/sim/plant/rig_config.hpp"
#include "sim/transducers/calibration.hpp"

namespace stc::sim {
namespace {

/// First sample index at which |v − v0| reaches 63.2 % of |v_end − v0|.
int t63_index(const std::vector<double>& v) {
  const double v0 = v.front(), v1 = v.back();
  for (std::size_t k = 0; k < v.size(); ++k)
    if (std::fabs(v[k] - v0) >= 0.632 * std::fabs(v1 - v0)) return static_cast<int>(k);
  return -1;
}

TEST(PlantStep, RampStepResponseTimesAndPbpLead) {
  PlantConfig cfg = testing::rig_config();
  Plant plant(cfg);
  plant.reset(17.0);
  for (int k = 0; k < 2000; ++k) plant.step(17.0);  // settle (formation, then the LE's lag)
  std::vector<double> x, pbp, phi;
  for (int k = 0; k < 2000; ++k) {
    plant.step(19.0);
    const auto t = plant.truth();
    x.push_back(t.x_le_in);
    pbp.push_back(t.p_bp_psia);
    phi.push_back(plant.phi_deg());
  }
  int k_act = 0;
  while (k_act < static_cast<int>(phi.size()) && phi[static_cast<std::size_t>(k_act)] - phi.front() < 0.01) ++k_act;
  EXPECT_NEAR(k_act, 18, 1);  // the transport delay of Eq 3.1
  const int k_x = t63_index(x), k_p = t63_index(pbp);
  const double t63_ms = k_x - k_act;  // 1 kHz samples
  RecordProperty("le_t63_ms", std::to_string(t63_ms));
  EXPECT_GE(t63_ms, 30.0);
  EXPECT_LE(t63_ms, 80.0);
  EXPECT_LT(x.back(), x.front() - 3.0);  // the LE moves upstream by several inches
  EXPECT_LT(k_p, k_x) << "P_BP t63 " << k_p << " vs LE " << k_x;
  std::printf("actuator moves at %d ms; t63 LE %d ms, P_BP %d ms after it; x %.2f -> %.2f in\n", k_act, k_x - k_act, k_p - k_act, x.front(), x.back());
}

}  // namespace
}  // namespace stc::sim

namespace stc::sim {
namespace {

TEST(PlantStep, TransducerReadingsFollowTheWallPressure) {
  // What the DAQ reads, turned back into psia by Table G.1 (as the rig's LabVIEW did), is the quasi-1D wall
  // pressure at each station within the fluctuations (≤ 3 % of q₁ ≈ 0.25 psi downstream), the gain error
  // (0.5 %) and the quantisation: 0.6 psi is ≈ 4 σ of the largest of them.
  PlantConfig cfg = testing::rig_config();
  Plant plant(cfg);
  plant.reset(17.0);
  for (int k = 0; k < 1000; ++k) plant.step(17.0);
  const auto& frame = plant.read();
  const auto truth = plant.truth();
  for (std::size_t i = 0; i < kStations; ++i) {
    const double p = psia_from_volts(cfg.transducers.calibration[i], frame.volts[i]);
    EXPECT_NEAR(p, truth.p_station_psia[i], 0.6) << "station " << i + 1;
  }
}

}  // namespace
}  // namespace stc::sim

namespace stc::sim {
namespace {

TEST(PlantStep, LargeStepUnstartsTheDuct) {
  // Past the static data's 20°: the throat is too small for any train in the duct, the shock runs into the
  // nozzle and the unstart flag says so (docs/physics.md §7).
  PlantConfig cfg = testing::rig_config();
  Plant plant(cfg);
  plant.reset(17.0);
  for (int k = 0; k < 800; ++k) plant.step(17.0);
  ASSERT_FALSE(plant.truth().unstarted);
  bool unstarted = false;
  for (int k = 0; k < 600 && !unstarted; ++k) {
    plant.step(23.0);
    unstarted = plant.truth().unstarted;
  }
  EXPECT_TRUE(unstarted);
  EXPECT_LT(plant.truth().x_le_in, 2.6);  // at or upstream of station 1
}

}  // namespace
}  // namespace stc::sim

namespace stc::sim {
namespace {

TEST(PlantStep, LoweringP0MovesTheLeadingEdgeUpstream) {
  // Disturbance II (§6.7.2): P0 lowered by hand during the run. Lower P0 is a lower Reynolds number, more
  // friction (C_f ∝ Re^−0.2) and, at a fixed ramp, a train further upstream (Eq 5.16 vs 5.18 at 17°:
  // 9.3 vs 13.2 in).
  PlantConfig cfg = testing::rig_config();
  cfg.p0_profile.points = {{1.0, 23.41}, {2.0, 19.5}};
  Plant plant(cfg);
  plant.reset(17.0);
  for (int k = 0; k < 1000; ++k) plant.step(17.0);
  const double x_before = plant.truth().x_le_in;
  for (int k = 0; k < 1600; ++k) plant.step(17.0);
  const auto after = plant.truth();
  std::printf("P0 %.2f -> %.2f psia: x_LE %.2f -> %.2f in\n", cfg.op.p0_psia, after.p0_psia, x_before, after.x_le_in);
  EXPECT_NEAR(after.p0_psia, 19.5, 0.1);
  EXPECT_LT(after.x_le_in, x_before - 1.0) << x_before << " -> " << after.x_le_in;
  EXPECT_FALSE(after.unstarted);
}

}  // namespace
}  // namespace stc::sim

namespace stc::sim {
namespace {

/// The 17 → 19° step at 10 kHz, noise off: the LE's trajectory and the readings' P_BP channel.
struct StepRun {
  std::vector<double> x_le_in, p_bp_psia;
  long steps = 0;
};
StepRun step_at_10khz(Sampling sampling) {
  Plant plant(testing::rig_config_10khz(sampling));
  plant.reset(17.0);
  StepRun r;
  for (int k = 0; k < 15000; ++k) plant.step(17.0);
  const long s0 = plant.flow().stats().steps;
  for (int k = 0; k < 5000; ++k) {
    plant.step(19.0);
    r.x_le_in.push_back(plant.truth().x_le_in);
    r.p_bp_psia.push_back(plant.truth().p_bp_psia);
  }
  r.steps = plant.flow().stats().steps - s0;
  return r;
}

TEST(PlantSampling, DenseOutputAt10kHzFollowsTheStoppingPath) {
  // Dense output (the default at 10 kHz, steps capped at 0.5 ms) against a stop at every 0.1 ms sample over
  // the step's 0.5 s: the same trajectory to within what the 1e-3 tolerance allows (measured 0.009 in; the
  // 1 kHz stopping plant itself is 0.0025 in rms from a 1e-5 reference in BENCHMARKS.md's closed-loop step,
  // so 0.03 in is a wide margin that a wrong dense output — a stale state, a shifted time — far exceeds).
  // And the point of it: ≤ 2 steps per ms against ≥ 10.
  const StepRun stop = step_at_10khz(Sampling::stop_at_samples);
  const StepRun dense = step_at_10khz(Sampling::automatic);
  double worst_x = 0.0, worst_p = 0.0;
  for (std::size_t k = 0; k < stop.x_le_in.size(); ++k) {
    worst_x = std::max(worst_x, std::fabs(dense.x_le_in[k] - stop.x_le_in[k]));
    worst_p = std::max(worst_p, std::fabs(dense.p_bp_psia[k] - stop.p_bp_psia[k]));
  }
  std::printf("10 kHz step: dense %ld steps, stop %ld; worst LE difference %.4f in, P_BP %.4f psia\n", dense.steps,
              stop.steps, worst_x, worst_p);
  EXPECT_LT(worst_x, 0.03);
  EXPECT_LT(worst_p, 0.02);  // ≈ 0.5 % of P_BP's 4 psia step
  EXPECT_GE(stop.steps, 5000);
  EXPECT_LE(dense.steps, 1050);  // 500 ms at ≤ 0.5 ms a step, and a few for the step's start
}

TEST(PlantSampling, DenseOutputSwallowsAndReformsWhereTheStoppingPathDoes) {
  // The swallow is a CVODE root; with dense output it is found inside a step that may reach past the sample,
  // and the restart discards those steps. At 10 kHz, noise off: the ramp lowered to 3° swallows the train,
  // raised again to 17° re-forms it; both within one sample of the stopping path.
  auto transitions = [](Sampling sampling) {
    Plant plant(testing::rig_config_10khz(sampling));
    plant.reset(17.0);
    std::vector<long> k_change;
    bool formed = plant.truth().formed;
    for (long k = 0; k < 12000; ++k) {
      plant.step(k < 4000 ? 17.0 : (k < 8000 ? 3.0 : 17.0));
      if (plant.truth().formed != formed) {
        formed = !formed;
        k_change.push_back(k);
      }
    }
    return k_change;
  };
  const auto stop = transitions(Sampling::stop_at_samples), dense = transitions(Sampling::dense_output);
  ASSERT_EQ(stop.size(), 2u);  // swallowed, re-formed
  ASSERT_EQ(dense.size(), stop.size());
  for (std::size_t i = 0; i < stop.size(); ++i) EXPECT_LE(std::labs(dense[i] - stop[i]), 1) << "transition " << i;
}

TEST(PlantSampling, AutomaticStepsAcrossSamplesAtBothRates) {
  EXPECT_EQ(Plant(testing::rig_config()).sampling(), Sampling::dense_output);
  EXPECT_EQ(Plant(testing::rig_config_10khz(Sampling::automatic)).sampling(), Sampling::dense_output);
  EXPECT_EQ(Plant(testing::rig_config_10khz(Sampling::stop_at_samples)).sampling(), Sampling::stop_at_samples);
}

TEST(PlantSampling, AutomaticAt1kHzTakesTheStoppingPathsStepsWithoutItsStops) {
  // At 1 kHz automatic sampling caps dense output's steps at one sample period, 1 ms, not at the 0.5 ms
  // dense_max_step_s: the step length of the stopping path. Over the 17 → 19° step (noise off, 0.5 s) the two
  // give the same trajectory to within the 1e-3 tolerance (the bound of the 10 kHz test above), and dense
  // output takes about one step per sample (capped at 0.5 ms it would take 1000, uncapped ≈ 50).
  auto run = [](Sampling sampling) {
    PlantConfig cfg = testing::rig_config();
    cfg.sampling = sampling;
    Plant plant(cfg);
    plant.reset(17.0);
    for (int k = 0; k < 1500; ++k) plant.step(17.0);
    StepRun r;
    const long s0 = plant.flow().stats().steps;
    for (int k = 0; k < 500; ++k) {
      plant.step(19.0);
      r.x_le_in.push_back(plant.truth().x_le_in);
    }
    r.steps = plant.flow().stats().steps - s0;
    return r;
  };
  const StepRun stop = run(Sampling::stop_at_samples), automatic = run(Sampling::automatic);
  double worst_x = 0.0;
  for (std::size_t k = 0; k < stop.x_le_in.size(); ++k)
    worst_x = std::max(worst_x, std::fabs(automatic.x_le_in[k] - stop.x_le_in[k]));
  std::printf("1 kHz step: automatic %ld steps, stop %ld; worst LE difference %.4f in\n", automatic.steps,
              stop.steps, worst_x);
  EXPECT_LT(worst_x, 0.03);
  EXPECT_GE(automatic.steps, 495);  // the cap binds: one step per ms
  EXPECT_LE(automatic.steps, 530);
}

}  // namespace
}  // namespace stc::sim
