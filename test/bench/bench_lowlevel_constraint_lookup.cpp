// Benchmark of the constraint broad phase (MotionValidator with
// ConstraintLookup::Linear against ConstraintLookup::Grid) among N moving
// disks, N = 10 and 150: the earlier agents of a prioritized plan, each a
// random walk of 600 unit steps over a 540 x 540 square, parked for ever after
// (test/support/moving_crowd.hpp), constraint radius 10. Per lookup and N:
// the validator's construction, motion_constraint_free on random motions up
// to 25 long in [0, 800], and the wait timing's safe_intervals and
// earliest_departure on the same motions; microseconds per call (median of
// the repetitions).
//
// Usage: bench_lowlevel_constraint_lookup [motions=20000] [repetitions=5]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "../support/median.hpp"
#include "../support/moving_crowd.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/lowlevel/motion_validator.hpp"
#include "cecbs/lowlevel/wait_timing.hpp"

using namespace cecbs;
using Clock = std::chrono::steady_clock;
using cecbs::test::median;

namespace {

constexpr double kSize = 540.0;

struct Motion {
  Vec2 a;
  Vec2 b;
  double t_a;
};

template <typename F>
double micros_per_call(std::size_t calls, F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / static_cast<double>(calls);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t motions = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 20000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  Map map;
  map.bounds = {{0, 0}, {kSize, kSize}};
  const CollisionWorld world(map);
  Agent agent;
  agent.name = "a";
  agent.start = {10, 10};
  agent.goal = {500, 500};
  agent.body = Body::disk(5.0);
  agent.speed = 1.0;
  Rng rng(1);
  std::vector<Motion> queries;
  for (std::size_t k = 0; k < motions; ++k) {
    const Vec2 a(uniform(rng, 0.0, kSize), uniform(rng, 0.0, kSize));
    const double h = uniform(rng, 0.0, 6.283185307179586);
    queries.push_back(
        {a, a + uniform(rng, 0.0, 25.0) * Vec2(std::cos(h), std::sin(h)), uniform(rng, 0, 800)});
  }
  std::printf("%6s %7s %12s %12s %12s %12s  (us per call)\n", "N", "lookup", "construct", "motion_free",
              "safe_interv", "departure");
  for (const std::size_t n : {std::size_t{10}, std::size_t{150}}) {
    Rng crowd_rng(7);
    const std::vector<Constraint> crowd = test::moving_crowd(n, kSize, 10.0, crowd_rng, 600);
    for (const ConstraintLookup lookup : {ConstraintLookup::Linear, ConstraintLookup::Grid}) {
      std::vector<double> build;
      std::vector<double> check;
      std::vector<double> safe;
      std::vector<double> depart;
      std::size_t blocked = 0;
      for (int r = 0; r < reps; ++r) {
        build.push_back(
            micros_per_call(1, [&] { MotionValidator v(world, agent, crowd, 0.1, AtGoal::Park, lookup); }));
        const MotionValidator v(world, agent, crowd, 0.1, AtGoal::Park, lookup);
        const WaitTiming timing(v);
        blocked = 0;
        check.push_back(micros_per_call(queries.size(), [&] {
          for (const Motion& m : queries)
            blocked += v.motion_constraint_free(m.a, m.t_a, m.b, m.t_a + (m.b - m.a).norm()) ? 0 : 1;
        }));
        const std::size_t few = std::min<std::size_t>(queries.size(), 2000);
        safe.push_back(micros_per_call(few, [&] {
          for (std::size_t k = 0; k < few; ++k)
            blocked += timing.safe_intervals(queries[k].a).size() > 1 ? 1 : 0;
        }));
        depart.push_back(micros_per_call(few, [&] {
          for (std::size_t k = 0; k < few; ++k) {
            const Motion& m = queries[k];
            blocked += timing.earliest_departure({m.a, 0.0}, {m.b, 0.0}, m.t_a, m.t_a + 200.0, 0.0,
                                                 std::numeric_limits<double>::infinity())
                           ? 0
                           : 1;
          }
        }));
      }
      std::printf("%6zu %7s %12.1f %12.3f %12.2f %12.2f  (blocked %zu)\n", n,
                  lookup == ConstraintLookup::Grid ? "grid" : "linear", median(build), median(check),
                  median(safe), median(depart), blocked);
    }
  }
  return 0;
}
