// Benchmark of the car low level (lowlevel/src/car_planner.hpp) beside the
// holonomic one on the same queries: one agent on a 540 x 540 map with 20
// random rectangles (core's generator) among 20 moving disks of radius 5
// (constraints with their body: straight drives between random free points
// over random windows in [0, 600], each ending parked or gone before t = 800).
// Agents: a disk of radius 5 and a 16 x 8 box turning with its path
// (holonomic), and the same box and disk as cars of turning radius 16, forward
// only and with reverse. Reports per agent the queries solved, the median wall
// time of LowLevelPlanner::plan and the median arrival time over the straight
// line's.
//
// Usage: bench_lowlevel_cars [maps=5] [seeds=2] [eta_max=5000]

#include <cmath>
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

constexpr int kMoving = 20;
constexpr double kTurningRadius = 16.0;

struct Kind {
  const char* name;
  bool box;
  bool car;
  bool reverse;
};

}  // namespace

int main(int argc, char** argv) {
  const auto [maps, seeds, base] = test::low_level_bench_args(argc, argv, 5, 2, 5000);
  const GeneratorSettings gen = test::one_agent_scene();
  std::printf("%d maps x %d seeds, eta_max %zu, %d moving disks, waiting allowed\n", maps, seeds,
              base.eta_max, kMoving);
  std::printf("%-28s %7s %12s %16s\n", "agent", "solved", "median ms", "arrival/straight");
  const Kind kinds[] = {{"disk r=5", false, false, false},
                        {"box 16x8 (tangent)", true, false, false},
                        {"car disk r=5, forward", false, true, false},
                        {"car disk r=5, reverse", false, true, true},
                        {"car box 16x8, forward", true, true, false},
                        {"car box 16x8, reverse", true, true, true}};
  for (const Kind& kind : kinds) {
    std::vector<double> ms, ratio;
    int solved = 0, runs = 0;
    for (int m = 0; m < maps; ++m) {
      Rng map_rng(static_cast<std::uint64_t>(2000 + m));
      const Scenario sc = generate_scenario(gen, map_rng, [](const Map&, const Agent&) { return true; });
      const CollisionWorld world(sc.map);
      Agent agent = sc.agents.front();
      agent.body = kind.box ? Body::box(16.0, 8.0) : Body::disk(5.0);
      if (kind.car) {
        agent.kinematics = Kinematics::car(kTurningRadius, kind.reverse);
        const Vec2 d = agent.goal - agent.start;
        agent.start_theta = std::atan2(d.y(), d.x());
      }
      if (kind.car ? !world.pose_clear(agent.body, {agent.start, agent.start_theta})
                   : !world.pose_clear(agent.body, {agent.start, 0.0}))
        continue;
      Rng c_rng(static_cast<std::uint64_t>(3000 + m));
      const std::vector<Constraint> cs = moving_disks(kMoving, agent, world, c_rng, true);
      const double straight = (agent.goal - agent.start).norm() / agent.speed;
      const LowLevelPlanner planner(world, base, SmoothingSettings{});
      for (int s = 1; s <= seeds; ++s) {
        Rng rng(static_cast<std::uint64_t>(s));
        const test::Stopwatch watch;
        const LowLevelResult res = planner.plan(agent, cs, rng, TerminationCondition::time_limit(60.0));
        ms.push_back(watch.wall_ms());
        ++runs;
        if (res.status != Status::Solved) continue;
        ++solved;
        ratio.push_back(res.trajectory.end_time() / straight);
      }
    }
    std::printf("%-28s %3d/%-3d %12.1f %16.4f\n", kind.name, solved, runs, median(ms), median(ratio));
  }
  return 0;
}
