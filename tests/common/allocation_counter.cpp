// Counts heap allocations so a test can show that a hot path (a query, decide()) makes none.
// Linked as a source into the test executables that need it: it replaces the global operator
// new for that executable. GCC cannot see that these replacements pair malloc with free, hence
// the pragma.

#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

long tacit::testing::allocation_count() { return g_allocations.load(std::memory_order_relaxed); }

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
