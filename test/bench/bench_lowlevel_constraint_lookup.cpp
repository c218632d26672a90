// Benchmark of the checks against other agents' plans among N moving disks,
// N = 10, 40, 160, 640 and 1000: the earlier agents of a prioritized plan,
// each a random walk of 600 unit steps over a 540 x 540 square, parked for ever
// after (test/support/moving_crowd.hpp), radius 5 each like the agent's. Three
// ways to give them to the low level:
//   linear  - one constraint per body, checked in a linear scan
//             (ConstraintLookup::Linear: what a few constraints get);
//   listed  - the same constraints, prepared per validator with their own
//             space-time index (what a CBS node's constraints get);
//   bodies  - MovingBodies, the shared space-time index (what pp, LNS, the
//             polish and conflict avoidance use): nothing prepared per call.
// Per way and N: the validator's construction, motion_constraint_free on random
// motions up to 25 long in [0, 800], the wait timing's safe_intervals and
// earliest_departure on the same motions (microseconds per call, median of the
// repetitions), the bodies near a motion per query ("near", from the index),
// and one whole low-level call with waits from (10, 10) to (530, 530)
// (milliseconds; the same plan both ways; linear has none, as the planner
// picks the lookup itself).
//
// With spread = 1 the walkers fill a square of side 540 x sqrt(N / 10), so
// the 540 x 540 window at its centre, where the queries and the plan are,
// holds as many bodies as 10 do in it: the cost of a query among N bodies at
// the same density (what the index is for), where spread = 0 (all N in the
// window) measures the cost of a denser crowd.
//
// Usage: bench_lowlevel_constraint_lookup [motions=20000] [repetitions=5] [max N=1000] [spread=0]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "../support/median.hpp"
#include "../support/moving_crowd.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"

#include "motion_validator.hpp"
#include "wait_timing.hpp"

using namespace cecbs;
using Clock = std::chrono::steady_clock;
using cecbs::test::median;

namespace {

constexpr double kSize = 540.0;
constexpr double kRadius = 5.0;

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

Agent disk(const std::string& name, const Vec2& start, const Vec2& goal) {
  Agent a;
  a.name = name;
  a.start = start;
  a.goal = goal;
  a.body = Body::disk(kRadius);
  a.speed = 1.0;
  return a;
}

enum class Way { Linear, Listed, Bodies };
const char* name_of(Way w) {
  return w == Way::Linear ? "linear" : w == Way::Listed ? "listed" : "bodies";
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t motions = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 20000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::size_t max_n = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 1000;
  const bool spread = argc > 4 && std::atoi(argv[4]) != 0;
  LowLevelSettings low;
  low.eta_max = 2000;
  low.eta_min = 500;
  std::printf("%6s %7s %11s %11s %11s %11s %7s %10s  (us per call; plan in ms)\n", "N", "way", "construct",
              "motion_free", "safe_interv", "departure", "near", "plan_ms");
  for (const std::size_t n :
       {std::size_t{10}, std::size_t{40}, std::size_t{160}, std::size_t{640}, std::size_t{1000}}) {
    if (n > max_n) break;
    const double side = spread ? kSize * std::sqrt(static_cast<double>(n) / 10.0) : kSize;
    const Vec2 offset = Vec2::Constant(0.5 * (side - kSize));  // the window's corner
    Map map;
    map.bounds = {{0, 0}, {side, side}};
    const CollisionWorld world(map);
    const Agent agent = disk("a", offset + Vec2(10, 10), offset + Vec2(530, 530));
    Rng rng(1);
    std::vector<Motion> queries;
    for (std::size_t k = 0; k < motions; ++k) {
      const auto [x, y] = uniform_xy(rng, 0.0, kSize, 0.0, kSize);
      const Vec2 a = offset + Vec2(x, y);
      const double h = uniform(rng, 0.0, 6.283185307179586);
      queries.push_back(
          {a, a + uniform(rng, 0.0, 25.0) * Vec2(std::cos(h), std::sin(h)), uniform(rng, 0, 800)});
    }
    const LowLevelPlanner planner(world, low, SmoothingSettings{});
    Rng crowd_rng(7);
    const std::vector<Constraint> crowd = test::moving_crowd(n, side, 2.0 * kRadius, crowd_rng, 600);
    // The same walkers as agents 1..n of a fleet, agent 0 being the one planned.
    std::vector<Agent> fleet{agent};
    for (std::size_t i = 0; i < n; ++i)
      fleet.push_back(disk("w" + std::to_string(i), crowd[i].path.front().p, crowd[i].path.back().p));
    MovingBodies bodies(fleet, map.bounds, AtGoal::Park);
    for (std::size_t i = 0; i < n; ++i)
      bodies.set(static_cast<int>(i) + 1, std::make_shared<const Trajectory>(crowd[i].path));
    for (const Way way : {Way::Linear, Way::Listed, Way::Bodies}) {
      const auto validator = [&] {
        if (way == Way::Bodies)
          return MotionValidator(world, agent, {}, 0.1, AtGoal::Park, ConstraintLookup::Auto, &bodies, 0);
        return MotionValidator(world, agent, crowd, 0.1, AtGoal::Park,
                               way == Way::Linear ? ConstraintLookup::Linear : ConstraintLookup::Grid);
      };
      std::vector<double> build, check, safe, depart, plan_ms;
      std::size_t blocked = 0;
      double near = 0.0;
      for (int r = 0; r < reps; ++r) {
        build.push_back(micros_per_call(1, [&] { const MotionValidator v = validator(); }));
        const MotionValidator v = validator();
        const WaitTiming timing(v);
        blocked = 0;
        check.push_back(micros_per_call(queries.size(), [&] {
          for (const Motion& m : queries)
            blocked += v.motion_constraint_free(m.a, m.t_a, m.b, m.t_a + (m.b - m.a).norm()) ? 0 : 1;
        }));
        const std::size_t few = std::min<std::size_t>(queries.size(), 2000);
        // Fresh points each repetition: the timing keeps the intervals of points it has seen.
        const WaitTiming fresh(v);
        safe.push_back(micros_per_call(few, [&] {
          for (std::size_t k = 0; k < few; ++k)
            blocked += fresh.safe_intervals(queries[k].a).size() > 1 ? 1 : 0;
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
        if (way == Way::Bodies && r == 0) {
          std::vector<std::uint32_t> ids;
          for (std::size_t k = 0; k < few; ++k) {
            const Motion& m = queries[k];
            ids.clear();
            bodies.near(m.a.cwiseMin(m.b), m.a.cwiseMax(m.b), kRadius + 0.1, m.t_a,
                        m.t_a + (m.b - m.a).norm(), 0, ids);
            near += static_cast<double>(ids.size()) / static_cast<double>(few);
          }
        }
        if (way == Way::Linear) continue;  // the planner picks its own lookup: listed's plan
        Rng plan_rng(3);
        const auto t0 = Clock::now();
        const LowLevelResult res =
            way == Way::Bodies ? planner.plan(agent, {}, &bodies, 0, plan_rng, TerminationCondition())
                               : planner.plan(agent, v.constraints(), plan_rng, TerminationCondition());
        plan_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        blocked += res.status == Status::Solved ? 0 : 1;
      }
      std::printf("%6zu %7s %11.1f %11.3f %11.2f %11.2f %7.2f %10.1f  (blocked %zu)\n", n, name_of(way),
                  median(build), median(check), median(safe), median(depart), near, median(plan_ms), blocked);
    }
  }
  return 0;
}
