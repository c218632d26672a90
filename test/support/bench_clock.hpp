#pragma once
// Wall and thread CPU clocks for the benchmarks' reports [ms]. On a shared
// machine wall time counts the other processes too, so both are reported.
// Stopwatch reads both from one instant on, the way every benchmark times a call.

#include <chrono>
#include <ctime>

namespace cecbs::test {

using BenchClock = std::chrono::steady_clock;

inline double ms_since(BenchClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(BenchClock::now() - t0).count();
}

// CPU time of the calling thread [ms].
inline double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

// Wall and thread CPU time since construction [ms].
class Stopwatch {
 public:
  Stopwatch() : wall0_(BenchClock::now()), cpu0_(thread_cpu_ms()) {}
  double wall_ms() const { return ms_since(wall0_); }
  double cpu_ms() const { return thread_cpu_ms() - cpu0_; }

 private:
  BenchClock::time_point wall0_;
  double cpu0_;
};

}  // namespace cecbs::test
