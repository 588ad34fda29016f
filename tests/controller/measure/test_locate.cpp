// The location rules of App B / H on hand-computed numbers.
#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "controller/measure/locate.hpp"

namespace stc::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const auto& X = kRigStationX_in;

std::array<std::size_t, kStations> all_active(std::size_t& n, StationMask skip = 0) {
  std::array<std::size_t, kStations> a{};
  n = active_stations(kAllStations, skip, a);
  return a;
}

TEST(FirstCrossing, InterpolatesBetweenTheBracketingStations) {
  std::array<double, kStations> v{};
  v.fill(1.0);
  for (std::size_t i = 6; i < kStations; ++i) v[i] = 3.0;
  v[5] = 1.2;  // station 6 at 8.506 in, station 7 at 9.694 in
  std::size_t n;
  const auto act = all_active(n);
  const Located r = first_crossing(v, X, act, n, 1.5, EdgeRule{});
  // (1.5 − 1.2) / (3 − 1.2) = 1/6 of the way from 8.506 to 9.694.
  EXPECT_NEAR(r.x_in, 8.506 + 1.188 / 6.0, 1e-12);
  EXPECT_EQ(r.flags, kLeOk);
}

TEST(FirstCrossing, EdgeRulesOfAppendixH) {
  std::array<double, kStations> v{};
  v.fill(1.0);
  std::size_t n;
  const auto act = all_active(n);
  // No station reaches the level → 0 (H.1: isempty(I25) → 0).
  Located r = first_crossing(v, X, act, n, 1.25, EdgeRule{});
  EXPECT_EQ(r.x_in, 0.0);
  EXPECT_EQ(r.flags, kLeNoCrossing);
  // The first station already does → 24 (H.1: min(I25) == 1 → 24).
  v.fill(2.0);
  r = first_crossing(v, X, act, n, 1.25, EdgeRule{});
  EXPECT_EQ(r.x_in, 24.0);
  EXPECT_EQ(r.flags, kLeFirstStation);
  // Equality counts as reaching (find(v >= level)).
  v.fill(1.0);
  v[3] = 1.25;
  r = first_crossing(v, X, act, n, 1.25, EdgeRule{});
  EXPECT_NEAR(r.x_in, X[3], 1e-12);
  // The values are configurable.
  v.fill(1.0);
  r = first_crossing(v, X, act, n, 1.25, EdgeRule{30.0, -1.0});
  EXPECT_EQ(r.x_in, 30.0);
  v.fill(2.0);
  r = first_crossing(v, X, act, n, 1.25, EdgeRule{30.0, -1.0});
  EXPECT_EQ(r.x_in, -1.0);
}

TEST(FirstCrossing, ASkippedStationIsNeitherUsedNorInterpolatedThrough) {
  std::array<double, kStations> v{};
  v.fill(1.0);
  v[4] = 1.1;   // station 5, 7.318 in
  v[5] = kNaN;  // station 6: failed
  v[6] = 2.0;   // station 7, 9.694 in
  for (std::size_t i = 7; i < kStations; ++i) v[i] = 2.0;
  std::size_t n;
  const auto act = all_active(n, 1u << 5);
  EXPECT_EQ(n, 13u);
  const Located r = first_crossing(v, X, act, n, 1.5, EdgeRule{});
  // Between stations 5 and 7: (1.5 − 1.1) / (2 − 1.1) of 2.376 in.
  EXPECT_NEAR(r.x_in, 7.318 + 2.376 * 0.4 / 0.9, 1e-12);
  // A failed first station makes station 2 the first: its crossing is the edge rule.
  v.fill(2.0);
  v[0] = kNaN;
  const auto act2 = all_active(n, 1u << 0);
  EXPECT_EQ(first_crossing(v, X, act2, n, 1.5, EdgeRule{}).flags, kLeFirstStation);
}

TEST(SigmaLocate, EveryBranchOfAppendixH3) {
  const SigmaParams p;  // 5, 18, σ_Des 18
  const EdgeRule e;
  std::size_t n;
  const auto act = all_active(n);
  std::array<double, kStations> s{};
  s.fill(1.0);
  SigmaState st{kNaN, kNaN};

  // No ratio ≥ 5 and no previous pair: 0 (H.3's x1, x2 start at 0), held.
  s[6] = 3.0;
  Located r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_EQ(r.x_in, 0.0);
  EXPECT_TRUE(r.flags & kLeHeld);

  // Assumption 1: the maximum ≥ 18 → its station (station 7, 9.694 in).
  s[6] = 20.0;
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_NEAR(r.x_in, X[6], 1e-12);
  EXPECT_EQ(r.flags, kLeOk);

  // Assumption 2: 5 ≤ max < 18, Eq 4.10–4.12 through (x0, σ0) = (8.506, 1), (x1, σ1) = (9.694, 10):
  // slope = 9 / 1.188, x = x1 + (18 − 10) / slope = 9.694 + 8 · 1.188 / 9 = 10.750 < x2 = 10.882.
  s[6] = 10.0;
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_NEAR(r.x_in, 9.694 + 8.0 * 1.188 / 9.0, 1e-12);
  EXPECT_EQ(r.flags, kLeProjected);

  // … capped at x2 (H.3: min([xProjection x2])): σ0 = 4 → slope 6 / 1.188, projection 9.694 + 1.584 > 10.882.
  s[5] = 4.0;
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_NEAR(r.x_in, X[7], 1e-12);
  EXPECT_EQ(r.flags, kLeProjected | kLeCapped);

  // Equal maxima: the first one counts (MATLAB's max).
  s.fill(1.0);
  s[4] = 10.0;
  s[8] = 10.0;
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_NEAR(r.x_in, X[4] + 8.0 * 1.188 / 9.0, 1e-12);

  // Assumption 3: nothing ≥ 5 → the midpoint of the previous (x1, x2) = (7.318, 8.506).
  s.fill(1.0);
  s[9] = 4.9;
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_NEAR(r.x_in, 0.5 * (X[4] + X[5]), 1e-12);
  EXPECT_TRUE(r.flags & kLeHeld);
  // … and the pair carries over.
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_NEAR(r.x_in, 0.5 * (X[4] + X[5]), 1e-12);

  // The maximum at the first station → 0, at the last → 24 (H.3).
  s.fill(0.5);
  s[0] = 1.0;
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_EQ(r.x_in, 0.0);
  EXPECT_EQ(r.flags, kLeFirstStation);
  s.fill(1.0);
  s[13] = 30.0;
  r = sigma_locate(s, X, act, n, p, e, st);
  EXPECT_EQ(r.x_in, 24.0);
  EXPECT_EQ(r.flags, kLeLastStation);
}

TEST(PsdLocate, SplitMeanAndInterpolation) {
  const EdgeRule e;
  std::size_t n;
  const auto act = all_active(n);
  std::array<double, kStations> psi{};
  // Upstream (< 0.1): 0.02, 0.03, 0.04, 0.03 (mean 0.03); downstream from station 5: 0.2, 0.5, 0.9, …
  const std::array<double, kStations> v = {0.02, 0.03, 0.04, 0.03, 0.2, 0.5, 0.9, 0.9, 0.8, 0.9, 0.9, 0.9, 0.9, 0.9};
  psi = v;
  // ξ = 0.25: target 0.03 + 0.25 (0.9 − 0.03) = 0.2475, between station 5 (0.2) and 6 (0.5):
  // x = 7.318 + 1.188 · 0.0475 / 0.3.
  Located r = psd_locate(psi, X, act, n, 0.1, 0.25, e);
  EXPECT_NEAR(r.x_in, 7.318 + 1.188 * 0.0475 / 0.3, 1e-12);
  EXPECT_EQ(r.flags, kLeOk);
  // ξ = 0.5: 0.465, between station 5 and 6 again; ξ = 0.75: 0.6825, between 6 (0.5) and 7 (0.9).
  r = psd_locate(psi, X, act, n, 0.1, 0.75, e);
  EXPECT_NEAR(r.x_in, 8.506 + 1.188 * 0.1825 / 0.4, 1e-12);
  // All below the split: no shock → 0; all above: → 24 (H.4's comments; its code swaps the two).
  psi.fill(0.05);
  r = psd_locate(psi, X, act, n, 0.1, 0.25, e);
  EXPECT_EQ(r.x_in, 0.0);
  EXPECT_EQ(r.flags, kLeNoCrossing);
  psi.fill(0.5);
  psi[3] = 0.6;
  r = psd_locate(psi, X, act, n, 0.1, 0.25, e);
  EXPECT_EQ(r.x_in, 24.0);
  EXPECT_EQ(r.flags, kLeFirstStation);
}

}  // namespace
}  // namespace stc::control
