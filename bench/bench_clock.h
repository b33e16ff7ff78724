#pragma once
/// @file bench_clock.h
/// CPU time of the calling thread, s: what the benchmarks measure (steady under load from
/// other processes on a shared machine, unlike wall time).

#include <ctime>

namespace myospace::bench {

inline double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace myospace::bench
