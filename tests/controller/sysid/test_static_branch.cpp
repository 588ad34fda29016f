// The control nonlinearity from a steady static map: the monotone branch, its ends, the forward and inverse
// fits, on an analytic map x = 20 − ½ (φ − 11)² whose branch and crossing are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controller/sysid/static_branch.hpp"
#include "core/error.hpp"

namespace stc::control {
namespace {

double map_in(double phi) { return 20.0 - 0.5 * (phi - 11.0) * (phi - 11.0); }

TEST(StaticBranch, TheBranchRunsFromTheMaximumToTheXMinCrossing) {
  std::vector<double> phi, x;
  for (double p = 9.0; p <= 21.0 + 1e-9; p += 0.25) {
    phi.push_back(p);
    x.push_back(map_in(p));
  }
  const StaticBranchFit f = fit_static_branch(phi, x, 2.5);
  EXPECT_DOUBLE_EQ(f.phi_lo_deg, 11.0);  // the maximum, a grid point
  EXPECT_DOUBLE_EQ(f.x_hi_in, 20.0);
  // x = 2.5 at φ = 11 + √35 = 16.9161; linear interpolation on a 0.25° grid errs by at most
  // h²/8 · |x''| / |x'| = 0.0078 · 1 / 5.9 ≈ 0.0013°.
  EXPECT_NEAR(f.phi_hi_deg, 11.0 + std::sqrt(35.0), 0.002);
  EXPECT_NEAR(f.phi_hi_deg, 16.914893617021278, 1e-12);  // the interpolation itself
  EXPECT_DOUBLE_EQ(f.x_lo_in, 2.5);
  // The map is a quadratic: the cubic forward fit reproduces it (the interpolated end point is off the parabola
  // by the same ≤ 0.0013° · 5.9 in/° ≈ 0.008 in, which the least squares spread over the branch).
  for (double p = 11.0; p <= 16.9; p += 0.1) EXPECT_NEAR(f.forward.polynomial(p), map_in(p), 0.01) << p;
  // The inverse is regressed separately (x → φ, Eq 5.20–5.23). φ = 11 + √(2(20 − x)) is not a cubic, so
  // both fits are checked against numpy.polyfit on the same 25 branch points (the end point interpolated as
  // above): ascending coefficients, to 1e-9 relative (the scaled-variable fit and the raw Vandermonde one
  // differ by rounding only).
  const std::vector<double> np_fwd{-4.0212472321041488e+01, 1.0934905522892151e+01, -4.9512789975773830e-01,
                                   -1.2055711768191530e-04};
  const std::vector<double> np_inv{1.8075701470627262e+01, -5.0215358179318825e-01, 4.0194520386477285e-02,
                                   -1.5807967102625053e-03};
  ASSERT_EQ(f.points, 25u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(f.forward.polynomial.coefficients()[i], np_fwd[i], 1e-9 * std::abs(np_fwd[0])) << i;
    EXPECT_NEAR(f.inverse.polynomial.coefficients()[i], np_inv[i], 1e-9 * std::abs(np_inv[0])) << i;
  }
}

TEST(StaticBranch, ABumpOnTheBranchIsAnError) {
  std::vector<double> phi{11, 12, 13, 14, 15, 16, 17}, x{18, 17, 16, 16.5, 14, 12, 10};
  EXPECT_THROW(fit_static_branch(phi, x, 2.5), InputError);
  std::vector<double> few_phi{11, 12, 13}, few_x{18, 10, 1};
  EXPECT_THROW(fit_static_branch(few_phi, few_x, 2.5), InputError);
}

}  // namespace
}  // namespace stc::control
