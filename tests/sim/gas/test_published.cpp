// Gas-dynamics values against published tables: NACA Report 1135 (Ames Research Staff, 1953) for γ = 1.4,
// quoted to 5 significant digits, and the M 1.8 values of docs/reference.md. Tolerance: half a unit of the last
// published digit (the tables are correctly rounded), i.e. 5e-6 relative on 5-digit entries.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"

namespace stc::sim::gas {
namespace {

// |computed − table| within half a unit in the table's last digit.
void expect_table(double computed, double table, double last_digit) {
  EXPECT_NEAR(computed, table, 0.5 * last_digit) << "table value " << table;
}

TEST(PublishedValues, Mach1p8FromReference) {
  expect_table(a_astar(1.8), 1.43898, 1e-5);
  expect_table(p_p0(1.8), 0.17404, 1e-5);
  expect_table(t_t0(1.8), 0.6068, 1e-4);
  const auto s = normal_shock(1.8);
  expect_table(s.p2_p1, 3.6133, 1e-4);
  expect_table(s.m2, 0.61650, 1e-5);
  expect_table(s.p02_p01, 0.81268, 1e-5);
  expect_table(s.rho2_rho1, 2.359, 1e-3);
  expect_table(fanno_4fl_d(1.8), 0.24189, 1e-5);
  // A*/A of the nozzle (docs/reference.md: 0.6949) and the choked mass-flow coefficient 0.6847 (docs/physics.md §9).
  expect_table(1.0 / a_astar(1.8), 0.6949, 1e-4);
  expect_table(mass_flow_parameter(1.0), 0.6847, 1e-4);
}

struct IsentropicRow { double m, p_p0, t_t0, rho_rho0, a_astar; };
// NACA 1135 Table I (γ = 1.4).
constexpr IsentropicRow kIsentropic[] = {
    {0.5, 0.84302, 0.95238, 0.88517, 1.3398},
    {2.0, 0.12780, 0.55556, 0.23005, 1.6875},
    {3.0, 0.027224, 0.35714, 0.076226, 4.2346},
};

TEST(PublishedValues, IsentropicNaca1135) {
  for (const auto& r : kIsentropic) {
    SCOPED_TRACE(r.m);
    expect_table(p_p0(r.m), r.p_p0, r.p_p0 < 0.1 ? 1e-6 : 1e-5);
    expect_table(t_t0(r.m), r.t_t0, 1e-5);
    expect_table(rho_rho0(r.m), r.rho_rho0, r.rho_rho0 < 0.1 ? 1e-6 : 1e-5);
    expect_table(a_astar(r.m), r.a_astar, 1e-4);
  }
}

TEST(PublishedValues, NormalShockNaca1135) {
  // NACA 1135 Table II (γ = 1.4): M1, M2, p2/p1, ρ2/ρ1, T2/T1, p02/p01.
  struct Row { double m1, m2, p, rho, t, p0; };
  constexpr Row rows[] = {
      {2.0, 0.57735, 4.5000, 2.6667, 1.6875, 0.72087},
      {3.0, 0.47519, 10.333, 3.8571, 2.6790, 0.32834},
  };
  for (const auto& r : rows) {
    SCOPED_TRACE(r.m1);
    const auto s = normal_shock(r.m1);
    expect_table(s.m2, r.m2, 1e-5);
    expect_table(s.p2_p1, r.p, r.p > 10 ? 1e-3 : 1e-4);
    expect_table(s.rho2_rho1, r.rho, 1e-4);
    expect_table(s.t2_t1, r.t, 1e-4);
    expect_table(s.p02_p01, r.p0, 1e-5);
  }
}

TEST(PublishedValues, FannoStandardTables) {
  // Fanno tables (γ = 1.4; Anderson, Modern Compressible Flow, Table A.4): M, 4fL*/D, p/p*, T/T*, p0/p0*.
  struct Row { double m, f, p, t, p0; };
  constexpr Row rows[] = {
      {0.5, 1.0691, 2.1381, 1.1429, 1.3398},
      {2.0, 0.30500, 0.40825, 0.66667, 1.6875},
      {3.0, 0.52216, 0.21822, 0.42857, 4.2346},
  };
  for (const auto& r : rows) {
    SCOPED_TRACE(r.m);
    const auto f = fanno(r.m);
    expect_table(f.fanno_4fl_d, r.f, r.f > 1 ? 1e-4 : 1e-5);
    expect_table(f.p_pstar, r.p, r.p > 1 ? 1e-4 : 1e-5);
    expect_table(f.t_tstar, r.t, r.t > 1 ? 1e-4 : 1e-5);
    expect_table(f.p0_p0star, r.p0, 1e-4);
  }
}

TEST(PublishedValues, FannoSupersonicLimit) {
  // −1/γ + (γ+1)/(2γ) ln((γ+1)/(γ−1)) for γ = 1.4: 0.821508...
  EXPECT_NEAR(fanno_4fl_d_supersonic_limit(), -1.0 / 1.4 + 2.4 / 2.8 * std::log(6.0), 1e-15);
  EXPECT_NEAR(fanno_4fl_d_supersonic_limit(), 0.82151, 5e-6);
  EXPECT_LT(fanno_4fl_d(100.0), fanno_4fl_d_supersonic_limit());
}

}  // namespace
}  // namespace stc::sim::gas
