#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "../support/disk_agent.hpp"
#include "../support/shape_maps.hpp"
#include "../support/square_map.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"
#include "cecbs/lowlevel/guide.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"

using namespace cecbs;
using cecbs::test::square_map;

namespace {

Map random_map(std::uint64_t seed, int n, Vec2 keep_a, Vec2 keep_b) {
  Map m = square_map(540.0);
  Rng rng(seed);
  while (static_cast<int>(m.obstacles.size()) < n) {
    const Vec2 lo(uniform(rng, 20.0, 480.0), uniform(rng, 20.0, 480.0));
    const Rect r{lo, lo + Vec2(uniform(rng, 10.0, 70.0), uniform(rng, 10.0, 70.0))};
    if (r.distance(keep_a) > 12.0 && r.distance(keep_b) > 12.0) m.obstacles.push_back(r);
  }
  return m;
}

// Ten horizontal walls, each open at the end opposite the one before: the
// only way from the bottom to the top winds through ten turns.
Map serpentine(double gap) {
  Map m = square_map(540.0);
  for (int k = 0; k < 10; ++k) {
    const double y = 40.0 + 48.0 * k;
    if (k % 2 == 0)
      m.obstacles.push_back(Rect{{0.0, y}, {540.0 - gap, y + 8.0}});
    else
      m.obstacles.push_back(Rect{{gap, y}, {540.0, y + 8.0}});
  }
  return m;
}

LowLevelResult plan_once(const CollisionWorld& world, const Agent& agent, const LowLevelSettings& settings,
                         std::uint64_t seed) {
  const LowLevelPlanner planner(world, settings, SmoothingSettings{});
  Rng rng(seed);
  return planner.plan(agent, {}, rng, TerminationCondition());
}

void check_valid(const CollisionWorld& world, const Agent& agent, const LowLevelResult& res) {
  REQUIRE(res.status == Status::Solved);
  const Trajectory& tr = res.trajectory;
  CHECK(tr.front().p == agent.start);
  CHECK(tr.back().p == agent.goal);
  int hits = 0;
  for (std::size_t k = 0; k + 1 < tr.size(); ++k)
    hits += world.segment_clear(agent.body, tr[k].p, tr[k + 1].p) ? 0 : 1;
  CHECK(hits == 0);
}

}  // namespace

TEST_CASE("guide: the tangent polyline keeps clear of every inflated obstacle", "[guide]") {
  const double r = 5.0;
  int with_arcs = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Vec2 s(15.0, 15.0), g(525.0, 525.0);
    const Map map = random_map(seed, 25, s, g);
    const ShortestPath path = shortest_disk_path(map, r, s, g);
    if (!std::isfinite(path.length)) continue;
    REQUIRE(path.arc_centres.size() + 1 == path.waypoints.size());
    const std::vector<Vec2> poly = tangent_polyline(path, r, 0.2);
    CHECK(poly.front() == s);
    CHECK(poly.back() == g);
    double length = 0.0;
    for (std::size_t k = 1; k < poly.size(); ++k) length += (poly[k] - poly[k - 1]).norm();
    // Longer than the path, by at most tan(0.1) / 0.1 - 1 on the arcs.
    CHECK(length >= path.length * (1.0 - 1e-12));
    CHECK(length <= path.length * (1.0 + 0.0034));
    with_arcs += poly.size() > path.waypoints.size() ? 1 : 0;
    // Clear for a disk a hair smaller than the one the path was found for.
    const CollisionWorld world(map);
    int hits = 0;
    for (std::size_t k = 0; k + 1 < poly.size(); ++k)
      hits += world.segment_clear(Body::disk(r * (1.0 - 1e-7)), poly[k], poly[k + 1]) ? 0 : 1;
    CHECK(hits == 0);
  }
  CHECK(with_arcs >= 10);
  CHECK_THROWS_AS(tangent_polyline(ShortestPath{}, r, 0.0), std::invalid_argument);
  CHECK(tangent_polyline(ShortestPath{}, r, 0.2).empty());
}

TEST_CASE("guide: on circle and polygon maps every edge keeps clear of the true shapes", "[guide][shapes]") {
  // The guide wraps the circles and polygons themselves, and its polyline
  // keeps the radius from every one of them: exact segment distances, and the
  // collision world's check of the disk along each edge.
  Rng rng(61);
  int guided = 0, wrapped = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Map map = test::random_shape_map(rng, 80.0, 60.0, 18, 6.0);
    const double r = uniform(rng, 0.5, 2.0);
    GuideCache cache(map);
    const Vec2 s = test::random_free_point(rng, map, r + 0.1), g = test::random_free_point(rng, map, r + 0.1);
    const auto guide = cache.guide(r, s, g);
    if (!guide) continue;
    ++guided;
    wrapped += guide->points.size() > 2 ? 1 : 0;
    CHECK(guide->points.front() == s);
    CHECK(guide->points.back() == g);
    const CollisionWorld world(map);
    for (std::size_t k = 0; k + 1 < guide->points.size(); ++k) {
      INFO("trial " << trial << " edge " << k);
      CHECK(world.segment_clear(Body::disk(r), guide->points[k], guide->points[k + 1]));
      for (const Obstacle& o : map.obstacles) {
        INFO("obstacle " << o.describe());
        CHECK(o.segment_distance(guide->points[k], guide->points[k + 1]) > r);
      }
    }
  }
  CHECK(guided > 15);
  CHECK(wrapped > 10);
}

TEST_CASE("guide: an obstacle over a polygon's vertex sends it round both", "[guide][shapes]") {
  // The apex arc between the tangents from S and to G would pass within the
  // radius of the small triangle above it; the guide must go over that one.
  //
  //                  ^  small triangle (0, 8.5) (0.3, 9) (-0.3, 9)
  //                  ^  apex (0, 5)
  //   S (-20, -5)   / .   G (20, -5)
  //                /___.  base (-10, -30) (10, -30)
  Map m;
  m.bounds = {Vec2(-50, -50), Vec2(50, 50)};
  m.obstacles = {Obstacle::polygon({Vec2(-10, -30), Vec2(10, -30), Vec2(0, 5)}),
                 Obstacle::polygon({Vec2(0, 8.5), Vec2(0.3, 9), Vec2(-0.3, 9)})};
  const double r = 2.0;
  GuideCache cache(m);
  const auto guide = cache.guide(r, Vec2(-20, -5), Vec2(20, -5));
  REQUIRE(guide);
  for (std::size_t k = 0; k + 1 < guide->points.size(); ++k)
    for (const Obstacle& o : m.obstacles) {
      INFO("edge " << k << " obstacle " << o.describe());
      CHECK(o.segment_distance(guide->points[k], guide->points[k + 1]) > r);
    }
}

TEST_CASE("guide: computed once per radius, start and goal, and null when there is no path", "[guide]") {
  const Map map = square_map(100.0, {Rect{{40.0, 0.0}, {60.0, 100.0}}});
  GuideCache cache(map);
  const auto a = cache.guide(2.0, {10.0, 50.0}, {30.0, 80.0});
  REQUIRE(a);
  CHECK(a->points.front() == Vec2(10.0, 50.0));
  CHECK(a->points.back() == Vec2(30.0, 80.0));
  CHECK(a->length() == Approx((Vec2(20.0, 30.0)).norm()));
  CHECK(cache.guide(2.0, {10.0, 50.0}, {30.0, 80.0}) == a);        // the same object
  CHECK(cache.guide(2.0, {10.0, 50.0}, {80.0, 50.0}) == nullptr);  // the wall spans the map
  CHECK(a->at(0.0) == a->points.front());
  CHECK((a->at(a->length()) - a->points.back()).norm() < 1e-12);
}

// Property: with no constraints the plan is valid and no longer than the
// guide (within what smoothing and the tangent polyline add: 0.5%).
TEST_CASE("guide: without constraints the plan is never longer than the guide", "[guide][planner]") {
  const double r = 5.0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng pick(seed);
    const Vec2 s(uniform(pick, 15.0, 100.0), uniform(pick, 15.0, 525.0));
    const Vec2 g(uniform(pick, 440.0, 525.0), uniform(pick, 15.0, 525.0));
    const Map map = random_map(seed + 100, 30, s, g);
    const double shortest = shortest_disk_path(map, r, s, g).length;
    if (!std::isfinite(shortest)) continue;
    const CollisionWorld world(map);
    const Agent agent = test::disk_agent("a0", s, g, r);
    const LowLevelResult res = plan_once(world, agent, LowLevelSettings{}, seed);
    check_valid(world, agent, res);
    CHECK(res.length <= shortest * 1.005);
    CHECK(res.length >= shortest * (1.0 - 1e-9));
  }
}

TEST_CASE("guide: a maze of ten turns is solved on every seed with the default budget", "[guide][planner]") {
  const Map map = serpentine(40.0);
  const CollisionWorld world(map);
  const Agent agent = test::disk_agent("a0", {270.0, 15.0}, {270.0, 525.0}, 5.0);
  const double shortest = shortest_disk_path(map, 5.0, agent.start, agent.goal).length;
  REQUIRE(std::isfinite(shortest));
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const LowLevelResult res = plan_once(world, agent, LowLevelSettings{}, seed);
    check_valid(world, agent, res);
    CHECK(res.length <= shortest * 1.005);
    CHECK(res.stats.budget_growths == 0);
  }
}

// Without the guide a narrow maze needs more nodes than eta_max: the budget
// doubles until the tree reaches the goal.
TEST_CASE("guide: without it the budget grows until a path is found", "[guide][planner]") {
  const CollisionWorld world(serpentine(22.0));
  const Agent agent = test::disk_agent("a0", {270.0, 15.0}, {270.0, 525.0}, 5.0);
  LowLevelSettings s;
  s.guide = false;
  s.eta_max = 2000;
  const LowLevelResult res = plan_once(world, agent, s, 1);
  check_valid(world, agent, res);
  CHECK(res.stats.budget_growths >= 1);
  CHECK(res.stats.nodes_sampled > s.eta_max);
  // The same scene with the guide needs no growth.
  s.guide = true;
  const LowLevelResult guided = plan_once(world, agent, s, 1);
  check_valid(world, agent, guided);
  CHECK(guided.stats.budget_growths == 0);
}
