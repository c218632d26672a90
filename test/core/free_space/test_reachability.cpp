#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/free_space/reachability.hpp"

#include "../../support/disk_agent.hpp"
#include "../../support/shape_maps.hpp"

using namespace cecbs;

namespace {

using test::disk_agent;

// Exact free-space test of this file (independent of the grid): the disk at p
// stays inside the bounds (contact allowed) and touches no closed obstacle.
bool point_free(const Map& map, const Vec2& p, double r) {
  const Rect& b = map.bounds;
  if (p.x() - r < b.min.x() || p.x() + r > b.max.x() || p.y() - r < b.min.y() || p.y() + r > b.max.y())
    return false;
  for (const Rect& o : bounding_boxes(map.obstacles))
    if (o.distance(p) <= r) return false;
  return true;
}

double segment_rect_distance(const Vec2& a, const Vec2& b, const Rect& o) {
  if (o.contains(a) || o.contains(b)) return 0.0;
  const Vec2 c00 = o.min, c11 = o.max, c01(o.min.x(), o.max.y()), c10(o.max.x(), o.min.y());
  return std::min({segment_segment_distance(a, b, c00, c10), segment_segment_distance(a, b, c10, c11),
                   segment_segment_distance(a, b, c11, c01), segment_segment_distance(a, b, c01, c00)});
}

// The swept disk along [a, b] is free (bounds are convex, so the end points decide them).
bool segment_free(const Map& map, const Vec2& a, const Vec2& b, double r) {
  if (!point_free(map, a, r) || !point_free(map, b, r)) return false;
  for (const Rect& o : bounding_boxes(map.obstacles))
    if (segment_rect_distance(a, b, o) <= r) return false;
  return true;
}

Map random_map(Rng& rng, int obstacles) {
  Map map;
  map.bounds = {Vec2(0, 0), Vec2(200, 120)};
  for (int k = 0; k < obstacles; ++k) {
    const Vec2 lo(uniform(rng, 0, 190), uniform(rng, 0, 110));
    map.obstacles.push_back({lo, lo + Vec2(uniform(rng, 1, 40), uniform(rng, 1, 40))});
  }
  return map;
}

}  // namespace

// A wall across the map with one gap, radius 5:
//
//   +------------------------------+ 100
//   |              ##              |
//   |   S          ##          G   |
//   |              ##              |
//   |                  <- gap g    |  y in [45, 45 + g]
//   |              ##              |
//   |              ##              |
//   +------------------------------+ 0
//   0             95..105         200
TEST_CASE("reachability: a gap narrower than the body is certainly closed, a wider one open",
          "[reachability]") {
  const double r = 5.0;
  auto map_with_gap = [](double gap) {
    Map map;
    map.bounds = {Vec2(0, 0), Vec2(200, 100)};
    map.obstacles.push_back({Vec2(95, 0), Vec2(105, 45)});
    map.obstacles.push_back({Vec2(95, 45 + gap), Vec2(105, 100)});
    return map;
  };
  Scenario s;
  s.agents.push_back(disk_agent("a", Vec2(20, 50), Vec2(180, 50), r));

  s.map = map_with_gap(1.5 * r);  // 7.5 < 2r = 10: impassable, and narrower than 2r - cell
  CHECK(unreachable_agents(s) == std::vector<int>{0});

  s.map = map_with_gap(2.0 * r + 0.5);  // passable: must never be called unreachable
  CHECK(unreachable_agents(s).empty());
  // The straight path through the gap centre is free: the property the grid must honour.
  REQUIRE(segment_free(s.map, Vec2(20, 50.25), Vec2(180, 50.25), r));
}

TEST_CASE("reachability: agents of different radii are judged with their own radius", "[reachability]") {
  // Same wall, gap 12: an agent of radius 5 (2r = 10) passes, one of radius 8 (2r = 16) cannot.
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(200, 100)};
  s.map.obstacles.push_back({Vec2(95, 0), Vec2(105, 44)});
  s.map.obstacles.push_back({Vec2(95, 56), Vec2(105, 100)});
  s.agents.push_back(disk_agent("small", Vec2(20, 50), Vec2(180, 50), 5.0));
  s.agents.push_back(disk_agent("large", Vec2(20, 20), Vec2(180, 80), 8.0));
  s.agents.push_back(disk_agent("stay", Vec2(30, 80), Vec2(60, 20), 8.0));  // same side: reachable
  CHECK(unreachable_agents(s) == std::vector<int>{1});
}

// A goal boxed in by four walls that touch each other at the corners:
//
//   +--------------------+
//   |  S     #######     |
//   |        #  G  #     |
//   |        #######     |
//   +--------------------+
TEST_CASE("reachability: a goal enclosed by obstacles is unreachable", "[reachability]") {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(300, 200)};
  s.map.obstacles = {{Vec2(100, 50), Vec2(200, 60)},
                     {Vec2(100, 140), Vec2(200, 150)},
                     {Vec2(100, 50), Vec2(110, 150)},
                     {Vec2(190, 50), Vec2(200, 150)}};
  s.agents.push_back(disk_agent("in", Vec2(30, 100), Vec2(150, 100), 4.0));
  s.agents.push_back(disk_agent("out", Vec2(30, 100), Vec2(270, 100), 4.0));
  CHECK(unreachable_agents(s) == std::vector<int>{0});
}

TEST_CASE("reachability: a blocked cell contains no free point (over-approximation)",
          "[reachability][property]") {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Map map = random_map(rng, 12);
    const double r = uniform(rng, 1.0, 8.0);
    const FreeSpaceGrid grid(map, r, uniform(rng, 0.5, 4.0));
    int blocked = 0;
    for (int iy = 0; iy < grid.ny(); ++iy) {
      for (int ix = 0; ix < grid.nx(); ++ix) {
        if (!grid.blocked(ix, iy)) continue;
        ++blocked;
        const Vec2 c0 = map.bounds.min + grid.cell() * Vec2(ix, iy);
        for (int k = 0; k < 6; ++k) {
          const Vec2 p = test::cell_sample(rng, c0, grid.cell(), k);
          if (point_free(map, p, r))
            FAIL("trial " << trial << " cell " << ix << "," << iy << ": free point " << p.transpose());
        }
      }
    }
    CHECK(blocked > 0);  // the test would be empty otherwise: bands and obstacles block cells
  }
}

TEST_CASE("reachability: points joined by a free polyline are never called disconnected",
          "[reachability][property]") {
  Rng rng(11);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Map map = random_map(rng, 15);
    const double r = uniform(rng, 1.0, 6.0);
    const FreeSpaceGrid grid(map, r, default_reachability_cell(map, r));
    // Random walks of free segments: every point reached is connected to the first.
    Vec2 p0(uniform(rng, 0, 200), uniform(rng, 0, 120));
    if (!point_free(map, p0, r)) continue;
    Vec2 p = p0;
    for (int step = 0; step < 60; ++step) {
      const Vec2 q = p + Vec2(uniform(rng, -30, 30), uniform(rng, -30, 30));
      if (!segment_free(map, p, q, r)) continue;
      p = q;
      ++checked;
      INFO("trial " << trial << " from " << p0.transpose() << " to " << p.transpose());
      REQUIRE(grid.maybe_connected(p0, p));
    }
  }
  CHECK(checked > 200);
}

TEST_CASE("reachability: bad grid parameters are named", "[reachability]") {
  Map map;
  map.bounds = {Vec2(0, 0), Vec2(100, 100)};
  CHECK_THROWS_WITH(FreeSpaceGrid(map, 0.0, 1.0), "FreeSpaceGrid: radius must be finite and > 0 (got 0)");
  CHECK_THROWS_WITH(FreeSpaceGrid(map, 1.0, -2.0), "FreeSpaceGrid: cell must be finite and > 0 (got -2)");
  CHECK_THROWS_WITH(FreeSpaceGrid(map, 1.0, 0.01),
                    "FreeSpaceGrid: cell 0.01 gives 10000 x 10000 cells (at most 16000000)");
}

TEST_CASE("reachability: a shaped body is judged by its inscribed disk", "[reachability][shapes]") {
  // Same wall, gap 12. A box 30 x 8 passes lengthwise (inscribed radius 4,
  // 2 r = 8 < 12), although its bounding disk (radius 15.5) would not; a box
  // 30 x 14 cannot pass at any heading (inscribed radius 7, 14 > 12).
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(200, 100)};
  s.map.obstacles.push_back({Vec2(95, 0), Vec2(105, 44)});
  s.map.obstacles.push_back({Vec2(95, 56), Vec2(105, 100)});
  Agent slim = disk_agent("slim", Vec2(30, 50), Vec2(170, 50), 5.0);
  slim.body = Body::box(30.0, 8.0);
  Agent wide = disk_agent("wide", Vec2(30, 20), Vec2(170, 80), 5.0);
  wide.body = Body::box(30.0, 14.0);
  s.agents = {slim, wide};
  CHECK(unreachable_agents(s) == std::vector<int>{1});
}

TEST_CASE("reachability: once the stop condition has fired no grid is built", "[reachability]") {
  //   +------#------+
  //   | a S  #  a G |   a wall across the whole map: a0 is certainly unreachable
  //   +------#------+
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(200, 100)};
  s.map.obstacles = {{Vec2(95, 0), Vec2(105, 100)}};
  s.agents.push_back(disk_agent("a", Vec2(20, 50), Vec2(180, 50), 5.0));
  CHECK(unreachable_agents(s, TerminationCondition()) == std::vector<int>{0});
  const TerminationCondition fired = TerminationCondition::time_limit(0.0);
  CHECK(fired.should_stop());
  CHECK(unreachable_agents(s, fired).empty());  // incomplete: the caller sees the fired condition
}

TEST_CASE("reachability: circles and polygons block no free point", "[reachability][property][shapes]") {
  // On maps of circles and convex polygons, sample the corners and random
  // points of every blocked cell against the exact distances.
  Rng rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const Map map = test::random_shape_map(rng, 120.0, 80.0, 14, 12.0);
    const double r = uniform(rng, 0.5, 5.0);
    const FreeSpaceGrid grid(map, r, uniform(rng, 0.3, 2.0));
    int blocked_inside = 0;
    for (int iy = 0; iy < grid.ny(); ++iy)
      for (int ix = 0; ix < grid.nx(); ++ix) {
        if (!grid.blocked(ix, iy)) continue;
        const Vec2 c0 = map.bounds.min + grid.cell() * Vec2(ix, iy);
        if (c0.x() > r && c0.y() > r && c0.x() + grid.cell() < 120.0 - r && c0.y() + grid.cell() < 80.0 - r)
          ++blocked_inside;  // blocked by an obstacle, not by the bounds
        for (int k = 0; k < 6; ++k) {
          const Vec2 p = test::cell_sample(rng, c0, grid.cell(), k);
          if (test::exact_point_free(map, p, r))
            FAIL("trial " << trial << " cell " << ix << "," << iy << ": free point " << p.transpose());
        }
      }
    CHECK(blocked_inside > 0);
  }
}

TEST_CASE("reachability: never unreachable where an exactly checked lattice path exists",
          "[reachability][property][shapes]") {
  // Dense maps of circles and polygons, so that some pairs are cut off: every
  // pair the brute-force lattice joins must be "maybe connected", and the grid
  // must also prove some pairs unreachable (else the test says little).
  Rng rng(32);
  int joined = 0, proved = 0;
  test::for_small_shape_maps(rng, 40, 26, [&](int trial, const Map& map, double r) {
    const FreeSpaceGrid grid(map, r, default_reachability_cell(map, r));
    const test::Lattice lattice(map, r, 0.25);
    test::for_random_free_pairs(rng, map, r, 8, [&](const Vec2& a, const Vec2& b) {
      const bool maybe = grid.maybe_connected(a, b);
      if (!maybe) ++proved;
      if (!std::isfinite(lattice.path_length(a, b))) return;
      ++joined;
      INFO("trial " << trial << " r " << r << " a (" << a.transpose() << ") b (" << b.transpose() << ")");
      CHECK(maybe);
    });
  });
  CHECK(joined > 100);
  CHECK(proved > 20);
}
