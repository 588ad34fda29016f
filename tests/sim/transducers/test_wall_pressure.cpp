// The wall pressure under the interaction (sim/transducers/wall_pressure.hpp) against closed forms of the
// two-sided exponential kernel: a jump, a ramp, a constant, and the limit ℓ → 0.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/flow/interpolate.hpp"
#include "sim/transducers/wall_pressure.hpp"

namespace stc::sim {
namespace {

TEST(WallPressure, AJumpIsSpreadBothWaysAsTheKernelSays) {
  // p = 1 up to 10 in, 3 after (the repeated node is the jump): the convolution with e^{−|s|/ℓ}/(2ℓ) is
  // 1 + 2·½e^{−(10−x)/ℓ} ahead of the jump and 3 − 2·½e^{−(x−10)/ℓ} behind it; 2 at the jump itself.
  const std::vector<double> x = {0.0, 5.0, 10.0, 10.0, 15.0, 24.0};
  const std::vector<double> p = {1.0, 1.0, 1.0, 3.0, 3.0, 3.0};
  const double ell = 0.4;
  for (double at : {8.0, 9.0, 9.7, 9.99, 10.0, 10.01, 10.3, 11.0, 12.5}) {
    const double want = at < 10.0 ? 1.0 + std::exp(-(10.0 - at) / ell) : 3.0 - std::exp(-(at - 10.0) / ell);
    EXPECT_NEAR(wall_pressure(x, p, at, ell), want, 1e-8) << at;  // the kernel is cut at 20 ℓ (e^{-20})
  }
  // The midpoint stays at the core jump: a 50 % level reads the same position.
  EXPECT_NEAR(wall_pressure(x, p, 10.0, ell), 2.0, 1e-12);
}

TEST(WallPressure, ARampAndAConstantAreUnchangedAwayFromTheEnds) {
  // A symmetric kernel reproduces linear functions exactly; the ends hold their values, so near them a ramp
  // is bent (the flow's profile is flat there in practice).
  const std::vector<double> x = {0.0, 14.0, 19.0, 40.0};
  const std::vector<double> ramp = {2.0, 9.0, 11.5, 22.0};  // slope 0.5 in every segment
  const std::vector<double> flat = {5.0, 5.0, 5.0, 5.0};
  for (double at : {12.0, 14.0, 19.0, 26.0}) {  // ≥ 24 ℓ from either end: their bend is below 1e-9
    EXPECT_NEAR(wall_pressure(x, ramp, at, 0.5), 2.0 + 0.5 * at, 1e-8) << at;
    EXPECT_NEAR(wall_pressure(x, flat, at, 0.5), 5.0, 1e-12) << at;
  }
  // Beyond the ends: the end values (a held profile).
  EXPECT_NEAR(wall_pressure(x, flat, -3.0, 0.5), 5.0, 1e-12);
  EXPECT_NEAR(wall_pressure(x, flat, 43.0, 0.5), 5.0, 1e-12);
  // A ramp held at its end values: at the first node the held side contributes its value, so the wall reads
  // the end value plus half the ramp's ℓ-weighted rise, 2 + ½·0.5·0.5.
  EXPECT_NEAR(wall_pressure(x, ramp, 0.0, 0.5), 2.0 + 0.5 * 0.5 * 0.5, 1e-8);
}

TEST(WallPressure, NoInteractionLengthIsTheCoreProfile) {
  const std::vector<double> x = {0.0, 10.0, 10.0, 20.0};
  const std::vector<double> p = {1.0, 1.2, 3.0, 3.5};
  for (double at : {0.0, 3.3, 9.9, 10.5, 19.0, 25.0})
    EXPECT_EQ(wall_pressure(x, p, at, 0.0), interpolate_linear(x, p, at)) << at;
  // A short length converges to it away from the jump (error of order ℓ² times the curvature: none here).
  EXPECT_NEAR(wall_pressure(x, p, 15.0, 1e-3), interpolate_linear(x, p, 15.0), 1e-9);
}

}  // namespace
}  // namespace stc::sim
