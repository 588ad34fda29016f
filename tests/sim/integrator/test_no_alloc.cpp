// The real-time path allocates nothing: once running, advance_to() — CVODE's steps, the RHS callback, the
// stop time — makes no C++ heap allocation. (CVODE itself allocates only at set-up, with malloc.)
//
// This file replaces the global operator new/delete of the whole test binary with counting versions; they
// count only while a test has switched counting on, on its own thread.
#include <gtest/gtest.h>

#include <vector>

#include "sim/integrator/cvode_integrator.hpp"
#include "tests/common/counting_new.hpp"
#include "systems.hpp"

namespace stc::sim {
namespace {

using test::Heat;

TEST(CvodeIntegratorRealTime, AdvanceDoesNotAllocate) {
  const Heat sys(50, 1, 1);
  const std::vector<Heat::Mode> modes = {{0, 1, 1.0}, {0, 40, 0.2}};
  const std::vector<double> u0 = sys.exact(modes, 0.0);
  CvodeIntegrator integ(sys, 0.0, u0);
  integ.advance_to(1e-3);  // the first call sets up CVODE's linear solver (malloc'd at construction)

  double sum = 0.0;
  long allocations = -1;
  {
    const stc::testing::CountAllocations counter;
    for (int k = 2; k <= 200; ++k) {
      integ.advance_to(k * 1e-3);
      sum += integ.state()[0];
      (void)integ.stats();
      (void)integ.root_found();
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(sum, 0.0);
  EXPECT_GT(integ.stats().steps, 199);
}

TEST(CvodeIntegratorRealTime, CountingWorks) {
  // The control experiment: the counter does see an allocation.
  long allocations = 0;
  {
    const stc::testing::CountAllocations counter;
    std::vector<double> v(10);
    allocations = counter.count();
    EXPECT_EQ(v.size(), 10u);
  }
  EXPECT_GE(allocations, 1);
}

}  // namespace
}  // namespace stc::sim
