// Bad arguments are refused with an InputError that names the parameter — never a NaN.
#include <gtest/gtest.h>

#include "tests/common/expect_input_error.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"
#include "sim/gas/reynolds.hpp"
#include "sim/gas/viscosity.hpp"

namespace stc::sim::gas {
namespace {

using stc::testing::expect_input_error;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Errors, MachOutOfRange) {
  for (double m : {0.0, -1.0, kNaN, kInf, 101.0}) {
    expect_input_error([&] { p_p0(m); }, "mach");
    expect_input_error([&] { a_astar(m); }, "mach");
    expect_input_error([&] { fanno(m); }, "mach");
  }
  for (double m : {0.5, 1.0, kNaN}) expect_input_error([&] { normal_shock(m); }, "mach");
}

TEST(Errors, GammaOutOfRange) {
  for (double g : {1.0, 0.9, -1.4, kNaN, 2.0})
    expect_input_error([&] { p_p0(1.8, g); }, "gamma");
}

TEST(Errors, InverseDomains) {
  expect_input_error([] { mach_from_fanno_4fl_d(0.9, Branch::supersonic); }, "fanno_4fl_d");
  expect_input_error([] { mach_from_fanno_4fl_d(-0.1, Branch::subsonic); }, "fanno_4fl_d");
  expect_input_error([] { mach_from_a_astar(0.99, Branch::supersonic); }, "a_astar");
  expect_input_error([] { mach_from_p_p0(1.5); }, "p_p0");
  expect_input_error([] { mach_from_p_p0(0.0); }, "p_p0");
  expect_input_error([] { mach1_from_m2(1.2); }, "m2");
  expect_input_error([] { mach1_from_p2_p1(0.9); }, "p2_p1");
  expect_input_error([] { mach1_from_p02_p01(1.0); }, "p02_p01");
  expect_input_error([] { mach1_from_rho2_rho1(6.0); }, "rho2_rho1");  // ≥ (γ+1)/(γ−1)
  expect_input_error([] { mach_from_t_tstar(1.3); }, "t_tstar");
  expect_input_error([] { mach_from_p0_p0star(0.5, Branch::subsonic); }, "p0_p0star");
}

TEST(Errors, ReynoldsArguments) {
  expect_input_error([] { unit_reynolds(-1.0, 520.0, 4.0); }, "p0_psia");
  expect_input_error([] { unit_reynolds(24.0, 0.0, 4.0); }, "t0_R");
  expect_input_error([] { unit_reynolds(24.0, 520.0, 25.0); }, "ps_psia");
  expect_input_error([] { sutherland_viscosity_pa_s(-3.0); }, "t_K");
}

}  // namespace
}  // namespace stc::sim::gas
