#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "cecbs/core/random.hpp"
#include "grid_cbs_internal.hpp"

using namespace cecbs;

namespace {

Map room(double w, double h, std::vector<Rect> obstacles = {}) {
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(w, h)};
  m.obstacles.assign(obstacles.begin(), obstacles.end());
  return m;
}

// The grid as text, top row first: '#' blocked, '.' free.
std::string picture(const GridCbsMap& g) {
  std::string s;
  for (int r = g.rows() - 1; r >= 0; --r) {
    for (int c = 0; c < g.cols(); ++c) s += g.free(g.index(c, r)) ? '.' : '#';
    s += '\n';
  }
  return s;
}

}  // namespace

TEST_CASE("GridCost: exact order of a + b sqrt(2)", "[grid_cbs]") {
  CHECK(compare({3, 0}, {3, 0}) == 0);
  CHECK(compare({0, 1}, {1, 0}) > 0);  // sqrt(2) > 1
  CHECK(compare({0, 1}, {2, 0}) < 0);  // sqrt(2) < 2
  CHECK(compare({3, 0}, {0, 2}) > 0);  // 3 > 2.83
  CHECK(compare({2, 1}, {0, 3}) < 0);  // 3.41 < 4.24
  CHECK(compare({7, 0}, {0, 5}) < 0);  // 7 < 7.07
  CHECK(compare({0, 5}, {7, 0}) > 0);
  // Property: the exact order agrees with the values wherever they differ clearly.
  Rng rng(7);
  for (int k = 0; k < 2000; ++k) {
    const GridCost a{static_cast<std::int64_t>(uniform_index(rng, 200)),
                     static_cast<std::int64_t>(uniform_index(rng, 200))};
    const GridCost b{static_cast<std::int64_t>(uniform_index(rng, 200)),
                     static_cast<std::int64_t>(uniform_index(rng, 200))};
    const double d = a.value(1.0) - b.value(1.0);
    if (std::abs(d) > 1e-9) CHECK(compare(a, b) == (d > 0 ? 1 : -1));
    CHECK(compare(a, b) == -compare(b, a));
  }
  CHECK(GridCost{2, 3}.value(0.5) == Approx(1.0 + 1.5 * std::numbers::sqrt2));
  CHECK(octile_cost(-5, 2) == GridCost{3, 2});
  CHECK(octile_cost(4, 4) == GridCost{0, 4});
}

TEST_CASE("GridCbsMap: dimensions, centres and the cell of a point", "[grid_cbs]") {
  // 5.5 x 2 room, cell 1: five whole columns (the strip x in (5, 5.5] is off the grid), two rows.
  const GridCbsMap g = GridCbsMap::build(room(5.5, 2), 1.0, 0.0);
  CHECK(g.cols() == 5);
  CHECK(g.rows() == 2);
  CHECK(g.centre(g.index(3, 1)) == Vec2(3.5, 1.5));
  CHECK(g.cell_of({3.2, 1.7}) == g.index(3, 1));
  CHECK(g.cell_of({3.0, 1.0}) == g.index(3, 1));  // a border point goes to the upper/right cell
  CHECK(g.cell_of({5.0, 2.0}) == g.index(4, 1));  // the grid's far side belongs to the last cell
  CHECK_FALSE(g.cell_of({5.2, 0.5}));
  CHECK_FALSE(g.cell_of({-0.1, 0.5}));
  // 540 / 0.1 is not exactly 5400 in floating point; the cells that fit are still 5400.
  CHECK(GridCbsMap::dimensions(room(540, 540), 0.1).first == 5400.0);
  // An origin away from zero shifts the centres.
  Map shifted = room(4, 4);
  shifted.bounds = {Vec2(-2, 10), Vec2(2, 14)};
  const GridCbsMap s = GridCbsMap::build(shifted, 2.0, 0.0);
  CHECK(s.centre(s.index(1, 0)) == Vec2(1, 11));
}

TEST_CASE("GridCbsMap: a cell is blocked when an obstacle reaches into it", "[grid_cbs]") {
  // 6 x 4 room, cell 1. Obstacle A = [1, 3] x [1, 2] is grid-aligned: it blocks its
  // two cells only (the cells it touches along their borders stay free). Obstacle
  // B = [4.5, 4.6] x [2.5, 3.5] is small: it blocks cell (4, 2) and (4, 3).
  //
  //   row 3 | . . . . # . |
  //   row 2 | . . . . # . |
  //   row 1 | . # # . . . |
  //   row 0 | . . . . . . |
  //     col   0 1 2 3 4 5
  const GridCbsMap g =
      GridCbsMap::build(room(6, 4, {{Vec2(1, 1), Vec2(3, 2)}, {Vec2(4.5, 2.5), Vec2(4.6, 3.5)}}), 1.0, 0.0);
  CHECK(picture(g) ==
        "....#.\n"
        "....#.\n"
        ".##...\n"
        "......\n");
  CHECK(g.blocked_cells() == 4);
}

TEST_CASE("GridCbsMap: moves, no corner cutting, and a wall on a grid line", "[grid_cbs]") {
  // 3 x 3 room with cell (1, 1) blocked:
  //
  //   . . .
  //   . # .      from (0, 0): E and N allowed, NE blocked (target); from (1, 0) the
  //   . . .      diagonals NE, NW cut the blocked cell's corner: forbidden.
  const GridCbsMap g = GridCbsMap::build(room(3, 3, {{Vec2(1.2, 1.2), Vec2(1.8, 1.8)}}), 1.0, 0.0);
  const int o = g.index(0, 0);
  CHECK(g.can_move(o, 0));        // E
  CHECK(g.can_move(o, 2));        // N
  CHECK_FALSE(g.can_move(o, 1));  // NE into the blocked cell
  CHECK_FALSE(g.can_move(o, 4));  // W out of the grid
  const int e = g.index(1, 0);
  CHECK_FALSE(g.can_move(e, 1));  // NE to (2, 1): side cell (1, 1) blocked
  CHECK_FALSE(g.can_move(e, 3));  // NW to (0, 1): side cell (1, 1) blocked
  CHECK(g.can_move(e, 0));
  CHECK(g.can_move(e, 4));

  // A zero-width wall on the grid line x = 1, y in [0, 1.5], reaches into no
  // cell, so no cell is blocked, but moves across it touch it and are forbidden:
  //
  //   3 +---+---+
  //     | . | . |    (0, 2) -> (1, 2) at y = 2.5: clear
  //   2 +---+---+    (0, 1) -> (1, 2) passes the corner (1, 2): clear
  //     | . | . |    (0, 1) -> (1, 1) crosses at (1, 1.5), the wall's end: touching, forbidden
  // 1.5 |   |   |
  //   1 +---+---+    (0, 0) -> (1, 1) passes (1, 1), on the wall: forbidden
  //     | . | . |    (0, 0) -> (1, 0) crosses at (1, 0.5): forbidden
  //   0 +---+---+
  //     0   1   2
  const GridCbsMap w = GridCbsMap::build(room(2, 3, {{Vec2(1, 0), Vec2(1, 1.5)}}), 1.0, 0.0);
  CHECK(w.blocked_cells() == 0);
  CHECK_FALSE(w.can_move(w.index(0, 0), 0));
  CHECK_FALSE(w.can_move(w.index(1, 0), 4));
  CHECK_FALSE(w.can_move(w.index(0, 1), 0));
  CHECK(w.can_move(w.index(0, 2), 0));
  CHECK_FALSE(w.can_move(w.index(0, 0), 1));  // NE from (0, 0) passes the wall's point (1, 1)
  CHECK(w.can_move(w.index(0, 1), 1));        // NE from (0, 1) passes (1, 2), clear of the wall
}

TEST_CASE("GridCbsMap: inflated for a radius", "[grid_cbs]") {
  // 5 x 5 room, obstacle = cell (2, 2). With r = 0.6 the centres 0.5 from a side
  // (the outer ring) and 0.5 from the obstacle (its four side neighbours) are
  // blocked; its diagonal neighbours (0.71 away) stay free:
  //
  //   # # # # #
  //   # . # . #
  //   # # # # #
  //   # . # . #
  //   # # # # #
  const Map m = room(5, 5, {{Vec2(2, 2), Vec2(3, 3)}});
  CHECK(picture(GridCbsMap::build(m, 1.0, 0.6)) ==
        "#####\n"
        "#.#.#\n"
        "#####\n"
        "#.#.#\n"
        "#####\n");
  // Exactly r from a side is in (as in check_scenario): r = 0.5 keeps the outer ring, and 0.5 from
  // the obstacle is "within r" (touching), so its side neighbours go.
  CHECK(picture(GridCbsMap::build(m, 1.0, 0.5)) ==
        ".....\n"
        "..#..\n"
        ".###.\n"
        "..#..\n"
        ".....\n");
  CHECK(GridCbsMap::build(m, 1.0, 0.0).blocked_cells() == 1);
}

TEST_CASE("GridCbsMap: an inflated move must keep its clearance along the whole segment", "[grid_cbs]") {
  // Obstacle [1.9, 2.1] x [2.01, 2.2] reaches into cells (1, 2) and (2, 2) and hangs
  // 0.01 above the line y = 2. The centres a = (1.5, 1.5), b = (2.5, 1.5) are 0.648
  // from it, the midpoint of a-b only 0.51:
  //
  //   3 +---+---+---+---+
  //     |   | # | # |   |
  //   2 +---+-o-+---+---+      o: the obstacle
  //     |   | a | b |   |
  //   1 +---+---+---+---+
  //     0   1   2   3   4
  const Map m = room(4, 4, {{Vec2(1.9, 2.01), Vec2(2.1, 2.2)}});
  const GridCbsMap g6 = GridCbsMap::build(m, 1.0, 0.6);
  const int a = g6.index(1, 1);
  const int b = g6.index(2, 1);
  REQUIRE(g6.free(a));
  REQUIRE(g6.free(b));
  CHECK_FALSE(g6.can_move(a, 0));
  CHECK_FALSE(g6.can_move(b, 4));
  const GridCbsMap g5 = GridCbsMap::build(m, 1.0, 0.5);
  CHECK(g5.can_move(a, 0));
  CHECK(g5.can_move(b, 4));
}

TEST_CASE("GridCbsMap: reachability", "[grid_cbs]") {
  // A full-height wall [2, 3] x [0, 3] cuts the 5 x 3 room in two.
  //
  //   . . # . .
  //   . . # . .
  //   . . # . .
  const GridCbsMap cut = GridCbsMap::build(room(5, 3, {{Vec2(2, 0), Vec2(3, 3)}}), 1.0, 0.0);
  CHECK(grid_reachable(cut, cut.index(0, 0), cut.index(1, 2)));
  CHECK_FALSE(grid_reachable(cut, cut.index(0, 0), cut.index(4, 0)));
  CHECK_FALSE(grid_reachable(cut, cut.index(0, 0), cut.index(2, 1)));  // a blocked goal
  // A wall [2, 3] x [0, 2] leaves the top row open.
  const GridCbsMap open = GridCbsMap::build(room(5, 3, {{Vec2(2, 0), Vec2(3, 2)}}), 1.0, 0.0);
  CHECK(grid_reachable(open, open.index(0, 0), open.index(4, 0)));
}

TEST_CASE("GridCbsMap: bad arguments are refused with their value", "[grid_cbs]") {
  const Map m = room(540, 540);
  CHECK_THROWS_WITH(GridCbsMap::build(m, 0.0, 0.0), "grid: cell must be finite and > 0 (got 0)");
  CHECK_THROWS_WITH(GridCbsMap::build(m, 1.0, -1.0), "grid: clearance must be finite and >= 0 (got -1)");
  CHECK_THROWS_WITH(GridCbsMap::build(m, 1e-4, 0.0),
                    "grid: cell 0.0001 gives 5400000 x 5400000 cells, more than 33554432; use a larger cell");
  CHECK_THROWS_WITH(GridCbsMap::build(room(0.5, 4), 1.0, 0.0),
                    "grid: cell 1 gives 0 x 4 cells, none inside the bounds; use a smaller cell");
  CHECK_THROWS_AS(GridCbsMap::build(m, std::nan(""), 0.0), std::invalid_argument);
}

TEST_CASE("grid_path_cost counts waits as straight moves", "[grid_cbs]") {
  const GridCbsMap g = GridCbsMap::build(room(3, 3), 1.0, 0.0);
  // (0, 0) -> (1, 1) diagonal, wait, -> (2, 1) straight, -> (2, 2) straight.
  const GridPath p{g.index(0, 0), g.index(1, 1), g.index(1, 1), g.index(2, 1), g.index(2, 2)};
  CHECK(grid_path_cost(g, p) == GridCost{3, 1});
  CHECK(grid_path_cost(g, {g.index(0, 0)}) == GridCost{0, 0});
}
