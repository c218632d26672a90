#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/free_space/scenario_generator.hpp"

#include "../../support/disk_agent.hpp"
#include "../../support/shape_maps.hpp"

using namespace cecbs;

namespace {

using test::disk_agent;

// 100 x 100 with one wall [45, 55] x [0, wall_top] standing on the bottom side.
Scenario wall_scene(double wall_top) {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(100, 100)};
  s.map.obstacles.push_back({Vec2(45, 0), Vec2(55, wall_top)});
  return s;
}

// The bound of the agent from (20, 20) to (80, 20) with r = 5 over a wall up to
// y = 60, by hand:
//
//   y                  T0 ____ T1            The centre goes up the tangent from
//   65 . . . . . . . . .(    )  . . .        S to the circle of radius 5 about
//   60           T ->  / +--+ \  <- T'       the wall corner C = (45, 60), round
//                     /  |  |  \             its arc to the top point T0 =
//                    /   |  |   \            (45, 65), along the flat top to T1
//                   /    |  |    \           = (55, 65) and down the mirror image.
//   20            S      |  |     G
//    0 ------------------+--+--------        |C - S| = |(25, 40)| = sqrt(2225)
//                  20   45  55   80  x       tangent = sqrt(2225 - 25) = sqrt(2200)
//
// The tangent point T sits at angle pi + atan(40/25) - acos(5 / sqrt(2225))
// about C (the direction towards S turned back by the tangent angle), so the
// arc from T to T0 (angle pi/2) sweeps pi/2 + atan2(40, 25) - acos(5 / sqrt(2225)).
double wall_answer() {
  const double tangent = std::sqrt(2200.0);
  const double sweep = std::numbers::pi / 2.0 + std::atan2(40.0, 25.0) - std::acos(5.0 / std::sqrt(2225.0));
  return 2.0 * (tangent + 5.0 * sweep) + 10.0;
}

double polyline_length(const std::vector<Vec2>& p) {
  double out = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) out += (p[i] - p[i - 1]).norm();
  return out;
}

}  // namespace

TEST_CASE("an unobstructed agent's bound is its straight line", "[lower_bound]") {
  //   +-------------------+ 100
  //   |       +----+      |
  //   |       |    |      |     obstacle [40, 60] x [30, 70]
  //   |       +----+      |
  //   |  s ------------ g |     y = 10, r = 5: 20 below the obstacle
  //   +-------------------+
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(100, 100)};
  s.map.obstacles.push_back({Vec2(40, 30), Vec2(60, 70)});
  s.agents.push_back(disk_agent("a0", Vec2(10, 10), Vec2(90, 10), 5.0));
  const LowerBound b = lower_bound(s);
  REQUIRE(b.agents.size() == 1);
  CHECK(b.agents[0].reachable);
  CHECK(b.agents[0].length == Approx(80.0).epsilon(1e-12));
  CHECK(b.sum == b.agents[0].length);
}

TEST_CASE("one wall: tangents and the arcs round its rounded corners, as computed by hand", "[lower_bound]") {
  Scenario s = wall_scene(60.0);
  s.agents.push_back(disk_agent("a0", Vec2(20, 20), Vec2(80, 20), 5.0));
  const LowerBound b = lower_bound(s);
  CHECK(b.agents[0].reachable);
  CHECK(b.agents[0].length == Approx(wall_answer()).epsilon(1e-9));
  // A hand-made plan that clears the wall by more than r is never shorter:
  //   (20, 20) -> (38, 68) -> (62, 68) -> (80, 20); its closest approach is 9.4
  //   to the corner (45, 60), and y = 68 is 8 above the wall.
  const std::vector<Vec2> plan{{20, 20}, {38, 68}, {62, 68}, {80, 20}};
  const Vec2 wall[] = {{45, 0}, {45, 60}, {55, 60}, {55, 0}};
  for (std::size_t i = 1; i < plan.size(); ++i)
    for (int k = 0; k < 3; ++k)
      CHECK(segment_segment_distance(plan[i - 1], plan[i], wall[k], wall[k + 1]) > 5.0);
  CHECK(polyline_length(plan) >= b.sum);
}

TEST_CASE("two agents: the sum of two known lengths, with one graph per radius", "[lower_bound]") {
  // a0 (r = 3) runs straight above the wall top (y = 85, 25 above it);
  // a1 (r = 5) has the one-wall answer.
  Scenario s = wall_scene(60.0);
  s.agents.push_back(disk_agent("a0", Vec2(10, 85), Vec2(90, 85), 3.0));
  s.agents.push_back(disk_agent("a1", Vec2(20, 20), Vec2(80, 20), 5.0));
  const LowerBound b = lower_bound(s);
  REQUIRE(b.agents.size() == 2);
  CHECK(b.agents[0].length == Approx(80.0).epsilon(1e-12));
  CHECK(b.agents[1].length == Approx(wall_answer()).epsilon(1e-9));
  CHECK(b.sum == Approx(80.0 + wall_answer()).epsilon(1e-9));
}

TEST_CASE("an unreachable goal gives reachable = false and an infinite bound", "[lower_bound]") {
  // The wall spans the full height: nothing passes.
  Scenario s = wall_scene(100.0);
  s.agents.push_back(disk_agent("left", Vec2(10, 10), Vec2(30, 90), 5.0));
  s.agents.push_back(disk_agent("across", Vec2(20, 50), Vec2(80, 50), 5.0));
  const LowerBound b = lower_bound(s);
  CHECK(b.agents[0].reachable);
  CHECK(b.agents[0].length == Approx(std::hypot(20.0, 80.0)));
  CHECK_FALSE(b.agents[1].reachable);
  CHECK(std::isinf(b.agents[1].length));
  CHECK(std::isinf(b.sum));
}

TEST_CASE("a gap of exactly 2r is passable (touching counts), a narrower one is not", "[lower_bound]") {
  //   100 +----------------+
  //       |     gap 8      |    the wall [45, 55] x [0, 92] leaves 8 above it
  //    92 |    +----+      |
  //       |  s |    |  g   |
  //     0 +----+----+------+
  for (const double r : {3.0, 4.0, 4.5}) {
    Scenario s = wall_scene(92.0);
    s.agents.push_back(disk_agent("a", Vec2(20, 20), Vec2(80, 20), r));
    const LowerBound b = lower_bound(s);
    INFO("r = " << r);
    CHECK(b.agents[0].reachable == (r <= 4.0));
    if (r <= 4.0) CHECK(b.agents[0].length > 2.0 * (92.0 + r - 20.0));  // up above y = 92 + r and back down
  }
}

TEST_CASE("star3: the mirror-image agents have equal bounds, the free one its straight line",
          "[lower_bound]") {
  const Scenario s = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml");
  const LowerBound b = lower_bound(s);
  REQUIRE(b.agents.size() == 3);
  CHECK(b.agents[0].length == Approx(440.0).epsilon(1e-12));
  CHECK(b.agents[1].length == Approx(b.agents[2].length).epsilon(1e-9));
  CHECK(b.agents[1].length > (s.agents[1].goal - s.agents[1].start).norm());
  CHECK(b.sum == Approx(b.agents[0].length + b.agents[1].length + b.agents[2].length));
}

TEST_CASE("generated scenarios with the bound's reachability have finite bounds",
          "[lower_bound][generator]") {
  GeneratorSettings g;
  g.width = 200;
  g.height = 150;
  g.obstacles = 30;
  g.obstacle_min = 5;
  g.obstacle_max = 50;
  g.agents = 8;
  g.radius_min = 2;
  g.radius_max = 5;
  const ReachabilityCheck reachable = make_reachability_check();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng(seed);
    const Scenario s = generate_scenario(g, rng, reachable);
    INFO("seed " << seed);
    CHECK(find_scenario_problems(s).empty());
    const LowerBound b = lower_bound(s);
    for (const AgentBound& a : b.agents) CHECK(a.reachable);
    CHECK(std::isfinite(b.sum));
  }
  // The check itself: the full-height wall separates the two sides.
  const Scenario walled = wall_scene(100.0);
  CHECK(reachable(walled.map, disk_agent("a", Vec2(10, 10), Vec2(30, 90), 5.0)));
  CHECK_FALSE(reachable(walled.map, disk_agent("a", Vec2(20, 50), Vec2(80, 50), 5.0)));
}

TEST_CASE("the bound refuses maps it cannot use", "[lower_bound][errors]") {
  Scenario s = wall_scene(60.0);
  s.map.obstacles.push_back({Vec2(10, 10), Vec2(5, 20)});
  s.agents.push_back(disk_agent("a", Vec2(20, 50), Vec2(80, 50), 5.0));
  CHECK_THROWS_WITH(lower_bound(s), "DiskShortestPaths: obstacle 1 must be finite with min <= max");
}

TEST_CASE("lower bound: a shaped body is bounded by its inscribed disk", "[lower_bound][shapes]") {
  // A box whose inscribed radius is 5 has the bound of the disk of radius 5:
  // every valid motion of the box is one of that disk (the box contains it at
  // every heading).
  Scenario s = wall_scene(60.0);
  Agent a = disk_agent("box", Vec2(20, 20), Vec2(80, 20), 5.0);
  a.body = Body::box(16.0, 10.0);
  s.agents = {a};
  const LowerBound b = lower_bound(s);
  REQUIRE(b.agents.size() == 1);
  CHECK(b.agents[0].reachable);
  CHECK(b.agents[0].length == Approx(wall_answer()).epsilon(1e-9));
  CHECK(make_reachability_check()(s.map, a));
}

namespace {

// The bound's reachability with the tangent graphs alone (one per radius of the
// one map a generator run uses): what make_reachability_check must agree with.
ReachabilityCheck exact_reachability() {
  auto graphs = std::make_shared<std::map<double, DiskShortestPaths>>();
  return [graphs](const Map& map, const Agent& a) {
    const double r = a.body.inscribed_radius();
    auto it = graphs->find(r);
    if (it == graphs->end()) it = graphs->emplace(r, DiskShortestPaths(map, r)).first;
    return std::isfinite(it->second.shortest_path(a.start, a.goal).length);
  };
}

}  // namespace

TEST_CASE("the grid-first reachability generates what the exact one does", "[lower_bound][generator]") {
  // Open and crowded maps, one radius and a range: the same draws and answers,
  // so the same file. Some pairs must be refused (the crowded maps), or the
  // comparison would not test the answers at all.
  struct Case {
    double size;
    int obstacles;
    double side_max, r_min, r_max;
  };
  int refused = 0;
  for (const Case& c : {Case{300, 40, 40, 3, 3}, Case{200, 120, 25, 1, 4}, Case{150, 200, 12, 2, 2},
                        Case{400, 300, 30, 1.5, 6}}) {
    GeneratorSettings g;
    g.width = g.height = c.size;
    g.obstacles = c.obstacles;
    g.obstacle_min = 2;
    g.obstacle_max = c.side_max;
    g.agents = 12;
    g.radius_min = c.r_min;
    g.radius_max = c.r_max;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      INFO("size " << c.size << " obstacles " << c.obstacles << " seed " << seed);
      const ReachabilityCheck exact = exact_reachability();
      const ReachabilityCheck counting = [&](const Map& m, const Agent& a) {
        const bool ok = exact(m, a);
        refused += ok ? 0 : 1;
        return ok;
      };
      Rng rng_exact(seed), rng_fast(seed);
      const Scenario by_exact = generate_scenario(g, rng_exact, counting);
      const Scenario by_grid = generate_scenario(g, rng_fast, make_reachability_check());
      CHECK(scenario_to_yaml(by_grid) == scenario_to_yaml(by_exact));
    }
  }
  CHECK(refused > 0);
}

TEST_CASE("past the exact limit a pair the grid cannot confirm is refused", "[lower_bound]") {
  // The wall up to y = 60 leaves a 30-wide way over it (r = 5), which the grid
  // confirms; a gap of 11 in a full wall is open for r = 5 (the tangent graph
  // finds it) but too narrow for the grid, so only the exact check says yes.
  //
  //   y 100 +----------+--+----------+
  //         |          |  |          |
  //    55.5 |          +--+          |    gap 44.5 .. 55.5 in the wall [45, 55]
  //    44.5 |  a       +--+      b   |
  //         |          |  |          |
  //       0 +----------+--+----------+
  Scenario open_top = wall_scene(60.0);
  const Agent a = disk_agent("a", Vec2(20, 20), Vec2(80, 20), 5.0);
  CHECK(make_reachability_check(0)(open_top.map, a));
  Scenario gap = wall_scene(44.5);
  gap.map.obstacles.push_back({Vec2(45, 55.5), Vec2(55, 100)});
  const Agent b = disk_agent("b", Vec2(20, 50), Vec2(80, 50), 5.0);
  CHECK(make_reachability_check()(gap.map, b));
  CHECK(make_reachability_check(2)(gap.map, b));
  CHECK_FALSE(make_reachability_check(1)(gap.map, b));
}

TEST_CASE("generate places agents among 100000 obstacles", "[lower_bound][generator]") {
  // Far past the tangent graph's reach: only the grid and the obstacle index run.
  GeneratorSettings g;
  g.width = g.height = 20000;
  g.obstacles = 100000;
  g.obstacle_min = 2;
  g.obstacle_max = 10;
  g.agents = 10;
  g.radius_min = 1;
  g.radius_max = 3;
  Rng rng(3);
  const Scenario s =
      generate_scenario(g, rng, make_reachability_check(4000), ReachabilityRefusal::NotConfirmed);
  CHECK(s.agents.size() == 10);
  CHECK(find_scenario_problems(s).empty());
}

TEST_CASE("lower bound: on circle and polygon maps never above an exactly checked path",
          "[lower_bound][property][shapes]") {
  // The lattice path (every node and edge checked exactly against the true
  // shapes) is a valid path, so no bound may exceed its length; and the bound
  // must stay finite wherever that path exists.
  Rng rng(51);
  int compared = 0, detoured = 0;
  for (int trial = 0; trial < 15; ++trial) {
    Scenario s;
    s.map = test::random_shape_map(rng, 60.0, 40.0, 18, 6.0);
    const double r = uniform(rng, 0.5, 2.0);
    const test::Lattice lattice(s.map, r, 0.25);
    for (int q = 0; q < 6; ++q)
      s.agents.push_back(disk_agent("a" + std::to_string(q), test::random_free_point(rng, s.map, r),
                                    test::random_free_point(rng, s.map, r), r));
    const LowerBound bound = lower_bound(s);
    for (std::size_t k = 0; k < s.agents.size(); ++k) {
      const double path = lattice.path_length(s.agents[k].start, s.agents[k].goal);
      if (!std::isfinite(path)) continue;
      ++compared;
      const double straight = (s.agents[k].goal - s.agents[k].start).norm();
      if (path > straight * 1.05) ++detoured;
      INFO("trial " << trial << " agent " << k << " lattice " << path);
      CHECK(bound.agents[k].reachable);
      CHECK(bound.agents[k].length <= path);
    }
  }
  CHECK(compared > 60);
  CHECK(detoured > 10);  // obstacles are in the way, so the bound is not just the straight line
}

TEST_CASE("lower bound: polygons are exact in the bound and in the reachability check",
          "[lower_bound][shapes]") {
  // Two diamonds (half diagonal 10) whose tips leave a gap for a disk of
  // radius 2 between boxes that close the rest of the middle column: a gap of 2
  // closes the way, a gap of exactly 4 (touching counts) leaves the straight
  // line, which the grid of the reachability check cannot confirm but the
  // graph does.
  //
  //   +----------------------------+ 60
  //   |            ###             |   boxes [25, 35] x [45, 60] and [25, 35] x [0, 15]
  //   |            /\  D1          |   D1, D2 about (30, 30 +- (10 + gap / 2))
  //   |   S        ..  gap      G  |
  //   |            \/  D2          |
  //   |            ###             |
  //   +----------------------------+ 0
  auto diamond = [](double cy) {
    return Obstacle::polygon({Vec2(30, cy - 10), Vec2(40, cy), Vec2(30, cy + 10), Vec2(20, cy)});
  };
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(60, 60)};
  s.map.obstacles = {diamond(41), diamond(19), Rect{Vec2(25, 45), Vec2(35, 60)},
                     Rect{Vec2(25, 0), Vec2(35, 15)}};
  s.agents.push_back(disk_agent("a", Vec2(10, 30), Vec2(50, 30), 2.0));
  const ReachabilityCheck check = make_reachability_check();
  LowerBound bound = lower_bound(s);
  CHECK_FALSE(bound.agents[0].reachable);
  CHECK_FALSE(check(s.map, s.agents[0]));
  s.map.obstacles[0] = diamond(42);  // tips at y = 32 and 28
  s.map.obstacles[1] = diamond(18);
  bound = lower_bound(s);
  CHECK(bound.agents[0].reachable);
  CHECK(bound.agents[0].length == 40.0);
  CHECK(check(s.map, s.agents[0]));
}
