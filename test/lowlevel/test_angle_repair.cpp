#include <catch2/catch.hpp>

#include <vector>

#include "../support/square_map.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"

#include "angle_repair.hpp"
#include "motion_validator.hpp"
#include "path_shortcut.hpp"

using namespace cecbs;
using cecbs::test::square_map;

namespace {

Agent disk_agent(Vec2 start, Vec2 goal, double radius = 2.0) {
  Agent a;
  a.name = "a";
  a.start = start;
  a.goal = goal;
  a.body = Body::disk(radius);
  a.speed = 1.0;
  return a;
}

const TerminationCondition kNever;

}  // namespace

TEST_CASE("the minimum angle is the paper's dot-product angle", "[angle]") {
  // s --- b        right angle at b
  //       |
  //       g
  const std::vector<Vec2> right{{0, 10}, {10, 10}, {10, 0}};
  CHECK(satisfies_min_angle(right, 90.0));
  CHECK_FALSE(satisfies_min_angle(right, 90.5));
  CHECK(satisfies_min_angle({{0, 0}, {5, 0}, {10, 0}}, 179.9));
  CHECK(satisfies_min_angle({{0, 0}, {10, 0}}, 179.9));
}

// The target of a move: the foot of the perpendicular when it lies in [a, c],
// else the midpoint of [a, c].
//      b2   b    b3 (behind a)
//      |    |
//  a --F2---F------- c
TEST_CASE("a vertex moves along the perpendicular to its neighbours' segment", "[angle]") {
  const Vec2 a(0, 0), c(10, 0);
  CHECK(moved_vertex(a, {5, 5}, c, 1.0).isApprox(Vec2(5, 0)));
  CHECK(moved_vertex(a, {2, 5}, c, 1.0).isApprox(Vec2(2, 0)));
  CHECK(moved_vertex(a, {2, 5}, c, 0.5).isApprox(Vec2(2, 2.5)));
  CHECK(moved_vertex(a, {-5, 5}, c, 1.0).isApprox(Vec2(5, 0)));
  CHECK(moved_vertex(a, {2, 5}, c, 0.0) == Vec2(2, 5));
}

// Rule (1): in free space the spike b goes.
//  90 |     b
//     |    / \      angle at b: 53 degrees
//  10 | s /   \ g
TEST_CASE("angle repair removes a sharp vertex whose neighbours see each other", "[angle]") {
  const CollisionWorld world(square_map(100.0));
  const Vec2 s(10, 10), g(90, 10);
  const MotionValidator v(world, disk_agent(s, g), {}, 1e-6);
  const AngleRepairResult res = repair_angles({s, {50, 90}, g}, 90.0, v, kNever);
  REQUIRE(res.ok);
  CHECK(res.removed == 1);
  CHECK(res.moved == 0);
  CHECK(res.path == std::vector<Vec2>{s, g});
}

// Rule (2): a wall below b blocks s-g; b moves down the perpendicular to s-g
// until its angle is 90 degrees (at y = 50), and no further.
//  90 |        b
//     |       / \  .
//  50 |      / P \  .
//  40 |     / |#| \  .
//  10 | s  /  |#|  g
//   0 +---------------
TEST_CASE("angle repair moves a vertex as far as needed when it cannot be removed", "[angle]") {
  const CollisionWorld world(square_map(100.0, {Rect{{45, 0}, {55, 40}}}));
  const Vec2 s(10, 10), g(90, 10);
  const MotionValidator v(world, disk_agent(s, g), {}, 1e-6);
  const std::vector<Vec2> path{s, {50, 90}, g};
  REQUIRE(v.polyline_valid(path));
  REQUIRE_FALSE(v.segment_valid(s, g, 0.0));
  const AngleRepairResult res = repair_angles(path, 90.0, v, kNever);
  REQUIRE(res.ok);
  CHECK(res.removed == 0);
  CHECK(res.moved == 1);
  REQUIRE(res.path.size() == 3);
  CHECK(res.path[1].x() == 50.0);
  CHECK(res.path[1].y() == Approx(50.0).margin(1e-6));
  CHECK(res.path[1].y() <= 50.0);
  CHECK(angle_at(res.path, 1) >= 90.0);
  CHECK(v.polyline_valid(res.path));
}

// Rule (3): the wall reaches up to just below b; every move that would open the
// angle runs into it, so the repair fails (the planner then replans).
//  96 |        b
//  84 |       /#\  .
//     |      / # \  .
//  10 | s   /  #  \ g
TEST_CASE("angle repair fails when neither removing nor moving is valid", "[angle]") {
  const CollisionWorld world(square_map(100.0, {Rect{{48, 0}, {52, 84}}}));
  const Vec2 s(10, 10), g(90, 10);
  const MotionValidator v(world, disk_agent(s, g), {}, 1e-6);
  const std::vector<Vec2> path{s, {50, 96}, g};
  REQUIRE(v.polyline_valid(path));
  const AngleRepairResult res = repair_angles(path, 90.0, v, kNever);
  CHECK_FALSE(res.ok);
  REQUIRE(res.failed_vertex.has_value());
  CHECK(*res.failed_vertex == 1);
  CHECK(v.polyline_valid(res.path));
}

// A move shortens the path, so the agent would reach the goal earlier: with a
// disk on the goal until t = 150 (the path s-b-g arrives at 178.9, the moved
// one would at 113.1) the move is refused.
TEST_CASE("angle repair re-validates the arrival after a move", "[angle][time]") {
  const CollisionWorld world(square_map(100.0, {Rect{{45, 0}, {55, 40}}}));
  const Vec2 s(10, 10), g(90, 10);
  Constraint on_goal;
  on_goal.agent = 0;
  on_goal.path = Trajectory({TimedPoint{g, 0.0}});
  on_goal.t_from = 0.0;
  on_goal.t_to = 150.0;
  on_goal.radius = 4.0;
  const MotionValidator v(world, disk_agent(s, g), {on_goal}, 1e-6);
  const std::vector<Vec2> path{s, {50, 90}, g};
  REQUIRE(v.polyline_valid(path));
  const AngleRepairResult res = repair_angles(path, 90.0, v, kNever);
  CHECK_FALSE(res.ok);
  CHECK(res.path == path);
}

TEST_CASE("angle repair: bad alpha is named, a fired stop ends the repair", "[angle]") {
  const CollisionWorld world(square_map(100.0));
  const Vec2 s(10, 10), g(90, 10);
  const MotionValidator v(world, disk_agent(s, g), {}, 1e-6);
  const std::vector<Vec2> spike{s, {50, 90}, g};
  CHECK_THROWS_WITH(repair_angles(spike, 180.0, v, kNever),
                    Catch::Contains("min_angle_deg must be in [0, 180) (got 180)"));
  const TerminationCondition fired = TerminationCondition::predicate([] { return true; }, Status::Cancelled);
  const AngleRepairResult res = repair_angles(spike, 90.0, v, fired);
  CHECK_FALSE(res.ok);
  CHECK(res.path == spike);
}

// Property: random valid polylines among three boxes. Whenever the repair
// succeeds the path satisfies alpha, is valid, keeps its ends and is no longer;
// when it fails the path is still valid.
//  200 +-------------------+
//      |   ##        ##    |
//      | s      ##       g |
//      |        ##         |
//    0 +-------------------+
TEST_CASE("angle repair keeps paths valid and never lengthens them", "[angle][property]") {
  const CollisionWorld world(square_map(
      200.0, {Rect{{40, 120}, {70, 150}}, Rect{{90, 40}, {110, 110}}, Rect{{140, 130}, {160, 170}}}));
  const Vec2 s(15, 100), g(185, 100);
  const MotionValidator v(world, disk_agent(s, g, 3.0), {}, 1e-6);
  Rng rng(11);
  int tried = 0, repaired = 0, moved = 0;
  for (int i = 0; i < 20000 && tried < 300; ++i) {
    // A random walk of valid segments, closed by a valid segment to g.
    std::vector<Vec2> path{s};
    const int inner = 2 + static_cast<int>(uniform_index(rng, 5));
    for (int k = 0; k < inner; ++k) {
      const Vec2 p(uniform(rng, 5, 195), uniform(rng, 5, 195));
      if (v.segment_obstacle_free(path.back(), p)) path.push_back(p);
    }
    path.push_back(g);
    if (!v.polyline_valid(path) || satisfies_min_angle(path, 90.0)) continue;
    ++tried;
    for (const double alpha : {90.0, 120.0}) {
      const AngleRepairResult res = repair_angles(path, alpha, v, kNever);
      CHECK(v.polyline_valid(res.path));
      CHECK(res.path.front() == s);
      CHECK(res.path.back() == g);
      CHECK(path_length(res.path) <= path_length(path) + 1e-9);
      if (res.ok) {
        ++repaired;
        CHECK(satisfies_min_angle(res.path, alpha));
      }
      moved += res.moved > 0 ? 1 : 0;
    }
  }
  REQUIRE(tried >= 100);
  CHECK(repaired >= tried / 2);
  CHECK(moved > 0);
}
