#pragma once
// Private to rrt_star*.cpp: the RRT* searches' timer of their time split.

#include <chrono>

namespace cecbs::rrt_detail {

// Accumulates wall time into a counter when timing is on (one clock read at
// each end; nothing at all when off). A clock read costs 30-70 ns here, as much
// as a nearest-neighbour query, so the search times one iteration in
// kTimedEvery and scales the split up: the split is an estimate, the total is
// measured.
class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;
  Stopwatch(bool on, double& acc) : on_(on), acc_(acc) {
    if (on_) t0_ = Clock::now();
  }
  ~Stopwatch() {
    if (on_) acc_ += std::chrono::duration<double>(Clock::now() - t0_).count();
  }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  bool on_;
  double& acc_;
  Clock::time_point t0_;
};

}  // namespace cecbs::rrt_detail
