// The LE locator on synthetic captured jumps whose position is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/flow/leading_edge.hpp"

namespace stc::sim {
namespace {

/// A tanh jump of half-width w centred at x0, sampled at cell centres of a uniform grid of spacing h.
void jump(double x0, double w, double h, std::vector<double>& xc, std::vector<double>& xf, std::vector<double>& p) {
  xc.clear(); xf.clear(); p.clear();
  for (int i = 0; i <= 100; ++i) xf.push_back(i * h);
  for (int i = 0; i < 100; ++i) {
    xc.push_back((i + 0.5) * h);
    p.push_back(1.0 + 1.2 * 0.5 * (1.0 + std::tanh((xc.back() - x0) / w)));
  }
}

TEST(LeadingEdge, FindsTheSteepestRiseInsideTheCell) {
  // The jump as wide as a cell or two, as a captured shock is: the parabola through the three face gradients
  // puts the centre within 10 % of a cell wherever it lies inside the cell.
  std::vector<double> xc, xf, p;
  const double h = 0.1;
  for (double frac = 0.0; frac < 1.0; frac += 0.125) {
    const double x0 = 5.0 + frac * h;
    jump(x0, 0.8 * h, h, xc, xf, p);
    EXPECT_NEAR(steepest_compression(xc, xf, p, 1, 99), x0, 0.1 * h) << "x0 " << x0;
  }
}

TEST(LeadingEdge, IgnoresFacesOutsideTheWindow) {
  std::vector<double> xc, xf, p;
  jump(7.0, 0.05, 0.1, xc, xf, p);
  // A window that ends before the jump returns a face inside the window.
  const double x = steepest_compression(xc, xf, p, 10, 40);
  EXPECT_GE(x, xf[9]);
  EXPECT_LE(x, xf[41]);
}

}  // namespace
}  // namespace stc::sim
