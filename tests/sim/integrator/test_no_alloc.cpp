// The real-time path allocates nothing: once running, advance_to() — CVODE's steps, the RHS callback, the
// stop time — makes no C++ heap allocation. (CVODE itself allocates only at set-up, with malloc.)
//
// This file replaces the global operator new/delete of the whole test binary with counting versions; they
// count only while a test has switched counting on, on its own thread.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "sim/integrator/cvode_integrator.hpp"
#include "systems.hpp"

// The replacements below pair malloc with free on purpose; GCC's check that new is not paired with free
// sees through them once inlined.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace stc::sim {
namespace {

using test::Heat;

TEST(CvodeIntegratorRealTime, AdvanceDoesNotAllocate) {
  const Heat sys(50, 1, 1);
  const std::vector<Heat::Mode> modes = {{0, 1, 1.0}, {0, 40, 0.2}};
  const std::vector<double> u0 = sys.exact(modes, 0.0);
  CvodeIntegrator integ(sys, 0.0, u0);
  integ.advance_to(1e-3);  // the first call sets up CVODE's linear solver (malloc'd at construction)

  g_allocations = 0;
  g_counting = true;
  double sum = 0.0;
  for (int k = 2; k <= 200; ++k) {
    integ.advance_to(k * 1e-3);
    sum += integ.state()[0];
    (void)integ.stats();
    (void)integ.root_found();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GT(sum, 0.0);
  EXPECT_GT(integ.stats().steps, 199);
}

TEST(CvodeIntegratorRealTime, CountingWorks) {
  // The control experiment: the counter does see an allocation.
  g_allocations = 0;
  g_counting = true;
  {
    std::vector<double> v(10);
    g_counting = false;
    EXPECT_EQ(v.size(), 10u);
  }
  EXPECT_GE(g_allocations, 1);
}

}  // namespace
}  // namespace stc::sim
