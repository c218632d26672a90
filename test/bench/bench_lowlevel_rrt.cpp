// Benchmark of the constrained RRT* without constraints (issue 3, "Speed"):
// 5000-node plans corner to corner on 540 x 540 maps with 20 random rectangles,
// one map per seed. Prints, per configuration, the median wall time, the median
// raw cost against the exact shortest path (test/support's tangent visibility
// graph over the inflated rectangles), the nodes and the time split. The last
// configurations add moving-disk constraints (their cost is still divided by
// the unconstrained shortest path).
//
// Usage: bench_lowlevel_rrt [seeds = 21] [eta_max = 5000] [config name filter]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/shortest_path_reference.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"

#include "motion_validator.hpp"
#include "rrt_star.hpp"

using namespace cecbs;

namespace {

struct Case {
  Map map;
  Agent agent;
  double shortest = 0.0;
};

constexpr double kRadius = 5.0;
constexpr double kMargin = 1e-6;

// 20 rectangles of sides 20..90 placed uniformly, none touching the start or
// goal disks; maps without a path are drawn again.
Case make_case(std::uint64_t seed) {
  Rng rng(derive_seed(seed, 7));
  Case c;
  c.agent = Agent{
      .name = "bench", .start = {20, 20}, .goal = {520, 520}, .body = Body::disk(kRadius), .speed = 1.0};
  for (;;) {
    c.map = Map{};
    c.map.bounds = {{0, 0}, {540, 540}};
    while (c.map.obstacles.size() < 20) {
      const double w = uniform(rng, 20.0, 90.0);
      const double h = uniform(rng, 20.0, 90.0);
      const double x = uniform(rng, 0.0, 540.0 - w);
      const double y = uniform(rng, 0.0, 540.0 - h);
      const Rect r{{x, y}, {x + w, y + h}};
      if (r.distance(c.agent.start) <= 2 * kRadius || r.distance(c.agent.goal) <= 2 * kRadius) continue;
      c.map.obstacles.push_back(r);
    }
    c.shortest = test_support::shortest_path(c.map, kRadius + kMargin, c.agent.start, c.agent.goal).length;
    if (std::isfinite(c.shortest)) return c;
  }
}

// CPU time of this thread: on a shared machine wall time also counts the
// other processes' turns, CPU time does not.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Config {
  std::string name;
  RrtOptions options;
  double radius_cap;
  int constraints = 0;  // moving-disk constraints (other agents crossing the map)
};

// Other agents (radius 5 too: disk radius 10) crossing the map bottom to top
// at speed 1, sampled once per unit of length like a smoothed trajectory
// (~520 points), then parked at the top for ever.
std::vector<Constraint> crossing_constraints(int count, std::uint64_t seed) {
  Rng rng(derive_seed(seed, 11));
  std::vector<Constraint> out;
  for (int k = 0; k < count; ++k) {
    const Vec2 a(uniform(rng, 60.0, 480.0), 10.0);
    const Vec2 b(uniform(rng, 60.0, 480.0), 510.0);
    const double t0 = uniform(rng, 0.0, 300.0);
    const double len = (b - a).norm();
    std::vector<TimedPoint> pts;
    const int n = static_cast<int>(std::ceil(len));
    for (int i = 0; i <= n; ++i)
      pts.push_back({a + (b - a) * (static_cast<double>(i) / n), t0 + len * i / n});
    Constraint c;
    c.agent = 0;
    c.other = k + 1;
    c.path = Trajectory(std::move(pts));
    c.t_from = 0.0;
    c.t_to = std::numeric_limits<double>::infinity();
    c.radius = 2.0 * kRadius;
    out.push_back(std::move(c));
  }
  return out;
}

void run(const Config& cfg, const std::vector<Case>& cases, std::size_t eta_max) {
  std::vector<double> times, cpu, ratios, nodes, nn, coll, rew;
  int solved = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const CollisionWorld world(c.map);
    const MotionValidator validator(world, c.agent, crossing_constraints(cfg.constraints, i), kMargin);
    LowLevelSettings settings;
    settings.radius_cap = cfg.radius_cap;
    const RrtStar rrt(validator, settings, cfg.options);
    Rng rng(1000 + i);
    const test::Stopwatch watch;
    const RrtResult r = rrt.plan(eta_max, rng, TerminationCondition());
    cpu.push_back(watch.cpu_ms());
    times.push_back(watch.wall_ms());
    nodes.push_back(static_cast<double>(r.nodes));
    nn.push_back(r.timings.nearest_s * 1e3);
    coll.push_back(r.timings.collision_s * 1e3);
    rew.push_back(r.timings.rewire_s * 1e3);
    if (r.status == Status::Solved) {
      ++solved;
      ratios.push_back(r.cost / c.shortest);
    }
  }
  std::printf(
      "%-32s solved %2d/%zu  wall %6.2f ms  cpu %6.2f ms  cost %.4f x shortest  nodes %5.0f  "
      "split: nn %.2f, collision %.2f, rewire %.2f ms\n",
      cfg.name.c_str(), solved, cases.size(), median(times), median(cpu), median(ratios), median(nodes),
      median(nn), median(coll), median(rew));
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 21;
  const std::size_t eta_max = argc > 2 ? static_cast<std::size_t>(std::atoll(argv[2])) : 5000;
  if (seeds <= 0 || eta_max < 2) {
    std::fprintf(stderr, "usage: bench_lowlevel_rrt [seeds > 0] [eta_max >= 2]\n");
    return 2;
  }
  std::vector<Case> cases;
  for (int s = 0; s < seeds; ++s) cases.push_back(make_case(static_cast<std::uint64_t>(s)));
  std::printf("RRT* %zu nodes, %d maps 540 x 540 with 20 rectangles, disk r = %.0f, no constraints\n",
              eta_max, seeds, kRadius);
  const RrtOptions grid{NeighborsKind::BucketGrid, 0.0, true};
  const RrtOptions kd{NeighborsKind::KdTree, 0.0, true};
  const RrtOptions grid_quiet{NeighborsKind::BucketGrid, 0.0, false};
  const std::vector<Config> configs{
      {"bucket grid, cap 30", grid, 30.0},
      {"bucket grid, cap 30, no timers", grid_quiet, 30.0},
      {"kd-tree, cap 30", kd, 30.0},
      {"bucket grid, cap 20 (= step)", grid, 20.0},
      {"bucket grid, cap 40", grid, 40.0},
      {"bucket grid, cap 30, cell 10", {NeighborsKind::BucketGrid, 10.0, true}, 30.0},
      {"bucket grid, cap 30, cell 30", {NeighborsKind::BucketGrid, 30.0, true}, 30.0},
      {"bucket grid, cap 30, 10 constraints", grid, 30.0, 10},
      {"bucket grid, cap 30, 100 constraints", grid, 30.0, 100},
  };
  const std::string filter = argc > 3 ? argv[3] : "";
  for (const Config& cfg : configs)
    if (cfg.name.find(filter) != std::string::npos) run(cfg, cases, eta_max);
  return 0;
}
