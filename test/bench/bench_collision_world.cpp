// Per-query cost of CollisionWorld's variants (issue 2): median ns per query of
// point_clear, segment_clear on segments of length 20 (an RRT* steer step) and
// on random segments, and clearance, on a 540 x 540 map with 20 random
// rectangles (the planner's target map) and on a 2000 x 2000 map with 1000.
//
//   build/bin/bench_collision_world [repeats]
//
// Variants: FCL's AABB tree + the closed form (the default for large maps),
// FCL's tree + FCL's narrowphase, a loop over all rectangles + the closed form
// (the default for small maps), the loop + FCL's narrowphase, and a uniform
// grid of rectangle indices + the closed form. Times are thread CPU time.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "../support/bench_clock.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

struct Segment {
  Vec2 a;
  Vec2 b;
};

Map random_map(Rng& rng, double extent, int n_rects, double max_side) {
  Map map;
  map.bounds = Rect{Vec2(0, 0), Vec2(extent, extent)};
  for (int i = 0; i < n_rects; ++i) {
    const Vec2 lo(uniform(rng, 0, extent - max_side), uniform(rng, 0, extent - max_side));
    map.obstacles.push_back(Rect{lo, lo + Vec2(uniform(rng, 5, max_side), uniform(rng, 5, max_side))});
  }
  return map;
}

// length < 0: both ends uniform in the map; otherwise a uniform start and a
// uniform direction.
std::vector<Segment> random_segments(Rng& rng, double extent, double length, int n) {
  std::vector<Segment> segments;
  for (int i = 0; i < n; ++i) {
    const Vec2 a(uniform(rng, 0, extent), uniform(rng, 0, extent));
    if (length < 0) {
      segments.push_back({a, Vec2(uniform(rng, 0, extent), uniform(rng, 0, extent))});
      continue;
    }
    const double angle = uniform(rng, 0, 2 * std::numbers::pi);
    segments.push_back({a, a + length * Vec2(std::cos(angle), std::sin(angle))});
  }
  return segments;
}

// CPU time of this thread, in ns: the machine is shared, and wall-clock time
// would count the time other processes hold the core.
double thread_cpu_ns() {
  return 1e6 * test::thread_cpu_ms();
}

// Median over `repeats` passes of the (thread CPU) time per query, in ns.
double median_ns(int repeats, const std::vector<Segment>& segments,
                 const std::function<double(const Segment&)>& query, double& sink) {
  std::vector<double> per_query;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = thread_cpu_ns();
    for (const Segment& s : segments) sink += query(s);
    per_query.push_back((thread_cpu_ns() - t0) / static_cast<double>(segments.size()));
  }
  std::nth_element(per_query.begin(), per_query.begin() + per_query.size() / 2, per_query.end());
  return per_query[per_query.size() / 2];
}

struct Variant {
  const char* name;
  CollisionWorldOptions options;
};

void bench_map(const char* title, const Map& map, double extent, int repeats, Rng& rng) {
  const Variant variants[] = {
      {"fcl-tree + closed-form", {Narrowphase::ClosedForm, Broadphase::FclTree}},
      {"fcl-tree + fcl-narrow", {Narrowphase::Fcl, Broadphase::FclTree}},
      {"loop + closed-form", {Narrowphase::ClosedForm, Broadphase::BruteForce}},
      {"loop + fcl-narrow", {Narrowphase::Fcl, Broadphase::BruteForce}},
      {"grid + closed-form", {Narrowphase::ClosedForm, Broadphase::Grid}},
  };
  const Body body = Body::disk(5.0);
  const int n_fast = 20000;
  const int n_slow = 1000;  // FCL narrowphase: ~1 us per pair
  std::printf("\n%s (%zu rectangles), body radius 5, median thread-CPU ns/query over %d passes\n", title,
              map.obstacles.size(), repeats);
  std::printf("%-24s %10s %12s %14s %12s %8s\n", "variant", "point", "segment(20)", "segment(rand)",
              "clearance(20)", "clear%");
  // The same queries for every variant (the FCL-narrowphase ones take the
  // first n_slow), so the clear% column must agree.
  const auto all_points = random_segments(rng, extent, 0.0, n_fast);
  const auto all_steps = random_segments(rng, extent, 20.0, n_fast);
  const auto all_longs = random_segments(rng, extent, -1.0, n_fast);
  for (const Variant& v : variants) {
    const CollisionWorld world(map, v.options);
    const bool slow = v.options.narrowphase == Narrowphase::Fcl;
    const int n = slow ? n_slow : n_fast;
    const std::vector<Segment> points(all_points.begin(), all_points.begin() + n);
    const std::vector<Segment> steps(all_steps.begin(), all_steps.begin() + n);
    const std::vector<Segment> longs(all_longs.begin(), all_longs.begin() + n);
    double sink = 0.0;
    auto clear = [&](const Segment& s) { return world.segment_clear(body, s.a, s.b) ? 1.0 : 0.0; };
    auto measure = [&](const Segment& s) { return std::min(world.clearance(body, s.a, s.b), 1e9); };
    const double t_point = median_ns(repeats, points, clear, sink);
    const double t_step = median_ns(repeats, steps, clear, sink);
    const double t_long = median_ns(repeats, longs, clear, sink);
    double clear_steps = 0.0;
    for (const Segment& s : steps) clear_steps += clear(s);
    const double t_clearance = median_ns(repeats, steps, measure, sink);
    std::printf("%-24s %10.0f %12.0f %14.0f %12.0f %7.1f%%%s\n", v.name, t_point, t_step, t_long, t_clearance,
                100.0 * clear_steps / n, sink < 0 ? " " : "");
  }
}

// segment_clear on 20-long steps against the obstacle count, closed form, for
// the broadphases: where the loop stops paying.
void bench_crossover(int repeats, Rng& rng) {
  const Body body = Body::disk(5.0);
  std::printf("\n540 x 540 map, segment(20), median thread-CPU ns/query by obstacle count\n");
  std::printf("%8s %10s %10s %10s\n", "rects", "fcl-tree", "loop", "grid");
  for (int n : {5, 10, 20, 32, 50, 100, 200}) {
    const Map map = random_map(rng, 540.0, n, 80.0 * std::sqrt(20.0 / n));
    const auto steps = random_segments(rng, 540.0, 20.0, 20000);
    double sink = 0.0;
    double t[3];
    const Broadphase kinds[3] = {Broadphase::FclTree, Broadphase::BruteForce, Broadphase::Grid};
    for (int k = 0; k < 3; ++k) {
      const CollisionWorld world(map, {Narrowphase::ClosedForm, kinds[k]});
      t[k] = median_ns(
          repeats, steps, [&](const Segment& s) { return world.segment_clear(body, s.a, s.b) ? 1.0 : 0.0; },
          sink);
    }
    std::printf("%8d %10.0f %10.0f %10.0f%s\n", n, t[0], t[1], t[2], sink < 0 ? " " : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  Rng rng(2024);
  const Map small = random_map(rng, 540.0, 20, 80.0);
  bench_map("540 x 540 map", small, 540.0, repeats, rng);
  const Map large = random_map(rng, 2000.0, 1000, 40.0);
  bench_map("2000 x 2000 map", large, 2000.0, repeats, rng);
  bench_crossover(repeats, rng);
  return 0;
}
