#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "../support/shortest_path_reference.hpp"

#include "rrt_star.hpp"

using namespace cecbs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMargin = 1e-6;

Map open_map() {
  Map m;
  m.bounds = {{0, 0}, {540, 540}};
  return m;
}

Agent make_agent(const Vec2& start, const Vec2& goal) {
  // Built in one aggregate: GCC 12 warns falsely (-Wrestrict) on assigning a
  // short literal to a std::string member.
  return Agent{.name = "a", .start = start, .goal = goal, .body = Body::disk(5.0), .speed = 1.0};
}

// The returned path starts at the start, ends at the goal, and every edge is
// valid at the times the agent runs it (cost / speed), parked tail included.
void check_path(const RrtResult& r, const MotionValidator& mv) {
  REQUIRE(r.status == Status::Solved);
  REQUIRE(r.path.size() >= 2);
  CHECK(r.path.front() == mv.agent().start);
  CHECK(r.path.back() == mv.agent().goal);
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < r.path.size(); ++k) {
    CHECK(mv.segment_valid(r.path[k], r.path[k + 1], s / mv.speed()));
    s += (r.path[k + 1] - r.path[k]).norm();
  }
  CHECK(s == Approx(r.cost).epsilon(1e-12));
  CHECK(mv.arrival_valid(s / mv.speed()));
  CHECK(mv.polyline_valid(r.path));
}

// Dense check of a path against a constraint, independent of the exact kernel:
// the path's body must never be closer than c.radius to the constraint's centre
// while the window is open (sampled every 0.05 time units, parked tail to t_end).
double min_clearance(const std::vector<Vec2>& path, double speed, const Constraint& c, double t_end) {
  const Trajectory tr = Trajectory::from_polyline(path, speed);
  double worst = kInf;
  for (double t = std::max(0.0, c.t_from); t <= std::min(c.t_to, t_end); t += 0.05)
    worst = std::min(worst, (tr.position_at(t) - c.path.position_at(t)).norm());
  return worst;
}

}  // namespace

// S = (20, 20) to G = (520, 520) across an empty map: the straight line, 707.1.
TEST_CASE("RRT* on an empty map comes within 3% of the straight line", "[rrt_star]") {
  const CollisionWorld world(open_map());
  const MotionValidator mv(world, make_agent({20, 20}, {520, 520}), {}, kMargin);
  LowLevelSettings settings;
  settings.keep_tree = true;
  const RrtStar rrt(mv, settings);
  Rng rng(7);
  const RrtResult r = rrt.plan(5000, rng, TerminationCondition());
  check_path(r, mv);
  const double straight = (mv.agent().goal - mv.agent().start).norm();
  CHECK(r.cost >= straight * (1 - 1e-12));
  CHECK(r.cost <= 1.03 * straight);
  CHECK(r.nodes == 5000);
  CHECK(r.tree_edges.size() == r.nodes - 1);
  CHECK(r.iterations >= r.nodes - 1);
  CHECK(r.timings.total_s > 0.0);
  CHECK(r.timings.nearest_s > 0.0);  // the split is sampled; its size is the benchmark's business
  // Without timers the split stays empty and the plan is the same.
  Rng again(7);
  const RrtResult quiet = RrtStar(mv, settings, RrtOptions{NeighborsKind::BucketGrid, 0.0, false})
                              .plan(5000, again, TerminationCondition());
  CHECK(quiet.path == r.path);
  CHECK(quiet.timings.nearest_s == 0.0);
  CHECK(quiet.timings.collision_s == 0.0);
}

//   540 +----------------------------+
//       |            ##              |
//       |            ##              |    wall W = [260, 280] x [0, 400]
//       |  S         ##          G   |    S = (100, 100), G = (440, 100)
//     0 +------------##--------------+
TEST_CASE("RRT* goes around a wall, within 5% of the exact shortest path", "[rrt_star]") {
  Map map = open_map();
  map.obstacles = {{{260, 0}, {280, 400}}};
  const CollisionWorld world(map);
  const MotionValidator mv(world, make_agent({100, 100}, {440, 100}), {}, kMargin);
  CHECK_FALSE(mv.segment_obstacle_free(mv.agent().start, mv.agent().goal));
  const double shortest = test_support::shortest_path(map, 5.0 + kMargin, {100, 100}, {440, 100}).length;
  const RrtStar rrt(mv, LowLevelSettings{});
  Rng rng(11);
  const RrtResult r = rrt.plan(5000, rng, TerminationCondition());
  check_path(r, mv);
  CHECK(r.cost >= shortest * (1 - 1e-9));
  CHECK(r.cost <= 1.05 * shortest);
  bool above_wall = false;
  for (const Vec2& p : r.path) above_wall = above_wall || p.y() > 400.0;
  CHECK(above_wall);
}

// The other agent crosses the straight line S-G at the same time as the agent
// would: it goes up x = 270 from (270, 20) at t = 0 to (270, 520) at t = 500,
// reaching y = 270 at t = 250, when the straight-line agent is at x = 270 too.
//
//        ^ other (disk radius 10)
//   S ---+--- G       S = (20, 270), G = (520, 270)
//        |
TEST_CASE("RRT* detours around a moving disk and never violates it", "[rrt_star]") {
  const CollisionWorld world(open_map());
  Constraint c;
  c.agent = 0;
  c.other = 1;
  c.path = Trajectory({{{270, 20}, 0.0}, {{270, 520}, 500.0}});
  c.t_from = 0.0;
  c.t_to = kInf;
  c.radius = 10.0;
  const MotionValidator mv(world, make_agent({20, 270}, {520, 270}), {c}, kMargin);
  CHECK_FALSE(mv.segment_constraint_free({20, 270}, {520, 270}, 0.0));
  LowLevelSettings never;  // the agent never waits (the safe-interval search is tested in test_wait_timing)
  never.waiting = Waiting::Never;
  const RrtStar rrt(mv, never);
  Rng rng(3);
  const RrtResult r = rrt.plan(5000, rng, TerminationCondition());
  check_path(r, mv);
  CHECK(r.cost > 505.0);  // the straight line (500) is forbidden: a real detour
  CHECK(min_clearance(r.path, 1.0, c, r.cost + 10.0) >= c.radius - 1e-6);
  CHECK_FALSE(constraint_overlap(c, r.path.back(), r.cost, r.path.back(), kInf).has_value());
}

// The goal is covered by a disk of radius 10 until T = 510: the agent (which
// never waits) must arrive after T, so its path is longer than 510.
TEST_CASE("RRT* arrives after a constraint covering the goal has lifted", "[rrt_star]") {
  const CollisionWorld world(open_map());
  Constraint c;
  c.agent = 0;
  c.path = Trajectory({{{520, 270}, 0.0}});
  c.t_from = 0.0;
  c.t_to = 510.0;
  c.radius = 10.0;
  const MotionValidator mv(world, make_agent({20, 270}, {520, 270}), {c}, kMargin);
  CHECK_FALSE(mv.arrival_valid(500.0));
  LowLevelSettings never;
  never.waiting = Waiting::Never;
  const RrtStar rrt(mv, never);
  Rng rng(5);
  const RrtResult r = rrt.plan(5000, rng, TerminationCondition());
  check_path(r, mv);
  CHECK(r.cost / mv.speed() > c.t_to);
  CHECK(min_clearance(r.path, 1.0, c, c.t_to) >= c.radius - 1e-6);
}

TEST_CASE("the same seed gives the same path bit for bit - a larger budget is never worse", "[rrt_star]") {
  Map map = open_map();
  map.obstacles = {{{100, 100}, {200, 300}}, {{300, 200}, {420, 260}}, {{250, 400}, {300, 540}}};
  const CollisionWorld world(map);
  const MotionValidator mv(world, make_agent({20, 20}, {520, 520}), {}, kMargin);
  const RrtStar rrt(mv, LowLevelSettings{});
  Rng a(99);
  Rng b(99);
  const RrtResult ra = rrt.plan(2000, a, TerminationCondition());
  const RrtResult rb = rrt.plan(2000, b, TerminationCondition());
  check_path(ra, mv);
  CHECK(ra.path == rb.path);
  CHECK(ra.cost == rb.cost);
  CHECK(ra.iterations == rb.iterations);
  CHECK(a() == b());  // the generators were advanced alike
  Rng c(100);
  CHECK(rrt.plan(2000, c, TerminationCondition()).path != ra.path);
  // The first n iterations do not depend on the budget, and without constraints
  // costs only fall and goal connections only accumulate.
  double previous = kInf;
  for (std::size_t eta : {300u, 1000u, 3000u}) {
    Rng rng(99);
    const RrtResult r = rrt.plan(eta, rng, TerminationCondition());
    REQUIRE(r.status == Status::Solved);
    CHECK(r.cost <= previous);
    previous = r.cost;
  }
}

// The start is boxed in by four walls (S inside, gaps smaller than the body):
//   +--------+
//   |   S    |
//   +--------+
TEST_CASE("a start enclosed by obstacles ends Infeasible after its bounded iterations", "[rrt_star]") {
  Map map = open_map();
  map.obstacles = {
      {{40, 40}, {160, 50}}, {{40, 150}, {160, 160}}, {{40, 40}, {50, 160}}, {{150, 40}, {160, 160}}};
  const CollisionWorld world(map);
  const MotionValidator mv(world, make_agent({100, 100}, {500, 500}), {}, kMargin);
  const RrtStar rrt(mv, LowLevelSettings{});
  Rng rng(1);
  const RrtResult r = rrt.plan(400, rng, TerminationCondition());
  CHECK(r.status == Status::Infeasible);
  CHECK(r.path.empty());
  CHECK(r.iterations == 20 * 400);
  CHECK(r.nodes < 400);
}

TEST_CASE("a stop condition ends the search with its own status", "[rrt_star]") {
  const CollisionWorld world(open_map());
  const MotionValidator mv(world, make_agent({20, 20}, {520, 520}), {}, kMargin);
  const RrtStar rrt(mv, LowLevelSettings{});
  Rng rng(2);
  const RrtResult expired = rrt.plan(5000, rng, TerminationCondition::time_limit(0.0));
  CHECK(expired.status == Status::Timeout);
  CHECK(expired.iterations == 0);
  // Checked every 64 iterations: a predicate true on its 4th call stops at 192.
  int calls = 0;
  const auto fourth = TerminationCondition::predicate([&calls] { return ++calls >= 4; }, Status::Timeout);
  const RrtResult r = rrt.plan(5000, rng, fourth);
  CHECK(r.status == Status::Timeout);
  CHECK(r.iterations == 192);
  auto flag = std::make_shared<std::atomic<bool>>(true);
  CHECK(rrt.plan(5000, rng, TerminationCondition::cancel_flag(flag)).status == Status::Cancelled);
}

TEST_CASE("trivial and blocked endpoints", "[rrt_star]") {
  Map map = open_map();
  map.obstacles = {{{300, 300}, {400, 400}}};
  const CollisionWorld world(map);
  const MotionValidator same(world, make_agent({50, 50}, {50, 50}), {}, kMargin);
  Rng rng(4);
  const RrtResult r = RrtStar(same, LowLevelSettings{}).plan(100, rng, TerminationCondition());
  CHECK(r.status == Status::Solved);
  CHECK(r.path == std::vector<Vec2>{{50, 50}});
  CHECK(r.cost == 0.0);
  const MotionValidator blocked(world, make_agent({50, 50}, {350, 350}), {}, kMargin);
  CHECK(RrtStar(blocked, LowLevelSettings{}).plan(100, rng, TerminationCondition()).status ==
        Status::Infeasible);
}

TEST_CASE("bad RRT* input is named in the error", "[rrt_star]") {
  const CollisionWorld world(open_map());
  const MotionValidator mv(world, make_agent({20, 20}, {520, 520}), {}, kMargin);
  const RrtStar rrt(mv, LowLevelSettings{});
  Rng rng(1);
  CHECK_THROWS_WITH(rrt.plan(1, rng, TerminationCondition()),
                    "RrtStar::plan: eta_max must be at least 2 (got 1)");
  LowLevelSettings bad;
  bad.step = -1.0;
  CHECK_THROWS_WITH(RrtStar(mv, bad), "low-level setting 'step' must be finite and > 0 (got -1)");
  CHECK_THROWS_WITH(RrtStar(mv, LowLevelSettings{}, RrtOptions{NeighborsKind::BucketGrid, -2.0, true}),
                    "RrtStar: grid_cell must be finite and >= 0 (got -2)");
}

//   100 +----------+      free area of a disk centre of radius 5:
//       |  [A]     |      (100 - 10)^2 minus the obstacles grown by 5 and
//       |  [B]     |      clipped; A and B overlap after growing.
//     0 +----------+
TEST_CASE("free area and the RRT* radius", "[rrt_star]") {
  Map map;
  map.bounds = {{0, 0}, {100, 100}};
  CHECK(free_space_area(map, 5.0) == Approx(90.0 * 90.0));
  map.obstacles = {{{20, 20}, {40, 40}}};
  CHECK(free_space_area(map, 5.0) == Approx(8100.0 - 30.0 * 30.0));
  map.obstacles.push_back(
      {{20, 42}, {40, 60}});  // grown: [15, 45] x [37, 65], overlaps A's [15, 45]^2 by 30 x 8
  CHECK(free_space_area(map, 5.0) == Approx(8100.0 - 900.0 - 30.0 * 28.0 + 30.0 * 8.0));
  map.obstacles.push_back({{-50, -50}, {150, 150}});  // covers everything
  CHECK(free_space_area(map, 5.0) == 0.0);
  CHECK(rrt_star_gamma(std::numbers::pi / 3.0) == Approx(1.01));
  double previous = kInf;
  for (std::size_t n = 3; n < 100000; n *= 3) {
    const double r = rrt_star_radius(400.0, n, 1e9);
    CHECK(r < previous);
    previous = r;
  }
  CHECK(rrt_star_radius(400.0, 10, 30.0) == 30.0);
}
