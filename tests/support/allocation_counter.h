#pragma once
// Test helper: counts heap allocations (malloc, calloc, realloc: operator new and Eigen
// both end there) in this test executable, so a test can prove a call allocates nothing.
// The counting wrappers are in allocation_counter.cpp (glibc: they forward to
// __libc_malloc and friends).

#include <cstddef>

namespace myospace::test {

/// Number of heap allocations so far in this process (always 0 under AddressSanitizer,
/// which owns malloc: see support/sanitizers.h; tools/sanitize.sh runs no test that relies on it).
std::size_t allocationCount();

}  // namespace myospace::test
