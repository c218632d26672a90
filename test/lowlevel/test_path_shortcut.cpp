#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "../support/shortest_path_reference.hpp"
#include "../support/square_map.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"

#include "angle_repair.hpp"
#include "motion_validator.hpp"
#include "path_shortcut.hpp"

using namespace cecbs;
using cecbs::test::square_map;

namespace {

Agent disk_agent(Vec2 start, Vec2 goal, double radius = 2.0, double speed = 1.0) {
  Agent a;
  a.name = "a";
  a.start = start;
  a.goal = goal;
  a.body = Body::disk(radius);
  a.speed = speed;
  return a;
}

// A disk standing still at p during [t_from, t_to].
Constraint standing_disk(Vec2 p, double t_from, double t_to, double radius) {
  Constraint c;
  c.agent = 0;
  c.other = 1;
  c.path = Trajectory({TimedPoint{p, t_from}});
  c.t_from = t_from;
  c.t_to = t_to;
  c.radius = radius;
  return c;
}

const TerminationCondition kNever;

}  // namespace

// No obstacles: every vertex of a zigzag goes, the path becomes s-g.
//  y 40 |    b       d
//       |   / \     / \  .
//    10 | s/   \c--/   \g
TEST_CASE("vertex elimination straightens a zigzag in free space", "[shortcut]") {
  const CollisionWorld world(square_map(100.0));
  const Vec2 s(10, 10), g(90, 10);
  const MotionValidator v(world, disk_agent(s, g), {}, 1e-6);
  const std::vector<Vec2> zigzag{s, {30, 40}, {50, 10}, {60, 10}, {70, 40}, g};
  REQUIRE(v.polyline_valid(zigzag));
  const std::vector<Vec2> out = eliminate_vertices(zigzag, v, 0.0, kNever);
  REQUIRE(out.size() == 2);
  CHECK(out.front() == s);
  CHECK(out.back() == g);
}

// The angle rule: a polygonal arc turning 15 degrees per vertex over a wall
// keeps every angle >= 150 when alpha = 150, and collapses further with alpha = 0.
//          c5 c6 c7
//       c3          c9
//     c1      ##      c11      arc of radius 40 about the wall top (100, 60)
//     |       ##       |
//     s       ##       g
TEST_CASE("vertex elimination never creates an angle below alpha", "[shortcut][angle]") {
  const CollisionWorld world(square_map(200.0, {Rect{{95, 0}, {105, 60}}}));
  const Vec2 s(60, 20), g(140, 20);
  const MotionValidator v(world, disk_agent(s, g), {}, 1e-6);
  std::vector<Vec2> arc{s};
  for (int k = 0; k <= 12; ++k) {
    const double phi = std::numbers::pi - k * std::numbers::pi / 12.0;
    arc.push_back(Vec2(100, 60) + 40.0 * Vec2(std::cos(phi), std::sin(phi)));
  }
  arc.push_back(g);
  REQUIRE(v.polyline_valid(arc));
  REQUIRE(min_interior_angle(arc) >= 150.0);
  const std::vector<Vec2> strict = eliminate_vertices(arc, v, 150.0, kNever);
  const std::vector<Vec2> loose = eliminate_vertices(arc, v, 0.0, kNever);
  CHECK(v.polyline_valid(strict));
  CHECK(v.polyline_valid(loose));
  CHECK(min_interior_angle(strict) >= 150.0);
  CHECK(path_length(strict) < path_length(arc));
  CHECK(path_length(loose) <= path_length(strict) + 1e-9);
  CHECK(loose.size() < strict.size());
  // The path turns by 180 degrees in all, so 150 needs at least 6 corners.
  CHECK(strict.size() >= 8);
}

// The rest of the path arrives earlier after a shortcut: s-c is free, but
// taking it brings the agent to x = 140 at t = 130 instead of t = 163, while a
// disk stands there during [120, 140]. The vertex b must stay.
//   90 |       b
//      |     /   \  .
//   50 | s /       c ------ (X) ------ g      X = disk at (140, 50), t in [120, 140]
TEST_CASE("vertex elimination re-validates the later part with its new times", "[shortcut][time]") {
  const CollisionWorld world(square_map(200.0));
  const Vec2 s(10, 50), b(50, 90), c(90, 50), g(190, 50);
  const std::vector<Vec2> path{s, b, c, g};
  const Constraint x = standing_disk({140, 50}, 120.0, 140.0, 4.0);
  const MotionValidator constrained(world, disk_agent(s, g), {x}, 1e-6);
  REQUIRE(constrained.polyline_valid(path));
  // The shortcut itself is fine; only the retimed rest fails.
  REQUIRE(constrained.segment_valid(s, c, 0.0));
  REQUIRE_FALSE(retimed_tail_valid(constrained, path, 2, 80.0));
  // (b-g passes the disk well above it, so c may go, but b must stay.)
  const std::vector<Vec2> kept = eliminate_vertices(path, constrained, 0.0, kNever);
  REQUIRE(kept.size() >= 3);
  CHECK(kept[1] == b);
  CHECK(constrained.polyline_valid(kept));
  const MotionValidator free_agent(world, disk_agent(s, g), {}, 1e-6);
  CHECK(eliminate_vertices(path, free_agent, 0.0, kNever).size() == 2);
}

// A disk on the goal until T: a shortcut that makes the agent arrive (and park)
// before T is refused, also by the random shortcuts.
//   90 |       b
//      |     /   \  .
//   50 | s /       g(X)     X = disk at g during [0, 100]; the path s-b-g takes 113
TEST_CASE("shortcuts keep the arrival after a constraint on the goal", "[shortcut][time]") {
  const CollisionWorld world(square_map(200.0));
  const Vec2 s(10, 50), b(50, 90), g(90, 50);
  const std::vector<Vec2> path{s, b, g};
  const Constraint x = standing_disk(g, 0.0, 100.0, 4.0);
  const MotionValidator v(world, disk_agent(s, g), {x}, 1e-6);
  REQUIRE(v.polyline_valid(path));
  REQUIRE_FALSE(v.polyline_valid({s, g}));
  CHECK(eliminate_vertices(path, v, 0.0, kNever) == path);
  Rng rng(7);
  const std::vector<Vec2> out = random_shortcuts(path, v, 0.0, 500, rng, kNever);
  CHECK(v.polyline_valid(out));
  CHECK(path_length(out) / v.speed() >= 100.0);
  CHECK(path_length(out) <= path_length(path));
}

// A jagged path around one wall: shortcutting ends near the exact shortest path,
// never below it, stays valid, and the same seed gives the same path. More
// tries (same seed: the first draws are the same) and more corner-cutting
// passes never give a longer path.
//  300 +----------------------+
//      |          ##          |
//      |   s      ##      g   |
//      |          ##          |
//    0 +----------##----------+   (wall from the floor to y = 200)
TEST_CASE("shortcutting approaches the shortest path around a wall", "[shortcut][property]") {
  const Map map = square_map(300.0, {Rect{{145, 0}, {155, 200}}});
  const CollisionWorld world(map);
  const Vec2 s(60, 100), g(240, 100);
  const double r = 5.0;
  const MotionValidator v(world, disk_agent(s, g, r), {}, 1e-6);
  const double shortest = test_support::shortest_path(map, r, s, g).length;
  REQUIRE(std::isfinite(shortest));
  LowLevelSettings settings;
  settings.min_angle_deg = 0.0;
  settings.shortcut_tries = 400;
  int cases = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    // A random valid detour over the wall: points jittered around a wide arc.
    Rng jitter(seed + 100);
    std::vector<Vec2> path{s};
    for (int k = 1; k < 12; ++k) {
      const double phi = std::numbers::pi - k * std::numbers::pi / 12.0;
      Vec2 p = Vec2(150, 150) + Vec2(110 * std::cos(phi), 100 * std::sin(phi));
      p += Vec2(uniform(jitter, -8, 8), uniform(jitter, -8, 8));
      path.push_back(p);
    }
    path.push_back(g);
    if (!v.polyline_valid(path)) continue;
    ++cases;
    Rng rng_a(seed), rng_b(seed);
    const std::vector<Vec2> out = shortcut_path(path, v, settings, rng_a, kNever);
    CHECK(out == shortcut_path(path, v, settings, rng_b, kNever));
    CHECK(v.polyline_valid(out));
    CHECK(out.front() == s);
    CHECK(out.back() == g);
    CHECK(path_length(out) >= shortest * (1.0 - 1e-9));
    CHECK(path_length(out) <= shortest * 1.01);

    Rng rng_c(seed), rng_d(seed);
    const std::vector<Vec2> few = random_shortcuts(path, v, 0.0, 100, rng_c, kNever);
    const std::vector<Vec2> many = random_shortcuts(path, v, 0.0, 300, rng_d, kNever);
    CHECK(path_length(many) <= path_length(few));
    CHECK(path_length(few) <= path_length(path));
    const std::vector<Vec2> cut1 = cut_corners(few, v, 1, kNever);
    const std::vector<Vec2> cut3 = cut_corners(few, v, 3, kNever);
    CHECK(v.polyline_valid(cut3));
    CHECK(path_length(cut3) <= path_length(cut1));
    CHECK(path_length(cut1) <= path_length(few));
  }
  CHECK(cases >= 5);
}

// One corner cut: b is replaced by two points on its legs whose chord is
// parallel to a-c and grazes the box (inflated by r = 2); the angles at the new
// points exceed the one at b.
//  80 |  a ------ b           a = (10, 80), b = (80, 80), c = (80, 10)
//     |   ####    |           box [20, 60] x [20, 60]
//     |   ####    |
//  10 |           c
TEST_CASE("corner cutting replaces a vertex by a grazing chord", "[shortcut]") {
  const CollisionWorld world(square_map(100.0, {Rect{{20, 20}, {60, 60}}}));
  const Vec2 a(10, 80), b(80, 80), c(80, 10);
  const MotionValidator v(world, disk_agent(a, c), {}, 1e-6);
  const std::vector<Vec2> out = cut_corners({a, b, c}, v, 1, kNever);
  REQUIRE(out.size() == 4);
  CHECK(v.polyline_valid(out));
  // The chord is parallel to a-c ...
  const Vec2 chord = out[2] - out[1];
  CHECK(std::abs(chord.x() * (c - a).y() - chord.y() * (c - a).x()) <= 1e-9 * chord.norm() * (c - a).norm());
  // ... and passes within 0.1 of touching the inflated corner (60, 60), r = 2.
  const double gap = point_segment_distance(Vec2(60, 60), out[1], out[2]) - 2.0;
  CHECK(gap > 0.0);
  CHECK(gap < 0.1);
  CHECK(angle_at(out, 1) > angle_at({a, b, c}, 1));
  CHECK(angle_at(out, 2) > angle_at({a, b, c}, 1));
}

TEST_CASE("arc length helpers", "[shortcut]") {
  const std::vector<Vec2> p{{0, 0}, {3, 0}, {3, 0}, {3, 4}};
  const std::vector<double> s = arc_lengths(p);
  REQUIRE(s.size() == 4);
  CHECK(s[3] == Approx(7.0));
  CHECK(path_length(p) == Approx(7.0));
  CHECK(without_duplicates(p).size() == 3);
  CHECK(angle_at(without_duplicates(p), 1) == Approx(90.0));
  CHECK(min_interior_angle({{0, 0}, {1, 0}}) == 180.0);
}
