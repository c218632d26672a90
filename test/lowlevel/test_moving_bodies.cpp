// MovingBodies (moving_bodies.hpp): other agents' plans as moving obstacles
// through one shared space-time index answer every check exactly as the
// constraints that prioritized planning would make of them, given as a list;
// and setting or erasing one agent changes only that agent.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "../support/disk_agent.hpp"
#include "../support/moving_crowd.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/kinematics.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"

#include "motion_validator.hpp"
#include "wait_timing.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSize = 200.0;

// Agent 0 is planned; agents 1..n walk (moving_crowd's paths) with bodies of
// their own: disks of two sizes, and boxes where `shaped`.
struct Crowd {
  std::vector<Agent> agents;
  std::vector<std::shared_ptr<const Trajectory>> paths;  // per agent, null for agent 0
};

Crowd crowd_of(std::size_t n, bool shaped, Rng& rng) {
  const std::vector<Constraint> walks = moving_crowd(n, kSize, 1.0, rng);
  Crowd c;
  c.agents.push_back(disk_agent("a0", {10, 10}, {150, 150}, 4.0));
  c.paths.push_back(nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    Agent a = disk_agent("w" + std::to_string(i), walks[i].path.front().p, walks[i].path.back().p,
                         i % 3 == 0 ? 2.0 : 4.0);
    if (shaped && i % 2 == 0) {
      a.body = Body::box(8.0, 3.0);
      a.heading = HeadingMode::Fixed;
      a.theta = 0.5;
    }
    c.agents.push_back(a);
    c.paths.push_back(std::make_shared<const Trajectory>(walks[i].path));
  }
  return c;
}

// What prioritized planning gives agent `self` for every other agent with a
// path: trajectory_constraint's window, radius and body.
std::vector<Constraint> as_constraints(const Crowd& c, int self) {
  std::vector<Constraint> out;
  for (std::size_t j = 0; j < c.agents.size(); ++j) {
    if (!c.paths[j] || static_cast<int>(j) == self) continue;
    Constraint k;
    k.agent = self;
    k.other = static_cast<int>(j);
    k.path = *c.paths[j];
    k.t_from = std::max(0.0, k.path.start_time());
    k.t_to = kInf;
    k.radius =
        c.agents[static_cast<std::size_t>(self)].body.bounding_radius() + c.agents[j].body.bounding_radius();
    k.body = c.agents[j].body;
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace

TEST_CASE("moving bodies: every check equals the one over the plans' constraints", "[moving_bodies]") {
  const CollisionWorld world(crowd_map(kSize));
  for (const bool shaped : {false, true}) {
    Rng rng(shaped ? 17 : 9);
    Crowd c = crowd_of(120, shaped, rng);
    if (shaped) {
      c.agents[0].body = Body::box(7.0, 3.0);
      c.agents[0].heading = HeadingMode::Tangent;
    }
    MovingBodies bodies(c.agents, world.map().bounds, AtGoal::Park);
    for (std::size_t j = 1; j < c.agents.size(); ++j) bodies.set(static_cast<int>(j), c.paths[j]);
    // Agent 0 itself in the index too: it is left out as `self`.
    bodies.set(0, std::make_shared<const Trajectory>(Trajectory({{{20, 20}, 0.0, 0.0}})));
    CHECK(bodies.count() == c.agents.size());
    INFO((shaped ? "boxes among disks and boxes" : "disks among disks"));
    const MotionValidator listed(world, c.agents[0], as_constraints(c, 0), 0.1);
    const MotionValidator indexed(world, c.agents[0], {}, 0.1, AtGoal::Park, ConstraintLookup::Auto, &bodies,
                                  0);
    REQUIRE(indexed.has_constraints());
    const WaitTiming timing_listed(listed);
    const WaitTiming timing_indexed(indexed);
    std::size_t blocked = 0;
    std::size_t waits = 0;
    for (int q = 0; q < 600; ++q) {
      const CrowdMotion m = random_motion(rng, kSize);
      const double h = 0.25 * q;
      const bool clear = indexed.motion_constraint_free(Pose{m.a, h}, m.t_a, Pose{m.b, h}, m.t_b);
      CHECK(clear == listed.motion_constraint_free(Pose{m.a, h}, m.t_a, Pose{m.b, h}, m.t_b));
      CHECK(indexed.motion_constraint_free(m.a, m.t_a, m.b, m.t_b) ==
            listed.motion_constraint_free(m.a, m.t_a, m.b, m.t_b));
      CHECK(indexed.motion_constraint_free(m.a, m.t_a, m.a, kInf) ==
            listed.motion_constraint_free(m.a, m.t_a, m.a, kInf));
      blocked += clear ? 0 : 1;
      if (q % 3 != 0) continue;
      CHECK(same_intervals(timing_indexed.safe_intervals(m.a), timing_listed.safe_intervals(m.a)));
      const std::optional<double> y =
          timing_indexed.earliest_departure({m.a, h}, {m.b, h}, m.t_a, kInf, 0.0, kInf);
      const std::optional<double> y_listed =
          timing_listed.earliest_departure({m.a, h}, {m.b, h}, m.t_a, kInf, 0.0, kInf);
      CHECK(y.has_value() == y_listed.has_value());
      if (y && y_listed) CHECK(*y == *y_listed);
      waits += y && *y > m.t_a ? 1 : 0;
    }
    // The test means something: the crowd blocks motions and makes agents wait.
    CHECK(blocked > 50);
    CHECK(blocked < 590);
    CHECK(waits >= 3);
    for (double t = 0.0; t < 400.0; t += 13.0)
      CHECK(indexed.arrival_valid(t, 0.2) == listed.arrival_valid(t, 0.2));
  }
}

TEST_CASE("moving bodies: a plan among them is the plan among their constraints", "[moving_bodies]") {
  const CollisionWorld world(crowd_map(kSize));
  Rng rng(4);
  const Crowd c = crowd_of(60, false, rng);
  MovingBodies bodies(c.agents, world.map().bounds, AtGoal::Park);
  for (std::size_t j = 1; j < c.agents.size(); ++j) bodies.set(static_cast<int>(j), c.paths[j]);
  LowLevelSettings low;
  low.eta_max = 600;
  low.eta_min = 150;
  for (const Waiting waiting : {Waiting::Allowed, Waiting::Never}) {
    low.waiting = waiting;
    const LowLevelPlanner planner(world, low, SmoothingSettings{});
    Rng r1(7);
    Rng r2(7);
    const LowLevelResult a = planner.plan(c.agents[0], as_constraints(c, 0), r1, TerminationCondition());
    const LowLevelResult b = planner.plan(c.agents[0], {}, &bodies, 0, r2, TerminationCondition());
    REQUIRE(a.status == Status::Solved);
    REQUIRE(b.status == Status::Solved);
    REQUIRE(a.trajectory.size() == b.trajectory.size());
    for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
      CHECK(a.trajectory[k].p == b.trajectory[k].p);
      CHECK(a.trajectory[k].t == b.trajectory[k].t);
    }
  }
}

TEST_CASE("moving bodies: set and erase change one agent only", "[moving_bodies]") {
  const CollisionWorld world(crowd_map(kSize));
  Rng rng(2);
  Crowd c = crowd_of(40, false, rng);
  MovingBodies bodies(c.agents, world.map().bounds, AtGoal::Park);
  for (std::size_t j = 1; j < c.agents.size(); ++j) bodies.set(static_cast<int>(j), c.paths[j]);
  // Erase half, move some others elsewhere in time: checks follow the new set.
  for (std::size_t j = 1; j < c.agents.size(); ++j) {
    if (j % 2 == 0) {
      bodies.erase(static_cast<int>(j));
      c.paths[j] = nullptr;
    } else if (j % 3 == 0) {
      std::vector<TimedPoint> later = c.paths[j]->points();
      for (TimedPoint& q : later) q.t += 50.0;
      c.paths[j] = std::make_shared<const Trajectory>(std::move(later));
      bodies.set(static_cast<int>(j), c.paths[j]);
    }
  }
  bodies.erase(2);  // already erased: nothing
  CHECK(bodies.count() == 20);
  CHECK(bodies.trajectory(2) == nullptr);
  CHECK_THROWS_AS(bodies.set(0, nullptr), std::invalid_argument);
  CHECK_THROWS_AS(bodies.set(99, c.paths[1]), std::out_of_range);
  const MotionValidator listed(world, c.agents[0], as_constraints(c, 0), 0.1);
  const MotionValidator indexed(world, c.agents[0], {}, 0.1, AtGoal::Park, ConstraintLookup::Auto, &bodies,
                                0);
  const WaitTiming timing_listed(listed);
  const WaitTiming timing_indexed(indexed);
  for (int q = 0; q < 400; ++q) {
    const CrowdMotion m = random_motion(rng, kSize);
    CHECK(indexed.motion_constraint_free(m.a, m.t_a, m.b, m.t_b) ==
          listed.motion_constraint_free(m.a, m.t_a, m.b, m.t_b));
    CHECK(same_intervals(timing_indexed.safe_intervals(m.a), timing_listed.safe_intervals(m.a)));
  }
}

// A car (disk of radius 0.5) drives the arc from (0, 0) heading 45 deg to
// (10, 0) heading -45 deg, 2.07 above its chord at its middle (t = 10):
//
//   2.07 |        . - ~ - .          the arc
//    1.5 |     .      x      .       x: a disk standing at (5, 1.5)
//      0 +--o-------------------o--  the chord
//        0                      10
// A disk of radius 0.5 standing at (5, 1.5) is met by the arc (0.57 away at
// t = 10), not by the chord (1.5): the checks follow the arc.
TEST_CASE("moving bodies: a holonomic agent's checks meet a car on its arcs", "[moving_bodies][car]") {
  const double pi = std::numbers::pi;
  const CollisionWorld world(Map{Rect{Vec2(-20, -20), Vec2(30, 30)}, {}});
  std::vector<Agent> agents{disk_agent("a0", {5, 1.5}, {5, 1.5}, 0.5),
                            disk_agent("car", {0, 0}, {10, 0}, 0.5)};
  agents[1].kinematics = Kinematics::car(5.0, false);
  MovingBodies bodies(agents, world.map().bounds, AtGoal::Vanish);
  const double len = arc_length(Vec2(0, 0), Vec2(10, 0), -pi / 2);
  bodies.set(1, std::make_shared<const Trajectory>(
                    std::vector<TimedPoint>{{{0, 0}, 0.0, pi / 4}, {{10, 0}, len, -pi / 4}},
                    Trajectory::Segments::Arcs));
  CHECK(bodies.check_body(1).bounding_radius() == Approx(0.5 * (1 + MovingBodies::kCarChordRadii)));
  for (const auto& [where, met] : {std::pair{Vec2(5, 1.5), true}, std::pair{Vec2(5, -1.2), false}}) {
    agents[0].start = agents[0].goal = where;
    const MotionValidator v(world, agents[0], {}, 0.0, AtGoal::Vanish, ConstraintLookup::Auto, &bodies, 0);
    CHECK(v.trajectory_valid(Trajectory({{where, 0.0}, {where, 2 * len}})) == !met);
    // The same as a constraint (the constraint tree's way).
    Constraint c;
    c.agent = 0;
    c.other = 1;
    c.path = *bodies.trajectory(1);
    c.t_from = 0.0;
    c.t_to = len;
    c.radius = 1.0;
    c.body = Body::disk(0.5);
    const MotionValidator w(world, agents[0], {c}, 0.0, AtGoal::Vanish);
    CHECK(w.trajectory_valid(Trajectory({{where, 0.0}, {where, 2 * len}})) == !met);
  }
}
