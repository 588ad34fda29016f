#pragma once
// Counts heap allocations for the "allocates nothing on the real-time path" tests. Include it in exactly one
// source file of a test binary: it replaces that binary's global operator new/delete with versions that
// count — only while a CountAllocations object is alive, and only on its own thread.
#include <cstdlib>
#include <new>

// The replacements pair malloc with free on purpose; GCC's check that new is not paired with free sees
// through them once inlined.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace stc::testing::detail {
inline thread_local bool counting = false;
inline thread_local long allocations = 0;
}  // namespace stc::testing::detail

void* operator new(std::size_t size) {
  if (stc::testing::detail::counting) ++stc::testing::detail::allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace stc::testing {

/// Counts the allocations of this thread from construction to count() (or destruction).
class CountAllocations {
 public:
  CountAllocations() {
    detail::allocations = 0;
    detail::counting = true;
  }
  ~CountAllocations() { detail::counting = false; }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  long count() const { return detail::allocations; }
};

}  // namespace stc::testing
