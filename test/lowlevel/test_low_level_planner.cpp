#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include "../support/polyline_distance.hpp"
#include "../support/shortest_path_reference.hpp"
#include "../support/square_map.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/constraint.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/smoothing/bspline_curve.hpp"
#include "cecbs/smoothing/path_smoother.hpp"

#include "angle_repair.hpp"
#include "motion_validator.hpp"

using namespace cecbs;
using cecbs::test::square_map;

namespace {

Agent disk_agent(Vec2 start, Vec2 goal, double radius = 5.0, double speed = 1.0) {
  Agent a;
  a.name = "a0";
  a.start = start;
  a.goal = goal;
  a.body = Body::disk(radius);
  a.speed = speed;
  return a;
}

LowLevelResult plan_once(const CollisionWorld& world, const Agent& agent, const std::vector<Constraint>& cs,
                         LowLevelSettings settings, std::uint64_t seed, SmoothingSettings smoothing = {}) {
  const LowLevelPlanner planner(world, settings, smoothing);
  Rng rng(seed);
  return planner.plan(agent, cs, rng, TerminationCondition());
}

// The exact check of the constraint language, independent of the planner:
// every trajectory segment and the parked tail against the constraint.
bool violates(const Trajectory& tr, const Constraint& c) {
  for (std::size_t k = 0; k + 1 < tr.size(); ++k)
    if (constraint_overlap(c, tr[k].p, tr[k].t, tr[k + 1].p, tr[k + 1].t)) return true;
  return parked_violates(c, tr.back().p, tr.back().t);
}

// What every solved plan must be: from the start at t = 0 to the goal, at the
// agent's speed, clear of every obstacle with the body itself, and (when
// smoothed) within twice the dense sampling's chord error of its curve
// everywhere: the points the curve needs, not the unit's.
void check_plan(const LowLevelResult& res, const CollisionWorld& world, const Agent& agent,
                const SmoothingSettings& smoothing = {}) {
  REQUIRE(res.status == Status::Solved);
  const Trajectory& tr = res.trajectory;
  REQUIRE(tr.size() >= 2);
  CHECK_FALSE(tr.check().has_value());
  CHECK(tr.front().p == agent.start);
  CHECK(tr.front().t == 0.0);
  CHECK(tr.back().p == agent.goal);
  CHECK(res.length == Approx(tr.length()));
  int too_far = 0, wrong_speed = 0, hits = 0;
  if (res.spline) {
    const BSplineCurve curve = BSplineCurve::from_data(*res.spline);
    const double tol =
        2.0 * kChordDeviationShare / *smoothing.resolved(agent.body.bounding_radius()).samples_per_unit;
    const int samples = 4000;
    for (int i = 0; i <= samples; ++i) {
      const double u = curve.u_min() + (curve.u_max() - curve.u_min()) * i / samples;
      too_far += test::distance_to(tr, curve.point(u)) > tol * (1.0 + 1e-6) ? 1 : 0;
    }
  }
  for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
    const double d = (tr[k + 1].p - tr[k].p).norm();
    const double dt = tr[k + 1].t - tr[k].t;
    wrong_speed += std::abs(d - agent.speed * dt) > 1e-9 * std::max(1.0, d) ? 1 : 0;
    hits += world.segment_clear(agent.body, tr[k].p, tr[k + 1].p) ? 0 : 1;
  }
  CHECK(too_far == 0);
  CHECK(wrong_speed == 0);
  CHECK(hits == 0);
}

// A map of n rectangles placed at random, none near the two corners.
Map random_rect_map(std::uint64_t seed, int n, Vec2 keep_a, Vec2 keep_b) {
  Map m = square_map(540.0);
  Rng rng(seed);
  while (static_cast<int>(m.obstacles.size()) < n) {
    const Vec2 lo(uniform(rng, 30.0, 480.0), uniform(rng, 30.0, 480.0));
    const Rect r{lo, lo + Vec2(uniform(rng, 15.0, 60.0), uniform(rng, 15.0, 60.0))};
    if (r.distance(keep_a) > 25.0 && r.distance(keep_b) > 25.0) m.obstacles.push_back(r);
  }
  return m;
}

}  // namespace

// The reference used below, checked by hand on one wall (tangents to the two
// rounded top corners, two arcs and the flat top):
//  400 +   ( )==( )        corner circles of radius r = 5 about (260, 400), (280, 400)
//      |  /  ####  \   .
//  100 | s   ####   g
TEST_CASE("the shortest-path reference is exact around one wall", "[planner][reference]") {
  const Map map = square_map(540.0, {Rect{{260, 0}, {280, 400}}});
  const Vec2 s(100, 100), g(440, 100), c1(260, 400), c2(280, 400);
  const double r = 5.0;
  const double d1 = (c1 - s).norm();
  const double tangent = std::sqrt(d1 * d1 - r * r);
  // The tangent from s leaves at atan2(300, 160) + asin(r / d1); the arc turns from there to horizontal.
  const double arc = r * (std::atan2(300.0, 160.0) + std::asin(r / d1));
  const double expected = 2.0 * (tangent + arc) + (c2 - c1).norm();
  CHECK(test_support::shortest_path(map, r, s, g).length == Approx(expected).epsilon(1e-12));
  CHECK(test_support::shortest_path(square_map(540.0), r, s, g).length == Approx(340.0).epsilon(1e-12));
}

TEST_CASE("empty map, corner to corner: within 2% of the straight line", "[planner]") {
  const CollisionWorld world(square_map(540.0));
  const Agent agent = disk_agent({20, 20}, {520, 520});
  const LowLevelResult res = plan_once(world, agent, {}, LowLevelSettings{}, 1);
  check_plan(res, world, agent);
  const double straight = (agent.goal - agent.start).norm();
  CHECK(res.length <= 1.02 * straight);
  CHECK(res.length >= straight * (1.0 - 1e-9));
  CHECK(satisfies_min_angle(res.raw_path, LowLevelSettings{}.min_angle_deg));
  // Alone, the agent takes its guide without sampling.
  CHECK(res.stats.guide_plans == 1);
  CHECK(res.stats.rrt_runs == 0);
  CHECK(res.stats.nodes_sampled == 0);
}

// One wall between start and goal: within 5% of the exact shortest path.
//  540 +------------------+
//  400 |       ##         |
//      |       ##         |
//  100 |  s    ##    g    |
//    0 +-------##---------+
TEST_CASE("one wall: within 5% of the shortest path around the inflated wall", "[planner]") {
  const Map map = square_map(540.0, {Rect{{260, 0}, {280, 400}}});
  const CollisionWorld world(map);
  const Agent agent = disk_agent({100, 100}, {440, 100});
  const double shortest = test_support::shortest_path(map, agent.radius(), agent.start, agent.goal).length;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const LowLevelResult res = plan_once(world, agent, {}, LowLevelSettings{}, seed);
    check_plan(res, world, agent);
    CHECK(res.length <= 1.05 * shortest);
    CHECK(res.length >= shortest * (1.0 - 1e-9));
  }
}

// A disk moving down across the straight line, at the crossing exactly when
// the agent would be there (t = 250): the plan detours and never overlaps it.
//  390 |          v        disk centre (270, 150) at t = 130 -> (270, 390) at t = 370
//  270 |  s ------X------ g
//  150 |          v
// Without waits (the paper's model): a detour. With waits see test_wait_timing.
TEST_CASE("a moving-disk constraint across the straight line forces a detour", "[planner][constraint]") {
  LowLevelSettings never;
  never.waiting = Waiting::Never;
  const CollisionWorld world(square_map(540.0));
  const Agent agent = disk_agent({20, 270}, {520, 270});
  Constraint c;
  c.agent = 0;
  c.other = 1;
  c.path = Trajectory({TimedPoint{{270, 150}, 130.0}, TimedPoint{{270, 390}, 370.0}});
  c.t_from = 130.0;
  c.t_to = 370.0;
  c.radius = 10.0;
  REQUIRE(violates(Trajectory::from_polyline({agent.start, agent.goal}, agent.speed), c));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const LowLevelResult res = plan_once(world, agent, {c}, never, seed);
    check_plan(res, world, agent);
    CHECK_FALSE(violates(res.trajectory, c));
    CHECK(res.length > 500.0 + 1e-6);
  }
}

// The cheapest plan first: a guide the constraint leaves clear is taken
// without sampling; one it crosses is not, and RRT* plans around it. With
// waits, a body that crosses the straight line long before the agent comes
// leaves the guide clear; one that stands on it until after the agent would
// pass makes the guide need a wait of over 1 %, so RRT* runs.
//   390 +      o  (the walker, upwards over x = 270, during [t0, t0 + 240])
//   270 | s ---+--- g
//   150 +      o
TEST_CASE("the guide is the plan when the constraints leave it clear", "[planner][guide]") {
  const CollisionWorld world(square_map(540.0));
  const Agent agent = disk_agent({20, 270}, {520, 270});
  const auto walker = [](double t0) {
    Constraint c;
    c.agent = 0;
    c.other = 1;
    c.path = Trajectory({TimedPoint{{270, 150}, t0}, TimedPoint{{270, 390}, t0 + 240.0}});
    c.t_from = t0;
    c.t_to = t0 + 240.0;
    c.radius = 10.0;
    return c;
  };
  for (const Waiting waiting : {Waiting::Never, Waiting::Allowed}) {
    INFO((waiting == Waiting::Never ? "waiting never" : "waiting allowed"));
    LowLevelSettings settings;
    settings.waiting = waiting;
    // check_plan's constant speed holds only for plans without waits.
    const auto check = [&](const LowLevelResult& res) {
      if (waiting == Waiting::Never) return check_plan(res, world, agent);
      REQUIRE(res.status == Status::Solved);
      CHECK(res.trajectory.front().p == agent.start);
      CHECK(res.trajectory.back().p == agent.goal);
    };
    const Constraint gone = walker(0.0);  // crosses y = 270 at t = 120, the agent comes at 250
    const LowLevelResult clear = plan_once(world, agent, {gone}, settings, 1);
    check(clear);
    CHECK(clear.stats.guide_plans == 1);
    CHECK(clear.stats.rrt_runs == 0);
    CHECK_FALSE(violates(clear.trajectory, gone));
    const Constraint across = walker(130.0);  // at y = 270 at t = 250, just when the agent is there
    const LowLevelResult around = plan_once(world, agent, {across}, settings, 1);
    check(around);
    CHECK(around.stats.guide_plans == 0);
    CHECK(around.stats.rrt_runs >= 1);
    CHECK_FALSE(violates(around.trajectory, across));
  }
}

// A disk on the goal until T: the agent (who never waits) reaches its goal
// after T, and never overlaps the disk before.
TEST_CASE("a constraint covering the goal until T makes the agent arrive after T", "[planner][constraint]") {
  const CollisionWorld world(square_map(540.0));
  const Agent agent = disk_agent({20, 20}, {520, 520});
  const double straight_time = (agent.goal - agent.start).norm() / agent.speed;
  Constraint c;
  c.agent = 0;
  c.path = Trajectory({TimedPoint{agent.goal, 0.0}});
  c.t_from = 0.0;
  c.t_to = 1.1 * straight_time;
  c.radius = 10.0;
  LowLevelSettings never;
  never.waiting = Waiting::Never;
  const LowLevelResult res = plan_once(world, agent, {c}, never, 5);
  check_plan(res, world, agent);
  CHECK(res.trajectory.end_time() >= c.t_to);
  CHECK_FALSE(violates(res.trajectory, c));
}

// The direct route over the wall turns by ~124 degrees; every alpha is met.
// With 150 the turn needs at least 5 interior vertices (<= 30 degrees each).
//  400 +       ##
//      |       ##
//  100 |  s    ##    g
//    0 +-------##-------
TEST_CASE("every raw path satisfies the minimum angle", "[planner][angle]") {
  const CollisionWorld world(square_map(540.0, {Rect{{265, 0}, {275, 400}}}));
  const Agent agent = disk_agent({100, 100}, {440, 100});
  for (const double alpha : {0.0, 60.0, 90.0, 120.0, 150.0}) {
    for (std::uint64_t seed = 3; seed <= 4; ++seed) {
      LowLevelSettings s;
      s.min_angle_deg = alpha;
      const LowLevelResult res = plan_once(world, agent, {}, s, seed);
      check_plan(res, world, agent);
      CHECK(satisfies_min_angle(res.raw_path, alpha));
      if (alpha == 150.0) CHECK(res.raw_path.size() >= 7);
    }
  }
}

TEST_CASE("smoothed trajectories keep clear of every obstacle on cluttered maps", "[planner][property]") {
  const Vec2 s(15, 15), g(525, 525);
  for (std::uint64_t map_seed = 1; map_seed <= 3; ++map_seed) {
    const CollisionWorld world(random_rect_map(map_seed, 20, s, g));
    const Agent agent = disk_agent(s, g);
    const LowLevelResult res = plan_once(world, agent, {}, LowLevelSettings{}, map_seed);
    check_plan(res, world, agent);
    CHECK(res.spline.has_value());
    CHECK(satisfies_min_angle(res.raw_path, 90.0));
  }
}

TEST_CASE("the same seed gives the same trajectory bit for bit", "[planner][determinism]") {
  const CollisionWorld world(random_rect_map(4, 20, {15, 15}, {525, 525}));
  const Agent agent = disk_agent({15, 15}, {525, 525});
  const LowLevelResult a = plan_once(world, agent, {}, LowLevelSettings{}, 42);
  const LowLevelResult b = plan_once(world, agent, {}, LowLevelSettings{}, 42);
  REQUIRE(a.status == Status::Solved);
  REQUIRE(a.trajectory.size() == b.trajectory.size());
  bool same = true;
  for (std::size_t k = 0; k < a.trajectory.size(); ++k)
    same = same && a.trajectory[k].p == b.trajectory[k].p && a.trajectory[k].t == b.trajectory[k].t;
  CHECK(same);
  CHECK(a.raw_path == b.raw_path);
  CHECK(a.stats.nodes_sampled == b.stats.nodes_sampled);
  // Another seed, another plan where the plan is sampled (without the guide:
  // a clear guide is the same path whatever the seed, up to its shortcuts).
  LowLevelSettings sampled;
  sampled.guide = false;
  const LowLevelResult d = plan_once(world, agent, {}, sampled, 42);
  const LowLevelResult e = plan_once(world, agent, {}, sampled, 43);
  REQUIRE(d.status == Status::Solved);
  REQUIRE(e.status == Status::Solved);
  CHECK(d.raw_path == plan_once(world, agent, {}, sampled, 42).raw_path);
  CHECK(e.raw_path != d.raw_path);
}

// RRT*'s own convergence, so without the guide (with it both budgets reach the
// shortest path's length).
TEST_CASE("a larger node budget gives shorter plans: median over 20 seeds", "[planner][property]") {
  const CollisionWorld world(random_rect_map(7, 20, {15, 15}, {525, 525}));
  const Agent agent = disk_agent({15, 15}, {525, 525});
  auto median_length = [&](std::size_t eta) {
    LowLevelSettings s;
    s.guide = false;
    s.eta_max = eta;
    s.eta_min = std::min<std::size_t>(eta, 500);
    std::vector<double> lengths;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const LowLevelResult res = plan_once(world, agent, {}, s, seed);
      REQUIRE(res.status == Status::Solved);
      lengths.push_back(res.length);
    }
    std::sort(lengths.begin(), lengths.end());
    return 0.5 * (lengths[9] + lengths[10]);
  };
  CHECK(median_length(8000) < median_length(1000));
}

// The goal sits in a closed box: every search fails, so the budget doubles
// 1000 -> 2000 -> 4000 (eta_cap), and the search at the cap ends the call
// (eta_min and max_replans are for paths that fail later steps).
//  540 +-------------+
//      |   +-----+   |
//      |   |  g  |   |
//      |   +-----+   |
//      | s           |
TEST_CASE("an unreachable goal ends Infeasible after the replans", "[planner]") {
  const CollisionWorld world(square_map(540.0, {Rect{{300, 300}, {400, 310}}, Rect{{300, 390}, {400, 400}},
                                                Rect{{300, 300}, {310, 400}}, Rect{{390, 300}, {400, 400}}}));
  const Agent agent = disk_agent({50, 50}, {350, 350});
  LowLevelSettings s;
  s.eta_max = 1000;
  s.eta_min = 500;
  s.max_replans = 2;
  s.eta_cap = 4000;
  s.smoothing_clearance = 0.0;
  const LowLevelResult res = plan_once(world, agent, {}, s, 1);
  CHECK(res.status == Status::Infeasible);
  CHECK(res.trajectory.empty());
  CHECK(res.stats.rrt_runs == 3);
  CHECK(res.stats.replans == 2);
  CHECK(res.stats.budget_growths == 2);
  CHECK(res.stats.nodes_sampled <= 1000 + 2000 + 4000);
  // With the clearance the first failure retries once at the same budget without it.
  s.smoothing_clearance = 0.5;
  CHECK(plan_once(world, agent, {}, s, 1).stats.rrt_runs == 4);
}

// Smoothing that cannot pass (one huge distance budget: every curve cuts the
// corners at the wall top, and no clearance is kept): with the fallback the raw
// path is returned, dense and valid; without it the call fails.
TEST_CASE("the raw fallback when no smoothing attempt validates", "[planner][fallback]") {
  const CollisionWorld world(square_map(540.0, {Rect{{260, 0}, {280, 400}}}));
  const Agent agent = disk_agent({100, 100}, {440, 100});
  LowLevelSettings s;
  s.eta_max = 1000;
  s.max_replans = 1;
  s.smoothing_clearance = 0.0;
  SmoothingSettings sm;
  sm.s_schedule = {1e6};
  const LowLevelResult with = plan_once(world, agent, {}, s, 2, sm);
  check_plan(with, world, agent, sm);
  CHECK_FALSE(with.spline.has_value());
  CHECK(with.stats.raw_fallbacks == 1);
  CHECK(MotionValidator(world, agent, {}, 0.0).trajectory_valid(with.trajectory));
  s.accept_raw_fallback = false;
  const LowLevelResult without = plan_once(world, agent, {}, s, 2, sm);
  CHECK(without.status == Status::Infeasible);
  CHECK(without.trajectory.empty());
  CHECK(without.stats.smoothing_tries >= 2 * without.stats.rrt_runs);
}

TEST_CASE("a fired termination condition ends the call with its reason", "[planner][termination]") {
  const CollisionWorld world(square_map(540.0));
  const Agent agent = disk_agent({20, 20}, {520, 520});
  const LowLevelPlanner planner(world, LowLevelSettings{}, SmoothingSettings{});
  auto flag = std::make_shared<std::atomic<bool>>(true);
  Rng rng(1);
  const LowLevelResult cancelled = planner.plan(agent, {}, rng, TerminationCondition::cancel_flag(flag));
  CHECK(cancelled.status == Status::Cancelled);
  CHECK(cancelled.trajectory.empty());
  const LowLevelResult timed_out = planner.plan(agent, {}, rng, TerminationCondition::time_limit(0.0));
  CHECK(timed_out.status == Status::Timeout);
  CHECK(timed_out.trajectory.empty());
}

TEST_CASE("constraints of other agents are ignored by the indexed plan", "[planner][constraint]") {
  const CollisionWorld world(square_map(540.0));
  const Agent agent = disk_agent({20, 270}, {520, 270});
  Constraint other;
  other.agent = 1;
  other.path = Trajectory({TimedPoint{{270, 270}, 0.0}});
  other.t_from = 0.0;
  other.t_to = 1e9;
  other.radius = 10.0;
  const LowLevelPlanner planner(world, LowLevelSettings{}, SmoothingSettings{});
  Rng a(9), b(9);
  const LowLevelResult indexed = planner.plan(0, agent, {other}, a, TerminationCondition());
  const LowLevelResult free = planner.plan(agent, {}, b, TerminationCondition());
  REQUIRE(indexed.status == Status::Solved);
  CHECK(indexed.raw_path == free.raw_path);
  CHECK(violates(indexed.trajectory, other));  // it does cross the ignored disk
}

TEST_CASE("bad settings and agents are named", "[planner][settings]") {
  const CollisionWorld world(square_map(540.0));
  LowLevelSettings s;
  s.eta_step = 1.5;
  CHECK_THROWS_WITH(LowLevelPlanner(world, s, SmoothingSettings{}),
                    Catch::Contains("'eta_step' must be in (0, 1) (got 1.5)"));
  SmoothingSettings sm;
  sm.samples_per_unit = 0.0;
  CHECK_THROWS_WITH(LowLevelPlanner(world, LowLevelSettings{}, sm), Catch::Contains("'samples_per_unit'"));
  const LowLevelPlanner planner(world, LowLevelSettings{}, SmoothingSettings{});
  Agent agent = disk_agent({20, 20}, {520, 520});
  agent.speed = 0.0;
  Rng rng(1);
  CHECK_THROWS_WITH(planner.plan(agent, {}, rng, TerminationCondition()),
                    Catch::Contains("agent 'a0' speed must be finite and > 0 (got 0)"));
}

TEST_CASE("start == goal: the plan is to stay", "[planner]") {
  const CollisionWorld world(square_map(540.0));
  const Agent agent = disk_agent({100, 100}, {100, 100});
  const LowLevelResult res = plan_once(world, agent, {}, LowLevelSettings{}, 1);
  REQUIRE(res.status == Status::Solved);
  REQUIRE(res.trajectory.size() == 1);
  CHECK(res.trajectory.front().p == agent.goal);
  CHECK(res.length == 0.0);
  CHECK_FALSE(res.spline.has_value());
}

// A schedule whose times fall a few ulps short on a tiny segment (as sums of
// lengths / speed can, far from t = 0) gets them rounded up; a good schedule
// and a real excess are left alone.
TEST_CASE("speed_kept rounds times up only where rounding made a segment too fast", "[low_level]") {
  const auto too_fast = [](const Trajectory& tr, double speed) {
    for (std::size_t k = 1; k < tr.size(); ++k)
      if ((tr[k].p - tr[k - 1].p).norm() > speed * (tr[k].t - tr[k - 1].t)) return true;
    return false;
  };
  const Vec2 a(270.5968062, 226.6551022);
  const Vec2 b = a + Vec2(3.046625204e-7, 0.0);
  const double t0 = 202.5477565;
  // One ulp of 202.5 is 2.8e-14: the nearest time to t0 + len is up to 1e-7 of len off.
  double t1 = t0 + (b - a).norm();
  while ((b - a).norm() <= t1 - t0) t1 = std::nextafter(t1, 0.0);
  const Trajectory rounded({{a - Vec2(100, 0), 0.0}, {a, t0}, {b, t1}, {b + Vec2(10, 0), t1 + 10.0}});
  REQUIRE(too_fast(rounded, 1.0));
  const Trajectory kept = speed_kept(rounded, 1.0);
  CHECK_FALSE(too_fast(kept, 1.0));
  REQUIRE(kept.size() == rounded.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    CHECK(kept[k].p == rounded[k].p);
    CHECK(kept[k].t >= rounded[k].t);
    CHECK(kept[k].t - rounded[k].t < 1e-12);
  }
  const Trajectory fine({{Vec2(0, 0), 0.0}, {Vec2(3, 4), 5.0}});
  CHECK(speed_kept(fine, 1.0).points()[1].t == 5.0);
  const Trajectory wrong({{Vec2(0, 0), 0.0}, {Vec2(3, 4), 4.0}});  // a real excess: 1.25 x the speed
  CHECK(speed_kept(wrong, 1.0).points()[1].t == 4.0);
}
