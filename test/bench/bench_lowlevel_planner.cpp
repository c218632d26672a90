// Benchmark of the single-agent low level (issue 3, "Speed"): a 5000-node plan
// with no constraints on 540 x 540 maps with 20 rectangles, corner to corner,
// over many seeds. Reports the median time of LowLevelPlanner::plan, the plan's
// length against the exact shortest path (test/support/shortest_path_reference.hpp),
// and the time split: RRT*'s nearest-neighbour, collision and rewiring shares
// (RrtResult::timings, from a run of the stages one by one with the planner's
// validator), shortcutting with the angle repair, and smoothing with re-validation.
//
// Usage: bench_lowlevel_planner [maps=5] [seeds=21] [eta_max=5000] [smoothing_clearance=setting default]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/low_level_bench_args.hpp"
#include "../support/median.hpp"
#include "../support/shortest_path_reference.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/smoothing/path_smoother.hpp"

#include "angle_repair.hpp"
#include "motion_validator.hpp"
#include "path_shortcut.hpp"
#include "rrt_star.hpp"

using namespace cecbs;
using test::median;
using test::thread_cpu_ms;

namespace {

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// 20 rectangles of 15-60 units at random, none within 25 of the two corners.
Map random_rect_map(std::uint64_t seed, int n, Vec2 keep_a, Vec2 keep_b) {
  Map m;
  m.bounds = Rect{{0, 0}, {540, 540}};
  Rng rng(seed);
  while (static_cast<int>(m.obstacles.size()) < n) {
    const Vec2 lo(uniform(rng, 30.0, 480.0), uniform(rng, 30.0, 480.0));
    const Rect r{lo, lo + Vec2(uniform(rng, 15.0, 60.0), uniform(rng, 15.0, 60.0))};
    if (r.distance(keep_a) > 25.0 && r.distance(keep_b) > 25.0) m.obstacles.push_back(r);
  }
  return m;
}

struct Split {
  std::vector<double> nearest, collision, rewire, rrt, shortcut, smoothing;
  std::vector<double> raw_ratio;
};

// The planner's stages one by one, for RRT*'s internal time split.
void run_stages(const CollisionWorld& world, const Agent& agent, const LowLevelSettings& settings,
                std::uint64_t seed, double shortest, Split& out) {
  const LowLevelSettings s = settings.resolved(agent.body.bounding_radius());
  const MotionValidator roomy(world, agent, {}, s.margin() + s.clearance());
  const MotionValidator exact(world, agent, {}, s.margin());
  const RrtStar rrt(roomy, s);
  const PathSmoother smoother{SmoothingSettings{}.resolved(agent.body.bounding_radius())};
  const TerminationCondition never;
  Rng rng(seed);
  const RrtResult r = rrt.plan(s.eta_max, rng, never);
  if (r.status != Status::Solved) return;
  out.nearest.push_back(1e3 * r.timings.nearest_s);
  out.collision.push_back(1e3 * r.timings.collision_s);
  out.rewire.push_back(1e3 * r.timings.rewire_s);
  out.rrt.push_back(1e3 * r.timings.total_s);
  double t0 = thread_cpu_ms();
  const std::vector<Vec2> cut = shortcut_path(r.path, roomy, s, rng, never);
  const AngleRepairResult rep = repair_angles(cut, s.min_angle_deg, roomy, never);
  out.shortcut.push_back(thread_cpu_ms() - t0);
  out.raw_ratio.push_back(path_length(rep.path) / shortest);
  t0 = thread_cpu_ms();
  for (std::size_t a = 0; a < smoother.attempts(); ++a) {
    const SmoothedPath sm = smoother.smooth(rep.path, a);
    if (exact.trajectory_valid(Trajectory::from_polyline(sm.polyline, agent.speed))) break;
  }
  out.smoothing.push_back(thread_cpu_ms() - t0);
}

}  // namespace

int main(int argc, char** argv) {
  auto [maps, seeds, settings] = test::low_level_bench_args(argc, argv, 5, 21, LowLevelSettings{}.eta_max);
  if (argc > 4) settings.smoothing_clearance = std::atof(argv[4]);
  const Vec2 start(15, 15), goal(525, 525);
  Agent agent;
  agent.name = "a0";
  agent.start = start;
  agent.goal = goal;
  agent.body = Body::disk(5.0);

  std::vector<double> times, cpu_times, ratios, raw_ratios, smoothed;
  Split split;
  int failures = 0;
  const std::string clearance =
      settings.smoothing_clearance ? std::to_string(*settings.smoothing_clearance) : std::string("auto");
  std::printf("eta_max %zu, smoothing_clearance %s, %d maps x %d seeds, radius 5, (15,15) -> (525,525)\n",
              settings.eta_max, clearance.c_str(), maps, seeds);
  std::printf("%4s %10s %10s %10s %10s %10s\n", "map", "shortest", "wall ms", "cpu ms", "med ratio",
              "max ratio");
  for (int m = 1; m <= maps; ++m) {
    const Map map = random_rect_map(static_cast<std::uint64_t>(m), 20, start, goal);
    const CollisionWorld world(map);
    const double shortest = test_support::shortest_path(map, agent.radius(), start, goal).length;
    const LowLevelPlanner planner(world, settings, SmoothingSettings{});
    std::vector<double> map_times, map_cpu, map_ratios;
    for (int k = 1; k <= seeds; ++k) {
      const std::uint64_t seed = derive_seed(static_cast<std::uint64_t>(m), static_cast<std::uint64_t>(k));
      Rng rng(seed);
      const test::Stopwatch watch;
      const LowLevelResult res = planner.plan(agent, {}, rng, TerminationCondition());
      const double cpu = watch.cpu_ms();
      const double ms = watch.wall_ms();
      if (res.status != Status::Solved) {
        ++failures;
        continue;
      }
      map_times.push_back(ms);
      map_cpu.push_back(cpu);
      map_ratios.push_back(res.length / shortest);
      raw_ratios.push_back(path_length(res.raw_path) / shortest);
      smoothed.push_back(res.spline ? 1.0 : 0.0);
      run_stages(world, agent, settings, seed, shortest, split);
    }
    std::printf("%4d %10.2f %10.2f %10.2f %10.5f %10.5f\n", m, shortest, median(map_times), median(map_cpu),
                median(map_ratios), *std::max_element(map_ratios.begin(), map_ratios.end()));
    times.insert(times.end(), map_times.begin(), map_times.end());
    cpu_times.insert(cpu_times.end(), map_cpu.begin(), map_cpu.end());
    ratios.insert(ratios.end(), map_ratios.begin(), map_ratios.end());
  }
  std::printf(
      "\nall %zu plans (%d not solved): median %.2f ms wall, %.2f ms cpu (mean wall %.2f), length / "
      "shortest median %.5f (mean %.5f, max %.5f); raw path median %.5f; smoothed %.0f%%\n",
      times.size(), failures, median(times), median(cpu_times), mean(times), median(ratios), mean(ratios),
      *std::max_element(ratios.begin(), ratios.end()), median(raw_ratios), 100.0 * mean(smoothed));
  std::printf(
      "stage split, median ms: rrt %.2f wall (nearest %.2f, collision %.2f, rewire %.2f: RrtResult::timings, "
      "wall), shortcut+angle %.3f cpu, smoothing+validation %.3f cpu\n",
      median(split.rrt), median(split.nearest), median(split.collision), median(split.rewire),
      median(split.shortcut), median(split.smoothing));
  std::printf("stages-run raw path / shortest: median %.5f\n", median(split.raw_ratio));
  return failures == 0 ? 0 : 1;
}
