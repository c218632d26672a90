#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "../support/shape_scenes.hpp"

#include "motion_validator.hpp"

using namespace cecbs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 100 x 100 map with one box in the middle; the agent (radius 2, margin 0.5,
// so an effective radius 2.5) goes from S to G at speed 1.
//
//  100 +------------------------------+
//      |                              |
//      |            +----+            |
//   50 | S          | O  |          G |   S = (10, 50), G = (90, 50)
//      |            +----+            |   O = [40, 60] x [40, 60]
//   10 |  ....................P.....  |   P = (50, 10): point constraint
//    0 +------------------------------+
Map test_map() {
  Map m;
  m.bounds = {{0, 0}, {100, 100}};
  m.obstacles = {{{40, 40}, {60, 60}}};
  return m;
}

Agent test_agent() {
  // Built in one aggregate: GCC 12 warns falsely (-Wrestrict) on assigning a
  // short literal to a std::string member.
  return Agent{.name = "a", .start = {10, 50}, .goal = {90, 50}, .body = Body::disk(2.0), .speed = 1.0};
}

Constraint point_constraint(const Vec2& p, double t_from, double t_to, double radius) {
  Constraint c;
  c.agent = 0;
  c.other = 1;
  c.path = Trajectory({{p, 0.0}});
  c.t_from = t_from;
  c.t_to = t_to;
  c.radius = radius;
  return c;
}

}  // namespace

TEST_CASE("the inflated body is checked against obstacles and bounds", "[motion_validator]") {
  const CollisionWorld world(test_map());
  const MotionValidator mv(world, test_agent(), {}, 0.5);
  CHECK(mv.body().bounding_radius() == Approx(2.5));
  CHECK_FALSE(mv.has_constraints());
  CHECK(mv.point_clear({10, 50}));
  CHECK_FALSE(mv.point_clear({50, 50}));    // inside O
  CHECK_FALSE(mv.point_clear({37.6, 50}));  // 2.4 from O: clear for the body, not with the margin
  CHECK(mv.point_clear({37.4, 50}));
  CHECK_FALSE(mv.point_clear({2.4, 50}));  // the bounds count too
  CHECK_FALSE(mv.segment_obstacle_free({10, 50}, {90, 50}));
  CHECK(mv.segment_obstacle_free({10, 10}, {90, 10}));
  CHECK(mv.segment_valid({10, 10}, {90, 10}, 0.0));
}

// Along y = 10 from x = 10 at t_a, the agent is within 3 + 0.5 of P while
// x in (46.5, 53.5), i.e. t in t_a + (36.5, 43.5); P is forbidden during [30, 50].
TEST_CASE("segments are checked against constraints at their own times", "[motion_validator]") {
  const CollisionWorld world(test_map());
  const MotionValidator mv(world, test_agent(), {point_constraint({50, 10}, 30.0, 50.0, 3.0)}, 0.5);
  CHECK(mv.has_constraints());
  CHECK_FALSE(mv.segment_constraint_free({10, 10}, {90, 10}, 0.0));
  CHECK(mv.segment_constraint_free({10, 10}, {90, 10}, 20.0));         // passes P at t in (56.5, 63.5)
  CHECK_FALSE(mv.segment_constraint_free({10, 10}, {90, 10}, -10.0));  // (26.5, 33.5) meets 30
  CHECK_FALSE(mv.segment_valid({10, 10}, {90, 10}, 0.0));
  // The margin grows the disk: 3.2 from P violates, 3.6 does not.
  CHECK_FALSE(mv.segment_constraint_free({10, 13.2}, {90, 13.2}, 0.0));
  CHECK(mv.segment_constraint_free({10, 13.6}, {90, 13.6}, 0.0));
  // Explicit times: crossing P's disk slowly during the window.
  CHECK_FALSE(mv.motion_constraint_free({45, 10}, 30.0, {55, 10}, 45.0));
  CHECK(mv.motion_constraint_free({45, 10}, 50.5, {55, 10}, 60.0));
}

TEST_CASE("arrival is valid only if parking at the goal violates nothing", "[motion_validator]") {
  const CollisionWorld world(test_map());
  const Constraint until_100 = point_constraint({90, 50}, 0.0, 100.0, 4.0);
  const MotionValidator mv(world, test_agent(), {until_100}, 0.5);
  CHECK_FALSE(mv.arrival_valid(50.0));
  CHECK_FALSE(mv.arrival_valid(100.0));  // the window is closed
  CHECK(mv.arrival_valid(100.5));
  const MotionValidator vanish(world, test_agent(), {until_100}, 0.5, AtGoal::Vanish);
  CHECK(vanish.arrival_valid(50.0));
  const MotionValidator forever(world, test_agent(), {point_constraint({92, 50}, 10.0, kInf, 4.0)}, 0.5);
  CHECK(forever.arrival_valid(5.0) == false);  // parked from 5 on, the disk comes at 10 and stays
  CHECK_FALSE(forever.arrival_valid(1e9));
  const MotionValidator far(world, test_agent(), {point_constraint({80, 50}, 0.0, kInf, 4.0)}, 0.5);
  CHECK(far.arrival_valid(0.0));  // 10 away from the goal: no overlap ever
}

// S -> (10, 10) -> (90, 10) -> G: length 40 + 80 + 40 = 160, P passed at t ~ 80.
TEST_CASE("polylines and trajectories are validated segment by segment with the parked tail",
          "[motion_validator]") {
  const CollisionWorld world(test_map());
  const Agent agent = test_agent();
  const std::vector<Vec2> around{{10, 50}, {10, 10}, {90, 10}, {90, 50}};
  const MotionValidator free_mv(world, agent, {}, 0.5);
  CHECK(free_mv.polyline_valid(around));
  CHECK_FALSE(free_mv.polyline_valid({{10, 50}, {90, 50}}));
  CHECK(free_mv.trajectory_valid(Trajectory::from_polyline(around, agent.speed)));

  const MotionValidator at_p(world, agent, {point_constraint({50, 10}, 70.0, 90.0, 3.0)}, 0.5);
  CHECK_FALSE(at_p.polyline_valid(around));  // at P at t = 80
  CHECK(at_p.polyline_valid(around, 30.0));  // leaving 30 later: at P at t = 110
  CHECK_FALSE(at_p.trajectory_valid(Trajectory::from_polyline(around, agent.speed)));
  CHECK(at_p.trajectory_valid(Trajectory::from_polyline(around, agent.speed, 30.0)));

  // The parked tail: the goal is occupied until t = 200; arriving at 160 fails.
  const MotionValidator busy_goal(world, agent, {point_constraint({90, 50}, 0.0, 200.0, 3.0)}, 0.5);
  CHECK_FALSE(busy_goal.polyline_valid(around));
  CHECK_FALSE(busy_goal.polyline_valid(around, 41.0));  // within 3.5 of G from t = 197.5
  CHECK(busy_goal.polyline_valid(around, 44.0));
  // A polyline that stops short of the goal has no parked tail to check.
  CHECK(busy_goal.polyline_valid({{10, 50}, {10, 10}}));
  // Waiting at the start before a trajectory's first time is checked too.
  const MotionValidator busy_start(world, agent, {point_constraint({10, 50}, 5.0, 6.0, 3.0)}, 0.5);
  CHECK(busy_start.trajectory_valid(Trajectory::from_polyline(around, agent.speed, 0.0)));
  CHECK_FALSE(busy_start.trajectory_valid(Trajectory::from_polyline(around, agent.speed, 10.0)));
  CHECK(busy_start.is_goal({90, 50}));
  CHECK_FALSE(busy_start.is_goal({90, 50.001}));
}

TEST_CASE("bad validator input is named in the error", "[motion_validator]") {
  const CollisionWorld world(test_map());
  CHECK_THROWS_WITH(MotionValidator(world, test_agent(), {}, -1.0),
                    "MotionValidator: margin must be finite and >= 0 (got -1)");
  Agent slow = test_agent();
  slow.speed = 0.0;
  CHECK_THROWS_WITH(MotionValidator(world, slow, {}, 0.0),
                    "MotionValidator: agent 'a' speed must be finite and > 0 (got 0)");
  const MotionValidator mv(world, test_agent(), {}, 0.0);
  CHECK_THROWS_WITH(mv.polyline_valid({}), "MotionValidator::polyline_valid: empty polyline");
  CHECK_THROWS_WITH(mv.trajectory_valid(Trajectory()),
                    "MotionValidator::trajectory_valid: trajectory has no points");
  Constraint broken = point_constraint({0, 0}, 0.0, 1.0, 1.0);
  broken.path = Trajectory();
  CHECK_THROWS_WITH(MotionValidator(world, test_agent(), {broken}, 0.0),
                    "ConstraintIndex: constraint path: trajectory has no points");
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// The gap and the box of shape_scenes.hpp, the box from (50, 20) up to (50, 80).
Map wall_map() {
  return test::gap_wall_map();
}

Agent box_agent(HeadingMode mode, double theta = 0.0) {
  return test::gap_box({50, 20}, {50, 80}, mode, theta);
}

}  // namespace

TEST_CASE("shapes: raw segments translate along their heading and vertices turn in place",
          "[motion_validator][shapes]") {
  const CollisionWorld world(wall_map());
  const MotionValidator mv(world, box_agent(HeadingMode::Tangent), {}, 1e-6);
  REQUIRE(mv.turns());
  REQUIRE(mv.has_heading());
  CHECK(mv.edge_heading({0, 0}, {0, 5}) == Approx(kPi / 2.0));
  CHECK(mv.final_heading({{0, 0}, {3, 0}, {3, 0}}) == Approx(0.0));
  // Up through the gap, the box along the corridor: clear.
  CHECK(mv.segment_obstacle_free({50, 20}, {50, 80}));
  // Slanted by 0.6 rad the 16-long box does not fit the 10-wide gap (by 0.3 it does).
  CHECK_FALSE(mv.segment_obstacle_free({50 - 30 * std::tan(0.6), 20}, {50 + 30 * std::tan(0.6), 80}));
  CHECK(mv.segment_obstacle_free({50 - 30 * std::tan(0.3), 20}, {50 + 30 * std::tan(0.3), 80}));
  // In the gap only the inscribed disk is known to fit without a heading...
  CHECK(mv.point_clear({50, 50}));
  // ...but across the gap (heading 0) the body hits the wall.
  CHECK_FALSE(mv.pose_clear({{50, 50}, 0.0}));
  CHECK(mv.pose_clear({{50, 50}, kPi / 2.0}));
  // Turning in place: free 15 below the wall, not inside the gap.
  CHECK(mv.turn_clear({50, 28}, 0.0, kPi / 2.0));
  CHECK_FALSE(mv.turn_clear({50, 50}, kPi / 2.0, 0.0));
  CHECK(mv.turn_clear({50, 50}, kPi / 2.0, kPi / 2.0 + 2.0 * kPi));  // no turn at all, modulo 2 pi
  // The short way round: a turn of 0.1 rad, not of 2 pi - 0.1.
  CHECK(mv.turn_clear({50, 50}, kPi / 2.0 - 0.05, kPi / 2.0 + 0.05 - 2.0 * kPi));
  // A raw path that turns into the gap below it and out above it is valid;
  // one that turns inside the gap is not.
  CHECK(mv.polyline_valid({{20, 28}, {50, 28}, {50, 72}, {80, 72}}));
  CHECK_FALSE(mv.polyline_valid({{50, 28}, {50, 50}, {60, 50}}));
}

TEST_CASE("shapes: a fixed heading never turns and is checked at its theta", "[motion_validator][shapes]") {
  const CollisionWorld world(wall_map());
  const MotionValidator across(world, box_agent(HeadingMode::Fixed, 0.0), {}, 1e-6);
  CHECK_FALSE(across.turns());
  CHECK(across.edge_heading({0, 0}, {0, 5}) == 0.0);
  CHECK_FALSE(across.point_clear({50, 50}));  // exact at theta 0: across the gap
  CHECK_FALSE(across.segment_obstacle_free({50, 20}, {50, 80}));
  const MotionValidator along(world, box_agent(HeadingMode::Fixed, kPi / 2.0), {}, 1e-6);
  CHECK(along.point_clear({50, 50}));
  CHECK(along.segment_obstacle_free({50, 20}, {50, 80}));
  CHECK(along.polyline_valid({{50, 20}, {50, 50}, {50, 80}}));
}

TEST_CASE("shapes: trajectories are checked at their own headings", "[motion_validator][shapes]") {
  const CollisionWorld world(wall_map());
  const MotionValidator mv(world, box_agent(HeadingMode::Tangent), {}, 1e-6);
  std::vector<TimedPoint> up;
  for (int k = 0; k <= 60; ++k) up.push_back({{50.0, 20.0 + k}, static_cast<double>(k), kPi / 2.0});
  CHECK(mv.trajectory_valid(Trajectory(up)));
  // The same points with the body turned across the corridor halfway.
  std::vector<TimedPoint> turned = up;
  for (TimedPoint& q : turned)
    if (q.p.y() >= 35.0) q.theta = kPi / 2.0 - 1.0;
  CHECK_FALSE(mv.trajectory_valid(Trajectory(turned)));
  // Another box crossing the corridor's exit: a constraint with a body.
  Constraint c;
  c.agent = 0;
  c.other = 1;
  c.path = Trajectory({{{30, 75}, 0.0, 0.0}, {{70, 75}, 80.0, 0.0}});
  c.t_from = 0.0;
  c.t_to = kInf;
  c.radius = 0.0;
  c.body = Body::box(6.0, 2.0);
  const MotionValidator constrained(world, box_agent(HeadingMode::Tangent), {c}, 1e-6);
  CHECK(constrained.has_constraints());
  CHECK_FALSE(constrained.trajectory_valid(Trajectory(up)));  // the bodies meet for t in [46, 50]
  // A disk constraint (no body) on the same path only keeps the reference point away.
  c.body.reset();
  c.radius = 2.0;
  const MotionValidator point_only(world, box_agent(HeadingMode::Tangent), {c}, 1e-6);
  CHECK(point_only.trajectory_valid(Trajectory(up)));
}
