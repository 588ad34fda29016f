// The unit Reynolds number of Appendix A with the gas-constant erratum fixed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"
#include "sim/gas/reynolds.hpp"
#include "sim/gas/viscosity.hpp"

namespace stc::sim::gas {
namespace {

TEST(Sutherland, ReferencePointAndStandardAir) {
  // At T_ref the law returns μ_ref: 1.2e−5 lbm/(ft·s) = 1.78579e−5 Pa·s.
  EXPECT_NEAR(sutherland_viscosity_pa_s(units::rankine_to_kelvin(518.69)), 1.785788e-5, 1e-10);
  // Air at 300 K: 1.846e−5 Pa·s (Incropera Table A.4, 184.6e−7), within the law's ±1 %.
  EXPECT_NEAR(sutherland_viscosity_pa_s(300.0), 1.846e-5, 0.01 * 1.846e-5);
}

TEST(Reynolds, AppendixAWithCorrectGasConstant) {
  // docs/reference.md: P0 24.45 psia, T0 520 °R, isentropic Ps of M 1.8 → Re ≈ 7.2e6/ft.
  const auto re = unit_reynolds_isentropic(24.45, 520.0);
  EXPECT_NEAR(re.mach, 1.8, 1e-12);
  EXPECT_NEAR(re.re_per_ft, 7.2e6, 0.05e6);
  // Independent hand evaluation in English units (Eq A.4–A.9, R = 53.35 ft·lbf/(lbm·°R), g_c = 32.174):
  const double t = 520.0 / (1.0 + 0.2 * 1.8 * 1.8);                    // °R
  const double a = std::sqrt(1.4 * 53.35 * t * 32.174);                // ft/s
  const double ps = 24.45 * 0.17404028036546973 * 144.0;              // lbf/ft²
  const double rho = ps / (53.35 * t);                                 // lbm/ft³
  const double mu = 1.2e-5 * std::pow(t / 518.69, 1.5) * (518.69 + 198.72) / (t + 198.72);
  const double re_hand = rho * 1.8 * a / mu;                           // per ft
  // 287.05 J/(kg·K) vs 53.35 ft·lbf/(lbm·°R) = 287.06: the two differ by 3e−5 relative.
  EXPECT_NEAR(re.re_per_ft, re_hand, 1e-4 * re_hand);
}

TEST(Reynolds, MeasuredStaticPressure) {
  // A measured Ps above the isentropic value means a lower Mach number.
  const auto re = unit_reynolds(24.45, 520.0, 4.6);
  EXPECT_LT(re.mach, 1.8);
  EXPECT_GT(re.re_per_ft, 0.0);
}

}  // namespace
}  // namespace stc::sim::gas
