// How soon CE-CBS stops once told to (highlevel/cecbs_solver.hpp): wall time
// and reported runtime_s of solve_cecbs on the crowded room of the solver
// tests (12 agents, eta_max 100000: the root alone outlasts the limits), under
//  - time limits of 0.25, 0.5 and 1 s (the overrun past the limit), and
//  - a cancel flag raised from another thread after 200 ms.
// These are the timing claims test_cecbs_solver_limits may not assert.
//   build/bin/bench_highlevel_limits
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "../highlevel/solver_test_support.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"

using namespace cecbs;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void report(const std::string& label, double target_s, double wall_s, const SolveResult& r) {
  std::printf("%-28s target %5.3f s  wall %6.3f s  runtime_s %6.3f s  overrun %+6.3f s  status %s\n",
              label.c_str(), target_s, wall_s, r.solution.runtime_s, wall_s - target_s,
              std::string(to_string(r.solution.status)).c_str());
}

}  // namespace

int main() {
  const Scenario s = test::crowded_room();
  for (const double limit : {0.25, 0.5, 1.0}) {
    SolverSettings settings = test::heavy_settings();
    settings.high.time_limit_s = limit;
    const auto t0 = Clock::now();
    const SolveResult r = solve_cecbs(s, settings);
    report("time limit", limit, seconds_since(t0), r);
  }
  auto flag = std::make_shared<std::atomic<bool>>(false);
  const auto t0 = Clock::now();
  std::thread raiser([flag] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    flag->store(true);
  });
  const SolveResult r = solve_cecbs(s, test::heavy_settings(), TerminationCondition::cancel_flag(flag));
  const double wall = seconds_since(t0);
  raiser.join();
  report("cancel after 200 ms", 0.2, wall, r);
  return 0;
}
