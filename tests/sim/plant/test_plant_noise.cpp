// The plant under a constant ramp with the smooth throat-area forcing on (docs/physics.md §6):
// the LE's rms about its mean 0.25–0.5 D with most of its power below 100 Hz (Ch VI, §5), and runs that are
// bit-identical for a seed and different for another.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "tests/sim/plant/rig_config.hpp"

namespace stc::sim {
namespace {

constexpr double kD_in = 2.5;

PlantConfig noisy(std::uint64_t seed) {
  PlantConfig cfg = testing::rig_config();
  cfg.forcing.throat_sigma = 0.004;  // docs/physics.md §6: σ ≈ 0.4 % with τ 10–20 ms gives 0.3–0.5 D
  cfg.forcing.throat_tau_s = 0.010;
  cfg.forcing.seed = seed;
  return cfg;
}

std::vector<double> run_le(std::uint64_t seed, int settle, int samples) {
  Plant plant(noisy(seed));
  plant.reset(19.0);
  for (int k = 0; k < settle; ++k) plant.step(19.0);
  std::vector<double> x;
  for (int k = 0; k < samples; ++k) {
    plant.step(19.0);
    x.push_back(plant.truth().x_le_in);
  }
  return x;
}

TEST(PlantNoise, LeadingEdgeRmsAndSpectrum) {
  const auto x = run_le(7, 1000, 2000);
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double rms_d = std::sqrt(var / static_cast<double>(x.size())) / kD_in;
  // Periodogram by a plain DFT (2000 samples at 1 kHz, 0.5 Hz bins): the fraction of power below 100 Hz.
  const std::size_t n = x.size();
  double total = 0.0, low = 0.0;
  for (std::size_t f = 1; f < n / 2; ++f) {
    double re = 0.0, im = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double a = 2.0 * std::numbers::pi * static_cast<double>(f * j) / static_cast<double>(n);
      re += (x[j] - mean) * std::cos(a);
      im -= (x[j] - mean) * std::sin(a);
    }
    const double p = re * re + im * im;
    total += p;
    if (static_cast<double>(f) * 1000.0 / static_cast<double>(n) < 100.0) low += p;
  }
  std::printf("LE mean %.3f in, rms %.3f D, power below 100 Hz %.3f\n", mean, rms_d, low / total);
  EXPECT_GE(rms_d, 0.25);
  EXPECT_LE(rms_d, 0.5);
  EXPECT_GE(low / total, 0.8);
}

TEST(PlantNoise, SameSeedSameRunOtherSeedOtherRun) {
  const auto a = run_le(11, 0, 150), b = run_le(11, 0, 150), c = run_le(12, 0, 150);
  EXPECT_EQ(a, b);  // bit for bit
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace stc::sim

namespace stc::sim {
namespace {

TEST(PlantNoise, LookingDoesNotChangeTheRun) {
  // truth() evaluates the right-hand side for its diagnostics; that must not perturb the trajectory (the
  // boundary's warm-started Newton solve). A run observed every sample equals one observed at the end only.
  auto final_x = [](bool observe_every_sample) {
    Plant plant(noisy(3));
    plant.reset(19.0);
    double sum = 0.0;
    for (int k = 0; k < 300; ++k) {
      plant.step(19.0);
      if (observe_every_sample) sum += plant.flow().truth().x_le_in;
    }
    (void)sum;
    return plant.flow().snapshot().y;
  };
  EXPECT_EQ(final_x(true), final_x(false));
}

}  // namespace
}  // namespace stc::sim
