#pragma once
// MYO_TEST_UNDER_ASAN: 1 when this test is compiled with AddressSanitizer (tools/sanitize.sh).
// ASan owns malloc, so the tests' allocation counters (which interpose malloc) are off
// there, and their checks are skipped with a visible message.
#if defined(__SANITIZE_ADDRESS__)
#define MYO_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MYO_TEST_UNDER_ASAN 1
#endif
#endif
#ifndef MYO_TEST_UNDER_ASAN
#define MYO_TEST_UNDER_ASAN 0
#endif
