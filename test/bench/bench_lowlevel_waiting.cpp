// Benchmark of the low level with waits against the low level without them, on
// the same queries: one agent on a 540 x 540 map with 20 random rectangles
// (core's generator), among N moving disks of radius 5 (constraints: straight
// drives between random free points over random windows in [0, 600], each
// ending parked or gone before t = 800, so every goal is eventually free).
// Bodies: a disk of radius 5 and a 16 x 8 box turning with its path (the
// constraints then carry the other body, checked shape against shape).
// Reports per (N, body, waiting) the queries solved, the median wall time of
// LowLevelPlanner::plan and the median arrival time over the straight line's.
//
// Usage: bench_lowlevel_waiting [maps=5] [seeds=2] [eta_max=5000]

#include <cstdio>
#include <string>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/low_level_bench_args.hpp"
#include "../support/median.hpp"
#include "../support/random_moving_disks.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"

using namespace cecbs;
using test::median;
using test::moving_disks;

namespace {

struct Row {
  std::vector<double> ms, ratio;
  int solved = 0;
  int runs = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const auto [maps, seeds, base] = test::low_level_bench_args(argc, argv, 5, 2, 5000);
  const GeneratorSettings gen = test::one_agent_scene();
  std::printf("%d maps x %d seeds, eta_max %zu\n", maps, seeds, base.eta_max);
  std::printf("%5s %-14s %-8s %7s %12s %16s\n", "N", "body", "waiting", "solved", "median ms",
              "arrival/straight");
  for (const int n : {10, 100}) {
    for (const bool box : {false, true}) {
      Row rows[2];
      for (int m = 0; m < maps; ++m) {
        Rng map_rng(static_cast<std::uint64_t>(2000 + m));
        const Scenario sc = generate_scenario(gen, map_rng, [](const Map&, const Agent&) { return true; });
        const CollisionWorld world(sc.map);
        Agent agent = sc.agents.front();
        agent.body = box ? Body::box(16.0, 8.0) : Body::disk(5.0);
        Rng c_rng(static_cast<std::uint64_t>(3000 + m));
        const std::vector<Constraint> cs = moving_disks(n, agent, world, c_rng, box);
        const double straight = (agent.goal - agent.start).norm() / agent.speed;
        for (int w = 0; w < 2; ++w) {
          LowLevelSettings settings = base;
          settings.waiting = w == 0 ? Waiting::Allowed : Waiting::Never;
          const LowLevelPlanner planner(world, settings, SmoothingSettings{});
          for (int s = 1; s <= seeds; ++s) {
            Rng rng(static_cast<std::uint64_t>(s));
            const test::Stopwatch watch;
            const LowLevelResult res = planner.plan(agent, cs, rng, TerminationCondition::time_limit(60.0));
            rows[w].ms.push_back(watch.wall_ms());
            ++rows[w].runs;
            if (res.status != Status::Solved) continue;
            ++rows[w].solved;
            rows[w].ratio.push_back(res.trajectory.end_time() / straight);
          }
        }
      }
      for (int w = 0; w < 2; ++w)
        std::printf("%5d %-14s %-8s %3d/%-3d %12.1f %16.4f\n", n, box ? "box 16x8" : "disk r=5",
                    w == 0 ? "allowed" : "never", rows[w].solved, rows[w].runs, median(rows[w].ms),
                    median(rows[w].ratio));
    }
  }
  return 0;
}
