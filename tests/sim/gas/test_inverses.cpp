// Every inverse round-trips to 1e-10 on both branches. Mach numbers are kept away from M = 1 for the
// quantities that are stationary there (A/A*, 4fL*/D and p0/p0* have zero slope at M = 1, so M is only
// determined to √ε of the value): there the round trip is asserted on the value instead.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"

namespace stc::sim::gas {
namespace {

constexpr double kTol = 1e-10;
const std::vector<double> kGammas = {1.1, 1.3, 1.4, 5.0 / 3.0};
const std::vector<double> kSubsonic = {0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97};
const std::vector<double> kSupersonic = {1.03, 1.2, 1.8, 2.5, 4.0, 10.0, 50.0};

void expect_rel(double a, double b) { EXPECT_NEAR(a, b, kTol * std::fabs(b)); }

TEST(Inverses, IsentropicMonotone) {
  for (double g : kGammas)
    for (const auto* set : {&kSubsonic, &kSupersonic})
      for (double m : *set) {
        SCOPED_TRACE(testing::Message() << "gamma " << g << " M " << m);
        expect_rel(mach_from_p_p0(p_p0(m, g), g), m);
        expect_rel(mach_from_t_t0(t_t0(m, g), g), m);
        expect_rel(mach_from_rho_rho0(rho_rho0(m, g), g), m);
      }
}

TEST(Inverses, AreaRatioBothBranches) {
  for (double g : kGammas) {
    for (double m : kSubsonic) expect_rel(mach_from_a_astar(a_astar(m, g), Branch::subsonic, g), m);
    for (double m : kSupersonic)
      expect_rel(mach_from_a_astar(a_astar(m, g), Branch::supersonic, g), m);
    // The same ratio gives one Mach number on each side of 1.
    for (double ratio : {1.0 + 1e-9, 1.001, 1.43898, 5.0, 100.0}) {
      const double sub = mach_from_a_astar(ratio, Branch::subsonic, g);
      const double sup = mach_from_a_astar(ratio, Branch::supersonic, g);
      EXPECT_LE(sub, 1.0);
      EXPECT_GE(sup, 1.0);
      expect_rel(a_astar(sub, g), ratio);
      expect_rel(a_astar(sup, g), ratio);
    }
  }
  EXPECT_EQ(mach_from_a_astar(1.0, Branch::supersonic), 1.0);
}

TEST(Inverses, NormalShockEveryQuantity) {
  for (double g : kGammas)
    for (double m : kSupersonic) {
      SCOPED_TRACE(testing::Message() << "gamma " << g << " M " << m);
      const auto s = normal_shock(m, g);
      expect_rel(mach1_from_m2(s.m2, g), m);
      expect_rel(mach1_from_p2_p1(s.p2_p1, g), m);
      expect_rel(mach1_from_rho2_rho1(s.rho2_rho1, g), m);
      expect_rel(mach1_from_t2_t1(s.t2_t1, g), m);
      expect_rel(mach1_from_p02_p01(s.p02_p01, g), m);
    }
}

TEST(Inverses, FannoBothBranches) {
  for (double g : kGammas) {
    for (const auto& [set, branch] :
         {std::pair{&kSubsonic, Branch::subsonic}, std::pair{&kSupersonic, Branch::supersonic}})
      for (double m : *set) {
        SCOPED_TRACE(testing::Message() << "gamma " << g << " M " << m);
        const auto f = fanno(m, g);
        expect_rel(mach_from_fanno_4fl_d(f.fanno_4fl_d, branch, g), m);
        expect_rel(mach_from_p0_p0star(f.p0_p0star, branch, g), m);
        expect_rel(mach_from_p_pstar(f.p_pstar, g), m);
        expect_rel(mach_from_t_tstar(f.t_tstar, g), m);
      }
    // One 4fL*/D below the supersonic limit has a Mach number on each branch.
    for (double v : {1e-6, 0.05, 0.24189, 0.5 * fanno_4fl_d_supersonic_limit(g)}) {
      const double sub = mach_from_fanno_4fl_d(v, Branch::subsonic, g);
      const double sup = mach_from_fanno_4fl_d(v, Branch::supersonic, g);
      EXPECT_LT(sub, 1.0);
      EXPECT_GT(sup, 1.0);
      expect_rel(fanno_4fl_d(sub, g), v);
      expect_rel(fanno_4fl_d(sup, g), v);
    }
  }
}

TEST(Inverses, SupersonicFannoM1p8) {
  EXPECT_NEAR(mach_from_fanno_4fl_d(0.24189, Branch::supersonic), 1.8, 5e-5);
}

}  // namespace
}  // namespace stc::sim::gas
