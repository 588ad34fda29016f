// The reduced-order plant (plant.model: reduced): its actuator against DelayedRampActuator, the ARX's delay and
// DC gain against the static map it was identified with, its ADC against sim::Adc, P0 scaling, the noise
// statistics it was sized to, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scenarios/reduced_model_file.hpp"
#include "sim/actuator/delayed_ramp_actuator.hpp"
#include "sim/plant/reduced_plant.hpp"
#include "sim/transducers/adc.hpp"
#include "sim/transducers/calibration.hpp"

namespace stc::sim {
namespace {

std::shared_ptr<const ReducedModel> model() {
  static const auto m = scenario::read_reduced_model(scenario::default_reduced_model_path());
  return m;
}

// x_LE at the static map's node nearest phi_deg (the nodes are 0.5 deg apart).
double map_node(double phi_deg) {
  const auto& m = *model();
  std::size_t best = 0;
  for (std::size_t i = 1; i < m.phi_deg.size(); ++i)
    if (std::fabs(m.phi_deg[i] - phi_deg) < std::fabs(m.phi_deg[best] - phi_deg)) best = i;
  EXPECT_LT(std::fabs(m.phi_deg[best] - phi_deg), 1e-3);
  return m.x_le_in[best];
}

PlantConfig quiet() {
  PlantConfig c;
  c.forcing.throat_sigma = 0.0;
  auto& t = c.transducers;
  t.white_noise_psi = t.upstream_sigma_q = t.downstream_sigma_q1 = t.t0_noise_R = t.phi_noise_deg = 0.0;
  return c;
}

TEST(ReducedPlant, ActuatorMatchesTheQuasi1DPlantsDelayedRampActuator) {
  const PlantConfig c = quiet();
  ReducedPlant plant(c, model());
  DelayedRampActuator ref(c.actuator);
  plant.reset(17.0);
  ref.reset(0.0, 17.0);
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    const double cmd = k < 100 ? 17.0 : k < 300 ? 19.0 : 16.0;
    plant.step(cmd);
    ref.begin_sample(cmd);
    worst = std::max(worst, std::fabs(plant.phi_deg() - ref.phi_deg(ref.interval_end_s())));
  }
  EXPECT_LT(worst, 1e-9);  // the same two lags, solved in closed form by both
}

TEST(ReducedPlant, StepRespondsAfterTheDelayAndSettlesOnTheStaticMap) {
  ReducedPlant plant(quiet(), model());
  plant.reset(17.0);
  const double x0 = plant.truth().x_le_in;
  // The shipped file's static-map node at the true angle of a 17 deg command (Eq 3.1's DC gain g = K/a² =
  // 1.00121; the node is the measured mean angle, within 1e-4 deg of 17 g), to its 6 printed decimals.
  const double g = 27225.0 / (164.9 * 164.9);
  EXPECT_NEAR(x0, map_node(17.0 * g), 1e-5);
  std::vector<double> x;
  for (int k = 0; k < 4000; ++k) {
    plant.step(19.0);
    x.push_back(plant.truth().x_le_in);
  }
  // 18 samples of transport delay, then the ramp (whose first sample moves it by ~1e-4 deg) and nk = 1: the LE
  // stays put for the first 19 samples.
  for (int k = 0; k < 19; ++k) EXPECT_NEAR(x[static_cast<std::size_t>(k)], x0, 1e-6) << k;  // rounding only
  EXPECT_LT(x[19], x0 - 1e-5);  // moving at the 20th sample
  EXPECT_LT(x[100], x0 - 0.5);
  // Unit DC gain: the static map at the ramp's final angle, 19 deg × g.
  EXPECT_NEAR(plant.phi_deg(), 19.0 * g, 1e-9);
  EXPECT_NEAR(x.back(), map_node(19.0 * g), 1e-4);
}

TEST(ReducedPlant, PressuresScaleWithP0AndCodesAreTheAdcs) {
  PlantConfig a = quiet(), b = quiet();
  b.op.p0_psia = 20.0;
  ReducedPlant pa(a, model()), pb(b, model());
  pa.reset(0.0);  // ramp flat: no train, the tare profile
  pb.reset(0.0);
  pa.step(0.0);
  pb.step(0.0);
  const Adc adc(a.transducers.adc);
  for (std::size_t i = 0; i < kStations; ++i) {
    EXPECT_NEAR(pb.truth().p_station_psia[i] / pa.truth().p_station_psia[i], 20.0 / 23.64, 1e-14);
    const double v = volts_from_psia(kTableG1[i], pa.read().analog[i]);
    EXPECT_EQ(pa.read().counts[i], adc.counts(v)) << i;  // no exact ties here: the same code as sim::Adc
    EXPECT_EQ(pa.read().volts[i], adc.volts(pa.read().counts[i])) << i;
  }
  EXPECT_FALSE(pa.truth().formed);
}

TEST(ReducedPlant, NoiseHasTheIdentifiedStatisticsAndTheSameSeedRepeats) {
  PlantConfig c;  // the forcing the noise was identified at, the transducer chain on
  c.forcing.throat_sigma = model()->throat_sigma_ref;
  c.forcing.seed = 42;
  ReducedPlant p1(c, model()), p2(c, model());
  p1.reset(17.0);
  p2.reset(17.0);
  double s = 0, s2 = 0, r2 = 0;
  const int n = 60000;
  for (int k = 0; k < n; ++k) {
    p1.step(17.0);
    p2.step(17.0);
    ASSERT_EQ(p1.read().counts, p2.read().counts);
    const double x = p1.truth().x_le_in;
    s += x;
    s2 += x * x;
    // station 1 is ahead of the LE at 17 deg (x ~ 12.9 in): its residual is the upstream sigma × P0
    const double res = p1.read().analog[0] - p1.truth().p_station_psia[0];
    r2 += res * res;
  }
  const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  // x_sigma_in 0.566 (data/reduced_plant.yaml: the quasi-1D plant's at 17 and 19 deg, which u_sigma_in was
  // sized to reproduce); 60 s of a process with a ~0.05 s correlation time: ~1200 independent samples, about 2 %
  // of sampling error on the sigma, 10 % allowed.
  EXPECT_NEAR(sd, 0.566, 0.057);
  EXPECT_NEAR(mean, 12.9166, 0.3);
  EXPECT_NEAR(std::sqrt(r2 / n), model()->p_sigma_up_rel * 23.64, 0.03 * model()->p_sigma_up_rel * 23.64);
  c.forcing.seed = 43;
  ReducedPlant p3(c, model());
  p3.reset(17.0);
  p3.step(17.0);
  p1.step(17.0);
  EXPECT_NE(p1.read().counts, p3.read().counts);
}

}  // namespace
}  // namespace stc::sim
