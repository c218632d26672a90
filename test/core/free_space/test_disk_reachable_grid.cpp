#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"

#include "../../support/shape_maps.hpp"
#include "disk_reachable_grid.hpp"

using namespace cecbs;

namespace {

// Random rectangles, some of them large, in a w x h map.
Map random_map(Rng& rng, double w, double h, int obstacles, double side_max) {
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(w, h)};
  for (int k = 0; k < obstacles; ++k) {
    const double sx = uniform(rng, 0.5, side_max), sy = uniform(rng, 0.5, side_max);
    const Vec2 lo(uniform(rng, 0.0, w - sx), uniform(rng, 0.0, h - sy));
    m.obstacles.push_back({lo, lo + Vec2(sx, sy)});
  }
  return m;
}

// find_scenario_problems' rule for a body: contact with the bounds allowed,
// strictly farther than r from every obstacle.
bool free_point(const Map& m, const Vec2& p, double r) {
  const Rect& b = m.bounds;
  if (p.x() - b.min.x() < r || b.max.x() - p.x() < r || p.y() - b.min.y() < r || b.max.y() - p.y() < r)
    return false;
  return std::none_of(m.obstacles.begin(), m.obstacles.end(),
                      [&](const Obstacle& o) { return o.distance(p) <= r; });
}

Vec2 random_free_point(Rng& rng, const Map& m, double r) {
  for (;;) {
    const Vec2 p(uniform(rng, m.bounds.min.x(), m.bounds.max.x()),
                 uniform(rng, m.bounds.min.y(), m.bounds.max.y()));
    if (free_point(m, p, r)) return p;
  }
}

}  // namespace

TEST_CASE("reachable grid: a confirmed pair always has an exact path", "[reachable_grid][property]") {
  // The one-sided promise, on maps from open to nearly closed: every "connected"
  // is confirmed by the tangent graph. Enough pairs are confirmed (and enough
  // are not) that the test says something either way.
  Rng rng(11);
  int confirmed = 0, refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double w = uniform(rng, 40.0, 150.0), h = uniform(rng, 40.0, 150.0);
    const Map m = random_map(rng, w, h, static_cast<int>(uniform_index(rng, 60)), uniform(rng, 2.0, 25.0));
    const double r = uniform(rng, 0.3, 4.0);
    const DiskReachableGrid grid(m, r);
    const DiskShortestPaths exact(m, r);
    for (int q = 0; q < 25; ++q) {
      const Vec2 a = random_free_point(rng, m, r), b = random_free_point(rng, m, r);
      if (!grid.connected(a, b)) {
        ++refused;
        continue;
      }
      ++confirmed;
      INFO("trial " << trial << " r " << r << " a (" << a.transpose() << ") b (" << b.transpose() << ")");
      CHECK(std::isfinite(exact.shortest_path(a, b).length));
    }
  }
  CHECK(confirmed > 500);
  CHECK(refused > 20);
}

TEST_CASE("reachable grid: a gap is confirmed only when it is open", "[reachable_grid][property]") {
  //   +--------+==+--------+   a wall at x in [40, 44] with one gap of width g
  //   |        |  |        |   at a random height, g around 2r (closed below,
  //   |   a    g  g    b   |   open above): a confirmed pair across it must
  //   |        |  |        |   have an exact path, and the wide gaps must be
  //   +--------+==+--------+   confirmed now and then.
  Rng rng(13);
  int confirmed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double r = uniform(rng, 0.5, 3.0), g = uniform(rng, 1.5 * r, 5.0 * r);
    const double y0 = uniform(rng, 10.0, 70.0);
    Map m;
    m.bounds = {Vec2(0, 0), Vec2(84, 100)};
    m.obstacles = {{Vec2(40, 0), Vec2(44, y0)}, {Vec2(40, y0 + g), Vec2(44, 100)}};
    const DiskReachableGrid grid(m, r);
    const DiskShortestPaths exact(m, r);
    const Vec2 a = random_free_point(rng, m, r), b = random_free_point(rng, m, r);
    if (!grid.connected(a, b)) continue;
    ++confirmed;
    INFO("trial " << trial << " r " << r << " gap " << g);
    CHECK(std::isfinite(exact.shortest_path(a, b).length));
  }
  CHECK(confirmed > 50);
}

TEST_CASE("reachable grid: every point of a clear cell is a free centre", "[reachable_grid][property]") {
  // A clear cell's distance to every obstacle exceeds r (the box-to-box
  // distance, which is the least over the cell's points) and it lies inside the
  // bounds shrunk by r.
  Rng rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const Map m = random_map(rng, 80.0, 60.0, 30, 15.0);
    const double r = uniform(rng, 0.5, 3.0);
    const DiskReachableGrid grid(m, r);
    const double s = grid.cell();
    REQUIRE(static_cast<std::size_t>(grid.nx()) * static_cast<std::size_t>(grid.ny()) <=
            DiskReachableGrid::cell_budget(m.obstacles.size()));
    int clear = 0, bad = 0;
    for (int iy = 0; iy < grid.ny(); ++iy)
      for (int ix = 0; ix < grid.nx(); ++ix) {
        if (!grid.clear(ix, iy)) continue;
        ++clear;
        const Rect cell{Vec2(s * ix, s * iy), Vec2(s * (ix + 1), s * (iy + 1))};
        bool ok =
            cell.min.x() >= r && cell.min.y() >= r && cell.max.x() <= 80.0 - r && cell.max.y() <= 60.0 - r;
        for (const Rect& o : bounding_boxes(m.obstacles)) {
          const Vec2 gap(std::max({0.0, o.min.x() - cell.max.x(), cell.min.x() - o.max.x()}),
                         std::max({0.0, o.min.y() - cell.max.y(), cell.min.y() - o.max.y()}));
          ok = ok && gap.norm() > r;
        }
        if (!ok) ++bad;
      }
    INFO("trial " << trial << " r " << r);
    CHECK(bad == 0);
    CHECK(clear > 0);
  }
}

TEST_CASE("reachable grid: open space is connected, a wall splits it", "[reachable_grid]") {
  //   +-----------+-----+-----------+   100 x 100, wall [45, 55] x [0, top]
  //   |           |     |           |   r = 5: with top = 100 the sides are
  //   |   a       |wall |       b   |   apart; with top = 60 the way over the
  //   |           |     |           |   wall is 40 - 10 = 30 wide, far more
  //   +-----------+-----+-----------+   than the grid needs.
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(100, 100)};
  CHECK(DiskReachableGrid(m, 5.0).connected(Vec2(6, 6), Vec2(94, 94)));
  m.obstacles.push_back({Vec2(45, 0), Vec2(55, 60)});
  CHECK(DiskReachableGrid(m, 5.0).connected(Vec2(20, 20), Vec2(80, 20)));
  // A point in contact with the wall lies in no clear cell but attaches to one.
  CHECK(DiskReachableGrid(m, 5.0).connected(Vec2(39.9, 20), Vec2(80, 20)));
  m.obstacles[0] = Rect{Vec2(45, 0), Vec2(55, 100)};
  CHECK_FALSE(DiskReachableGrid(m, 5.0).connected(Vec2(20, 20), Vec2(80, 20)));
  CHECK(DiskReachableGrid(m, 5.0).connected(Vec2(20, 20), Vec2(20, 80)));
  // Points that are not free attach to nothing.
  CHECK_FALSE(DiskReachableGrid(m, 5.0).connected(Vec2(50, 50), Vec2(20, 20)));
  CHECK_FALSE(DiskReachableGrid(m, 5.0).connected(Vec2(2, 50), Vec2(20, 20)));
}

TEST_CASE("reachable grid: the cells stay within the budget on any map", "[reachable_grid]") {
  CHECK(DiskReachableGrid::cell_budget(0) == std::size_t{4} << 20);
  CHECK(DiskReachableGrid::cell_budget(1'000'000) == 16'000'000);
  CHECK(DiskReachableGrid::cell_budget(std::size_t{1} << 40) == std::size_t{16} << 20);
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(1e9, 1.0)};  // thin, with a tiny radius
  const DiskReachableGrid thin(m, 1e-6);
  CHECK(static_cast<std::size_t>(thin.nx()) * static_cast<std::size_t>(thin.ny()) <=
        DiskReachableGrid::cell_budget(0));
  // An obstacle over the whole map costs no more than a small one.
  m.bounds = {Vec2(0, 0), Vec2(1000, 1000)};
  m.obstacles.assign(2000, Rect{Vec2(0, 0), Vec2(1000, 1000)});
  const DiskReachableGrid covered(m, 0.1);
  CHECK_FALSE(covered.clear(covered.nx() / 2, covered.ny() / 2));
}

TEST_CASE("reachable grid: bad input is named", "[reachable_grid][errors]") {
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(10, 10)};
  CHECK_THROWS_WITH(DiskReachableGrid(m, 0.0), "DiskReachableGrid: radius must be finite and > 0 (got 0)");
  CHECK_THROWS_WITH(DiskReachableGrid(m, std::nan("")),
                    "DiskReachableGrid: radius must be finite and > 0 (got nan)");
  m.bounds.max.x() = -1.0;
  CHECK_THROWS_WITH(DiskReachableGrid(m, 1.0), "DiskReachableGrid: the bounds must be finite with min < max");
}

TEST_CASE("reachable grid: on circle and polygon maps, clear cells are free and confirmed pairs joined",
          "[reachable_grid][property][shapes]") {
  // Clear cells sampled against the exact distances; every confirmed pair is
  // joined by a lattice path (half-cell step, every node and edge checked
  // exactly), which a chain of clear cells always holds.
  Rng rng(41);
  int confirmed = 0, refused = 0;
  test::for_small_shape_maps(rng, 20, 22, [&](int trial, const Map& m, double r) {
    const DiskReachableGrid grid(m, r);
    const double s = grid.cell();
    int clear = 0;
    for (int iy = 0; iy < grid.ny(); ++iy)
      for (int ix = 0; ix < grid.nx(); ++ix) {
        if (!grid.clear(ix, iy)) continue;
        ++clear;
        for (int k = 0; k < 4; ++k) {
          const Vec2 p = test::cell_sample(rng, m.bounds.min + s * Vec2(ix, iy), s, k);
          if (!test::exact_point_free(m, p, r))
            FAIL("trial " << trial << " cell " << ix << "," << iy << ": blocked point " << p.transpose());
        }
      }
    CHECK(clear > 0);
    const test::Lattice lattice(m, r, s / 2.0);
    test::for_random_free_pairs(rng, m, r, 10, [&](const Vec2& a, const Vec2& b) {
      if (!grid.connected(a, b)) {
        ++refused;
        return;
      }
      ++confirmed;
      INFO("trial " << trial << " r " << r << " a (" << a.transpose() << ") b (" << b.transpose() << ")");
      CHECK(std::isfinite(lattice.path_length(a, b)));
    });
  });
  CHECK(confirmed > 60);
  CHECK(refused > 10);
}
