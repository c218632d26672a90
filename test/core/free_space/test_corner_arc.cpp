#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "cecbs/core/random.hpp"

#include "../../support/shape_maps.hpp"
#include "corner_arc.hpp"

using namespace cecbs;
using namespace cecbs::disk_path;

namespace {

Vec2 at(const CornerArc& arc, double a) {
  return arc.c + arc.rho * Vec2(std::cos(arc.phi0 + a), std::sin(arc.phi0 + a));
}

bool in_ranges(const std::vector<Interval>& ranges, double a) {
  for (const Interval& b : ranges)
    if (a > b.lo && a < b.hi) return true;
  return false;
}

// Distance from a to the nearest end of a range.
double to_an_end(const std::vector<Interval>& ranges, double a) {
  double d = INFINITY;
  for (const Interval& b : ranges) d = std::min({d, std::abs(a - b.lo), std::abs(a - b.hi)});
  return d;
}

// At 400 angles across the arc, the ranges say "blocked" exactly where
// `blocked` does, but within 1e-9 rad of a range end.
template <class Blocked>
int check_samples(const CornerArc& arc, const std::vector<Interval>& ranges, Blocked&& blocked) {
  int hits = 0;
  for (int i = 1; i < 400; ++i) {
    const double a = arc.span * i / 400.0;
    if (to_an_end(ranges, a) < 1e-9) continue;
    const bool expected = blocked(at(arc, a));
    INFO("angle " << a << " of " << arc.span);
    CHECK(in_ranges(ranges, a) == expected);
    hits += expected ? 1 : 0;
  }
  return hits;
}

}  // namespace

TEST_CASE("corner arcs: a polygon vertex's arc runs between its edge normals", "[corner_arc]") {
  // Triangle (0, 0), (4, 0), (0, 3): interior angles pi/2 at the origin.
  //   (0, 3)
  //     |\   edge (4, 0) -> (0, 3)
  //     | \  faces up and right
  //     |__\ (4, 0)
  //   (0, 0)
  const Obstacle tri = Obstacle::polygon({Vec2(0, 0), Vec2(4, 0), Vec2(0, 3)});
  REQUIRE(corner_count(tri) == 3);
  double total = 0.0;
  for (int k = 0; k < 3; ++k) {
    const CornerArc arc = corner_arc_of(tri, k, 0.5);
    CHECK(arc.quadrant == -1);
    CHECK(arc.rho == 0.5);
    CHECK(arc.c == tri.vertices()[static_cast<std::size_t>(k)]);
    CHECK(arc.first.norm() == Approx(1.0));
    CHECK((at(arc, 0.0) - (arc.c + 0.5 * arc.first)).norm() < 1e-12);
    CHECK((at(arc, arc.span) - (arc.c + 0.5 * arc.last)).norm() < 1e-12);
    total += arc.span;
  }
  CHECK(total == Approx(2.0 * std::numbers::pi));  // the turns of a convex outline
  const CornerArc origin = corner_arc_of(tri, 0, 0.5);
  CHECK(origin.span == Approx(std::numbers::pi / 2));  // pi minus the right angle
  CHECK(origin.first.isApprox(Vec2(-1, 0)));           // the edge (0, 3) -> (0, 0) faces -x
  CHECK(origin.last.isApprox(Vec2(0, -1)));            // the edge (0, 0) -> (4, 0) faces -y
  const CornerArc tip = corner_arc_of(tri, 1, 0.5);
  CHECK(tip.span == Approx(std::numbers::pi - std::atan2(3.0, 4.0)));
  // A box's corner is its quarter; a circle's quarter has radius R + r.
  const CornerArc q1 = corner_arc_of(Obstacle(Rect{Vec2(0, 0), Vec2(2, 1)}), 1, 0.5);
  CHECK(q1.c == Vec2(0, 1));
  CHECK(q1.phi0 == std::numbers::pi / 2);
  CHECK(q1.span == std::numbers::pi / 2);
  CHECK(corner_arc_of(Obstacle::circle(Vec2(1, 1), 2.0), 3, 0.5).rho == 2.5);
}

TEST_CASE("corner arcs: the blocked ranges agree with the exact distance at every sample",
          "[corner_arc][property]") {
  // Arcs of random polygon vertices and box corners against random polygons and
  // boxes nearby, and against the bounds.
  Rng rng(5);
  int blocked = 0, free = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double r = uniform(rng, 0.3, 2.0), r_in = r * (1.0 - 1e-6);
    const Obstacle own = trial % 3 == 0
                             ? Obstacle(Rect{Vec2(0, 0), Vec2(uniform(rng, 0.5, 3), uniform(rng, 0.5, 3))})
                             : test::random_polygon(rng, Vec2(0, 0), uniform(rng, 1.0, 3.0));
    const CornerArc arc = corner_arc_of(
        own, static_cast<int>(uniform_index(rng, static_cast<std::size_t>(corner_count(own)))), r);
    const Vec2 near = arc.c + Vec2(uniform(rng, -2.5, 2.5), uniform(rng, -2.5, 2.5));
    const Obstacle other =
        trial % 2 == 0 ? test::random_polygon(rng, near, uniform(rng, 0.3, 2.0))
                       : Obstacle(Rect{near, near + Vec2(uniform(rng, 0.1, 2), uniform(rng, 0.1, 2))});
    std::vector<Interval> ranges;
    outline_ranges(arc, other, r_in, ranges);
    const int hits = check_samples(arc, ranges, [&](const Vec2& p) { return other.distance(p) < r_in; });
    blocked += hits;
    free += 399 - hits;
    const Rect bounds{arc.c - Vec2(uniform(rng, 0.0, 3.0), uniform(rng, 0.0, 3.0)),
                      arc.c + Vec2(uniform(rng, 0.0, 3.0), uniform(rng, 0.0, 3.0))};
    std::vector<Interval> outside;
    bounds_ranges(arc, bounds, r_in, outside);
    check_samples(arc, outside, [&](const Vec2& p) { return !in_shrunk_bounds(bounds, r_in, p); });
  }
  CHECK(blocked > 5000);
  CHECK(free > 5000);
}
