// The run sequence of §3.2.1 (ambient → vacuum valve → tare flow with the ramp down → ramp deployed) and the
// shadowgraph's optical truth (500 frames/s, a field of view).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/flow/rig_laws.hpp"
#include "sim/flow/tare_profile.hpp"
#include "sim/plant/run_sequence.hpp"
#include "sim/plant/shadowgraph.hpp"
#include "tests/sim/plant/rig_config.hpp"

namespace stc::sim {
namespace {

TEST(RunSequence, PhasesReadingsAndTheTare) {
  const PlantConfig cfg = testing::rig_config();
  RunSequenceConfig sc;
  sc.ambient_s = 0.2;
  sc.vacuum_s = 0.3;
  sc.tare_s = 0.5;
  RunSequence run(cfg, sc);
  run.reset();
  double tare_sum[kStations] = {};
  int n_tare = 0;
  for (int k = 1; k <= 1300; ++k) {
    run.step(17.0);
    const double t = run.time_s();
    EXPECT_NEAR(t, k * 1e-3, 1e-12);
    const auto& fr = run.read();
    if (t <= 0.2 + 1e-9) {
      ASSERT_EQ(run.phase(), RunPhase::ambient);
      // Every port reads the room: 14.4 psia within the gain error (0.5 %) and white noise (5 mpsi, 5 σ).
      for (std::size_t s = 0; s < kStations; ++s) EXPECT_NEAR(fr.analog[s], 14.4, 14.4 * 0.005 + 0.025) << s;
    } else if (t <= 0.5 + 1e-9) {
      ASSERT_EQ(run.phase(), RunPhase::vacuum);
      EXPECT_LT(run.truth().p_station_psia[0], 14.4);
      EXPECT_GT(run.truth().p_station_psia[0], 1.0);
    } else if (t <= 1.0 + 1e-9) {
      ASSERT_EQ(run.phase(), RunPhase::tare);
      EXPECT_NEAR(run.phi_deg(), 0.0, 1e-12);  // the ramp stays down whatever is commanded
      EXPECT_FALSE(run.truth().formed);
      if (t > 0.7) {  // the tare: the time average once steady (§3.2.1)
        for (std::size_t s = 0; s < kStations; ++s) tare_sum[s] += fr.analog[s];
        ++n_tare;
      }
    } else {
      ASSERT_EQ(run.phase(), RunPhase::deployed);
    }
  }
  // The tare averages are the analytic started flow (isentropic nozzle + Fanno): within the gain error.
  // C_f of the operating point from the rig's law (Re of P0 23.41 psia, T0 512 °R).
  const RigLaws laws(cfg.flow, cfg.op.p0_psia, cfg.op.t0_R);
  const double cf = laws.friction_coefficient(cfg.op.p0_psia);
  for (std::size_t s = 0; s + 1 < kStations; ++s) {
    const double want = cfg.op.p0_psia * tare_p_over_p0(cfg.flow, cf, kStationX_in[s]);
    EXPECT_NEAR(tare_sum[s] / n_tare, want, want * 0.006 + 0.01) << s;
  }
  // Deployed: the command now moves the ramp (18 ms delay, then Eq 3.1's double pole).
  EXPECT_GT(run.phi_deg(), 16.0);
}

TEST(RunSequence, WithoutPrePhasesItIsThePlantItself) {
  const PlantConfig cfg = testing::rig_config();
  RunSequenceConfig sc;
  sc.ambient_s = sc.vacuum_s = sc.tare_s = 0.0;
  sc.tare_ramp_deg = 17.0;
  RunSequence run(cfg, sc);
  Plant plant(cfg);
  run.reset();
  plant.reset(17.0);
  for (int k = 0; k < 200; ++k) {
    const double cmd = k < 100 ? 17.0 : 19.0;
    run.step(cmd);
    plant.step(cmd);
    ASSERT_EQ(run.read().counts, plant.read().counts) << k;
  }
  EXPECT_EQ(run.truth().x_le_in, plant.truth().x_le_in);
}

TEST(Shadowgraph, FramesWindowAndResolution) {
  const Shadowgraph at_1k({}, 1000.0), at_10k({}, 10000.0);
  EXPECT_EQ(at_1k.samples_per_frame(), 2);
  EXPECT_EQ(at_10k.samples_per_frame(), 20);
  EXPECT_FALSE(at_1k.frame_at(1));
  EXPECT_TRUE(at_1k.frame_at(2));
  EXPECT_TRUE(at_10k.frame_at(40));
  EXPECT_DOUBLE_EQ(at_1k.observe(12.34, true), 12.34);
  EXPECT_TRUE(std::isnan(at_1k.observe(12.34, false)));  // no train, no LE in the picture
  ShadowgraphConfig c;
  c.x_view_min_in = 6.0;
  c.x_view_max_in = 15.0;  // ≈ 9 in field of view
  c.resolution_in = 0.05;
  const Shadowgraph narrow(c, 1000.0);
  EXPECT_TRUE(std::isnan(narrow.observe(5.9, true)));
  EXPECT_NEAR(narrow.observe(12.34, true), 12.35, 1e-12);
  ShadowgraphConfig bad;
  bad.frame_rate_hz = 300.0;  // not a whole fraction of 1 kHz
  EXPECT_THROW(Shadowgraph(bad, 1000.0), InputError);
}

}  // namespace
}  // namespace stc::sim
