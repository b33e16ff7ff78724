// Test helper: malloc/calloc/realloc interposed to count allocations (test executables
// only, glibc; see allocation_counter.h).

#include "support/allocation_counter.h"

#include <atomic>

#include "support/sanitizers.h"

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
}

namespace {
std::atomic<std::size_t> g_allocations{0};  // test instrumentation, not library state
}

namespace myospace::test {
std::size_t allocationCount() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace myospace::test

#if !MYO_TEST_UNDER_ASAN  // ASan owns malloc: allocationCount() stays 0 there
extern "C" {
void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}
#endif
