// Verification of the captured quasi-1D solver against analytic solutions.
// Each case marches the transient to a steady state with the same convergence test as `stc plant steady`.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/flow/captured_flow.hpp"
#include "sim/flow/geometry.hpp"
#include "sim/flow/steady.hpp"
#include "sim/flow/tare_profile.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"

namespace stc::sim {
namespace {

constexpr double kP0 = 23.64, kT0 = 520.0;

FlowConfig base_config() {
  FlowConfig c;
  c.dispersion.enabled = false;
  c.friction.cf_constant = true;
  return c;
}

/// Runs the ramp-down (tare) flow to its steady state.
SteadyResult settle_tare(CapturedFlow& flow, ConstantInputs& in) {
  return static_map(flow, in, {kP0, kT0}, {0.0}).front();
}

TEST(Verification, TareMatchesFannoAtEveryStation) {
  // Friction on at a fixed C_f, dispersion and ramp off: p/P0 is the Fanno solution from the nozzle-exit
  // Mach number (docs/physics.md §3 table). Tolerance: 0.5 % (the verification target).
  FlowConfig c = base_config();
  c.friction.cf_ref = 0.0025;
  CapturedFlow flow(c);
  ConstantInputs in(0.0, kP0);
  const auto res = settle_tare(flow, in);
  ASSERT_TRUE(res.converged);
  EXPECT_FALSE(res.truth.formed);
  for (std::size_t s = 0; s < kStations; ++s) {
    const double want = tare_p_over_p0(c, 0.0025, kStationX_in[s]);
    const double got = res.truth.p_station_psia[s] / res.truth.p0_psia;
    EXPECT_NEAR(got / want, 1.0, 0.005) << "station " << s + 1 << " at " << kStationX_in[s] << " in";
  }
  // The docs/physics.md §3 table for C_f = 0.0025 (x = 5, 10, 15 in: 0.1823, 0.1909, 0.1999), an independent check
  // of tare_p_over_p0 itself (the table's 4 digits: ±0.00005, plus the nozzle exit's M 1.80003 vs 1.8).
  EXPECT_NEAR(tare_p_over_p0(c, 0.0025, 5.0), 0.1823, 1.5e-4);
  EXPECT_NEAR(tare_p_over_p0(c, 0.0025, 10.0), 0.1909, 1.5e-4);
  EXPECT_NEAR(tare_p_over_p0(c, 0.0025, 15.0), 0.1999, 1.5e-4);
}

TEST(Verification, FrictionlessNozzleIsIsentropic) {
  // Without friction the total pressure and total temperature hold through the nozzle within 0.2 %, and the
  // static pressure follows the isentropic p/p0(M(A/A*)) away from the throat (where the sonic point's
  // position makes the discrete solution differ by a fraction of a cell).
  FlowConfig c = base_config();
  c.friction.enabled = false;
  CapturedFlow flow(c);
  ConstantInputs in(0.0, kP0);
  const auto res = settle_tare(flow, in);
  ASSERT_TRUE(res.converged);
  const auto pr = flow.profile();
  const double g = c.gamma;
  const double p0 = res.truth.p0_psia;
  const double t0_K = units::rankine_to_kelvin(kT0);
  for (std::size_t i = 0; i < pr.x_in.size(); ++i) {
    if (pr.x_in[i] > 0.0) break;
    const double m = pr.mach[i];
    const double p0_local = pr.p_psia[i] / gas::p_p0(m, g);
    const double t_K = units::pa_to_psi(0) + pr.p_psia[i] * units::kPascalPerPsi / (pr.rho_kg_m3[i] * units::kRAir_J_kgK);
    EXPECT_NEAR(p0_local / p0, 1.0, 0.002) << "x = " << pr.x_in[i];
    EXPECT_NEAR(t_K / gas::t_t0(m, g) / t0_K, 1.0, 0.002) << "x = " << pr.x_in[i];
    if (std::fabs(pr.x_in[i] - c.geometry.x_throat_in) > 0.3) {
      const double want = tare_p_over_p0(c, 0.0, pr.x_in[i]);
      EXPECT_NEAR(pr.p_psia[i] / p0 / want, 1.0, 0.002) << "x = " << pr.x_in[i];
    }
  }
  // The choked mass flow: Γ P0 A*/√(R T0), Γ = 0.6847 (docs/physics.md §9), within 0.2 %.
  const double a_star = units::in2_to_m2(c.geometry.throat_area_ratio * c.geometry.width_in * c.geometry.height_in);
  const double mdot = gas::mass_flow_parameter(1.0) * units::psi_to_pa(p0) * a_star / std::sqrt(units::kRAir_J_kgK * t0_K);
  EXPECT_NEAR(res.truth.mdot_in_kg_s / mdot, 1.0, 0.002);
  EXPECT_NEAR(res.truth.mdot_out_kg_s / res.truth.mdot_in_kg_s, 1.0, 0.001);
}

TEST(Verification, NormalShockInDivergingNozzleSitsWhereAnalysisPutsIt) {
  // Frictionless, no dispersion, an exit pressure imposed at the end of the constant-area duct: the shock
  // stands in the nozzle's diverging part where (p_e/p01)(A_e/A*1) = p_p0(M_e)·(A/A*)(M_e) fixes M_e, then
  // p02/p01 = (p_e/p01)/p_p0(M_e) fixes the shock Mach number and A(x_s)/A*1 = (A/A*)(M1) its position.
  FlowConfig c = base_config();
  c.friction.enabled = false;
  CapturedFlow flow(c);
  ConstantInputs in(0.0, kP0);
  settle_tare(flow, in);
  const double g = c.gamma;
  const double pe_over_p01 = 0.75;
  flow.impose_exit_pressure(pe_over_p01 * flow.truth().p0_psia);
  const auto res = run_to_steady(flow);
  ASSERT_TRUE(res.converged);
  const double p0 = res.truth.p0_psia;
  ASSERT_NEAR(flow.profile().p_psia.back() / p0, pe_over_p01, 0.01);

  const double ae_over_astar1 = 1.0 / c.geometry.throat_area_ratio;
  const double target = pe_over_p01 * ae_over_astar1;  // = p_p0(M_e) (A/A*)(M_e), subsonic M_e
  double lo = 1e-3, hi = 1.0;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (lo + hi);
    (gas::p_p0(m, g) * gas::a_astar(m, g) > target ? lo : hi) = m;
  }
  const double m_e = 0.5 * (lo + hi);
  const double m1 = gas::mach1_from_p02_p01(pe_over_p01 / gas::p_p0(m_e, g), g);
  const double area_ratio = gas::a_astar(m1, g) * c.geometry.throat_area_ratio;  // A(x_s)/A_T
  // Invert the nozzle contour on its diverging part.
  double xl = c.geometry.x_throat_in, xr = 0.0;
  for (int it = 0; it < 200; ++it) {
    const double xm = 0.5 * (xl + xr);
    (nozzle_area_ratio(c.geometry, xm) < area_ratio ? xl : xr) = xm;
  }
  const double x_shock = 0.5 * (xl + xr);
  ASSERT_GT(x_shock, c.geometry.x_throat_in);
  ASSERT_LT(x_shock, 0.0);
  // One cell: the width of the diverging nozzle's cells (a uniform block).
  const Geometry geo(c);
  const double dx_in = geo.x_in(geo.dx()[static_cast<std::size_t>(geo.throat_face())]);
  EXPECT_NEAR(res.truth.x_le_in, x_shock, dx_in) << "analytic M1 " << m1;
  EXPECT_NEAR(res.truth.mdot_out_kg_s / res.truth.mdot_in_kg_s, 1.0, 0.001);
}

TEST(Verification, MassBalanceAtRampSteadyState) {
  // With the ramp up (choked compact boundary, friction and dispersion on): mass in = out within 0.1 %.
  FlowConfig c;
  CapturedFlow flow(c);
  ConstantInputs in(0.0, kP0);
  const auto res = static_map(flow, in, {kP0, kT0}, {18.0}).front();
  ASSERT_TRUE(res.converged);
  EXPECT_TRUE(res.truth.formed);
  EXPECT_GT(res.truth.x_le_in, 1.0);
  EXPECT_LT(res.truth.x_le_in, 20.0);
  EXPECT_NEAR(res.truth.mdot_out_kg_s / res.truth.mdot_in_kg_s, 1.0, 0.001);
}

}  // namespace
}  // namespace stc::sim
