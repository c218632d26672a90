// Benchmark of the low level with shaped bodies (issue 6): the same single-agent
// queries (no constraints) planned with a disk, the regular 64-gon of the same
// circumscribed circle, a box that turns with its path and the same box at a
// fixed heading. Maps: 540 x 540 with 20 random rectangles (core's generator,
// one agent of radius 8 per map, reachable as a disk). Reports per body the
// plans solved, the median wall and CPU time of LowLevelPlanner::plan and the
// mean length relative to the disk's plan of the same map and seed.
//
// Usage: bench_lowlevel_shapes [maps=10] [seeds=3] [eta_max=5000]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/low_level_bench_args.hpp"
#include "../support/median.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"

using namespace cecbs;
using test::median;

namespace {

struct Variant {
  Variant(std::string n, Body b, HeadingMode h = HeadingMode::Tangent)
      : name(std::move(n)), body(std::move(b)), heading(h) {}
  std::string name;
  Body body;
  HeadingMode heading;
  std::vector<double> wall_ms, cpu_ms, ratio;
  int solved = 0;
};

Body regular_polygon(int n, double r) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k)
    v.emplace_back(r * std::cos(2.0 * std::numbers::pi * k / n),
                   r * std::sin(2.0 * std::numbers::pi * k / n));
  return Body::polygon(v);
}

}  // namespace

int main(int argc, char** argv) {
  const auto [maps, seeds, settings] = test::low_level_bench_args(argc, argv, 10, 3, 5000);
  std::vector<Variant> variants{{"disk r=8", Body::disk(8.0)},
                                {"64-gon r=8", regular_polygon(64, 8.0)},
                                {"box 16x8 tangent", Body::box(16.0, 8.0)},
                                {"box 16x8 fixed 0", Body::box(16.0, 8.0), HeadingMode::Fixed}};
  GeneratorSettings gen;
  gen.obstacles = 20;
  gen.agents = 1;
  gen.radius_min = gen.radius_max = 8.0;
  for (int m = 0; m < maps; ++m) {
    Rng map_rng(static_cast<std::uint64_t>(1000 + m));
    const Scenario sc = generate_scenario(gen, map_rng, [](const Map&, const Agent&) { return true; });
    const CollisionWorld world(sc.map);
    const LowLevelPlanner planner(world, settings, SmoothingSettings{});
    for (int s = 1; s <= seeds; ++s) {
      double disk_length = 0.0;
      for (Variant& v : variants) {
        Agent agent = sc.agents.front();
        agent.body = v.body;
        agent.heading = v.heading;
        Rng rng(static_cast<std::uint64_t>(s));
        const test::Stopwatch watch;
        const LowLevelResult res = planner.plan(agent, {}, rng, TerminationCondition());
        v.cpu_ms.push_back(watch.cpu_ms());
        v.wall_ms.push_back(watch.wall_ms());
        if (res.status != Status::Solved) continue;
        ++v.solved;
        if (&v == &variants.front()) disk_length = res.length;
        if (disk_length > 0.0) v.ratio.push_back(res.length / disk_length);
      }
    }
  }
  std::printf("%d maps x %d seeds, eta_max %zu\n", maps, seeds, settings.eta_max);
  std::printf("%-18s %7s %12s %12s %14s\n", "body", "solved", "median ms", "median cpu", "length/disk");
  for (const Variant& v : variants) {
    double mean_ratio = 0.0;
    for (double r : v.ratio) mean_ratio += r / static_cast<double>(std::max<std::size_t>(1, v.ratio.size()));
    std::printf("%-18s %3d/%-3d %12.1f %12.1f %14.4f\n", v.name.c_str(), v.solved, maps * seeds,
                median(v.wall_ms), median(v.cpu_ms), mean_ratio);
  }
  return 0;
}
