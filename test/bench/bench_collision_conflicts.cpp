// Benchmark of the all-pairs conflict search (issue 2's target: under 5 ms at
// 160 agents x ~700 points). 160 agents on a 540 x 540 map, radius 5, speed 1,
// each on a smooth-ish curve (a straight start-goal line bent by two sine
// waves) sampled at ~700 points, with start times spread over [0, 100) so that
// some pairs meet and most do not. Times are medians of thread CPU time and of
// wall-clock time (the machine may be shared):
//   build   - construct a detector, set_trajectories (all agents), earliest_conflict(),
//             at the automatic and at fixed slab widths; and the same with one
//             set_trajectory call per agent
//   replace - copy a built detector (as the high level does per child node),
//             replace one agent's trajectory, earliest_conflict()
//   brute   - first_conflict on all pairs, for reference
// Usage: bench_collision_conflicts [agents=160] [points=700] [seed=1]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <vector>

#include "../support/bench_clock.hpp"
#include "cecbs/collision/conflict_detector.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

using TrajectoryPtr = std::shared_ptr<const Trajectory>;
using test::Stopwatch;

constexpr double kMap = 540.0;
constexpr double kRadius = 5.0;

Vec2 random_point(Rng& rng) {
  return Vec2(uniform(rng, 20.0, kMap - 20.0), uniform(rng, 20.0, kMap - 20.0));
}

// A point at least 2 radii (+1) from every point in `taken`, as a valid
// scenario requires for starts and for goals; appended to `taken`.
Vec2 free_point(Rng& rng, std::vector<Vec2>& taken) {
  while (true) {
    const Vec2 p = random_point(rng);
    if (std::all_of(taken.begin(), taken.end(),
                    [&](const Vec2& q) { return (p - q).norm() > 2.0 * kRadius + 1.0; })) {
      taken.push_back(p);
      return p;
    }
  }
}

TrajectoryPtr smooth_agent(Rng& rng, int points, const Vec2& start, const Vec2& goal) {
  const Vec2 dir = goal - start;
  const Vec2 normal = Vec2(-dir.y(), dir.x()).normalized();
  const double amp1 = uniform(rng, -40.0, 40.0);
  const double amp2 = uniform(rng, -10.0, 10.0);
  const double waves = 1.0 + static_cast<double>(uniform_index(rng, 4));
  std::vector<Vec2> poly;
  for (int k = 0; k < points; ++k) {
    const double u = static_cast<double>(k) / (points - 1);
    const double bend =
        amp1 * std::sin(std::numbers::pi * u) + amp2 * std::sin(2.0 * waves * std::numbers::pi * u);
    poly.push_back((start + u * dir + bend * normal).cwiseMax(kRadius).cwiseMin(kMap - kRadius));
  }
  return std::make_shared<const Trajectory>(Trajectory::from_polyline(poly, 1.0, uniform(rng, 0.0, 100.0)));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

ConflictDetector build(const std::vector<TrajectoryPtr>& trajs, const ConflictDetectorSettings& settings,
                       bool batch) {
  ConflictDetector det(std::vector<double>(trajs.size(), kRadius), AtGoal::Park, settings);
  if (batch) {
    det.set_trajectories(trajs);
  } else {
    for (std::size_t k = 0; k < trajs.size(); ++k) det.set_trajectory(static_cast<int>(k), trajs[k]);
  }
  return det;
}

// Prints one line; returns the median CPU time [ms].
double bench_build(const std::vector<TrajectoryPtr>& trajs, const ConflictDetectorSettings& settings,
                   bool batch, int reps) {
  std::vector<double> cpu;
  std::vector<double> wall;
  double width = 0.0;
  std::size_t count = 0;
  double t_first = -1.0;
  for (int rep = 0; rep < reps; ++rep) {
    const Stopwatch watch;
    const ConflictDetector det = build(trajs, settings, batch);
    const auto first = det.earliest_conflict();
    cpu.push_back(watch.cpu_ms());
    wall.push_back(watch.wall_ms());
    width = det.slab_width();
    count = det.conflict_count();
    t_first = first ? first->t_enter : -1.0;
  }
  std::printf("%-20s slab width %6.2f: median %7.3f ms cpu, %7.3f ms wall  (%zu pairs, first t_enter %.3f)\n",
              batch ? "set_trajectories" : "N x set_trajectory", width, median(cpu), median(wall), count,
              t_first);
  return median(cpu);
}

void bench_replace(const std::vector<TrajectoryPtr>& trajs, Rng& rng, int points, int reps) {
  const ConflictDetector parent = build(trajs, ConflictDetectorSettings{}, true);
  std::vector<double> copy_cpu;
  std::vector<double> cpu;
  std::vector<double> wall;
  for (int rep = 0; rep < reps; ++rep) {
    const int k = static_cast<int>(uniform_index(rng, trajs.size()));
    // A replanned agent keeps its start and goal: the ends of its old curve.
    const Trajectory& old = *trajs[static_cast<std::size_t>(k)];
    const TrajectoryPtr fresh = smooth_agent(rng, points, old.front().p, old.back().p);
    const Stopwatch watch;
    ConflictDetector child(parent);
    copy_cpu.push_back(watch.cpu_ms());
    child.set_trajectory(k, fresh);
    const auto first = child.earliest_conflict();
    cpu.push_back(watch.cpu_ms());
    wall.push_back(watch.wall_ms());
    if (first && first->t_enter < 0.0) std::abort();  // keeps the query from being optimised away
  }
  std::printf(
      "copy + replace one + earliest:  median %7.3f ms cpu, %7.3f ms wall  (the copy alone %.4f ms)\n",
      median(cpu), median(wall), median(copy_cpu));
}

void bench_brute(const std::vector<TrajectoryPtr>& trajs) {
  const Stopwatch watch;
  std::size_t count = 0;
  for (std::size_t i = 0; i < trajs.size(); ++i)
    for (std::size_t j = i + 1; j < trajs.size(); ++j)
      count += first_conflict(*trajs[i], kRadius, *trajs[j], kRadius).has_value();
  std::printf("brute force first_conflict on all pairs: %8.3f ms cpu  (%zu pairs)\n", watch.cpu_ms(), count);
}

}  // namespace

int main(int argc, char** argv) {
  const int agents = argc > 1 ? std::atoi(argv[1]) : 160;
  const int points = argc > 2 ? std::atoi(argv[2]) : 700;
  const auto seed = static_cast<std::uint64_t>(argc > 3 ? std::atoll(argv[3]) : 1);
  if (agents < 2 || points < 2) {
    std::fprintf(stderr, "usage: bench_collision_conflicts [agents>=2] [points>=2] [seed]\n");
    return 2;
  }
  Rng rng(seed);
  std::vector<TrajectoryPtr> trajs;
  std::vector<Vec2> starts;
  std::vector<Vec2> goals;
  for (int k = 0; k < agents; ++k) {
    const Vec2 start = free_point(rng, starts);
    trajs.push_back(smooth_agent(rng, points, start, free_point(rng, goals)));
  }
  double mean_end = 0.0;
  for (const auto& t : trajs) mean_end += t->end_time() / agents;
  std::printf("%d agents x %d points, map %g x %g, radius %g, speed 1, mean arrival t = %.1f\n", agents,
              points, kMap, kMap, kRadius, mean_end);
  const double med = bench_build(trajs, ConflictDetectorSettings{}, true, 31);
  for (const double width : {1.0, 2.5, 5.0, 20.0, 50.0})
    bench_build(trajs, ConflictDetectorSettings{width}, true, 11);
  bench_build(trajs, ConflictDetectorSettings{}, false, 11);
  bench_replace(trajs, rng, points, 301);
  bench_brute(trajs);
  std::printf("target: set_trajectories + earliest_conflict under 5 ms (cpu, automatic width): %s\n",
              med < 5.0 ? "met" : "NOT met");
  return 0;
}
