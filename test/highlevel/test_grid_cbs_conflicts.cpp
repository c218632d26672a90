#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

#include "grid_cbs_internal.hpp"

using namespace cecbs;

namespace {

GridCbsMap open_grid(int w, int h) {
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(w, h)};
  return GridCbsMap::build(m, 1.0, 0.0);
}

// Independent test: do two points moving linearly from cell a0 to a1 and b0 to b1
// during one step (positions a0 + s (a1 - a0), s in [0, 1]) ever coincide? With
// d0 = a0 - b0 and dd = (a1 - a0) - (b1 - b0): d0 + s dd = 0 for some s in [0, 1].
bool points_meet(const GridCbsMap& g, int a0, int a1, int b0, int b1) {
  const long d0x = g.col(a0) - g.col(b0), d0y = g.row(a0) - g.row(b0);
  const long ddx = (g.col(a1) - g.col(a0)) - (g.col(b1) - g.col(b0));
  const long ddy = (g.row(a1) - g.row(a0)) - (g.row(b1) - g.row(b0));
  if (ddx == 0 && ddy == 0) return d0x == 0 && d0y == 0;
  if (d0x * ddy - d0y * ddx != 0) return false;  // not on one line through the origin
  const long num = -(d0x * ddx + d0y * ddy);     // s = num / |dd|^2
  return num >= 0 && num <= ddx * ddx + ddy * ddy;
}

}  // namespace

TEST_CASE("Grid conflicts: exactly the meetings of point agents, over every pair of moves", "[grid_cbs]") {
  // Every move (or wait) of agent a from every cell of a 4 x 4 grid against every
  // move of agent b: first_grid_conflict finds a conflict iff the points meet.
  const GridCbsMap g = open_grid(4, 4);
  std::vector<std::pair<int, int>> moves;
  for (int c = 0; c < g.cells(); ++c) {
    moves.push_back({c, c});
    for (int d = 0; d < GridCbsMap::kDirections; ++d)
      if (g.can_move(c, d)) moves.push_back({c, g.neighbour(c, d)});
  }
  int meetings = 0, crossings = 0;
  for (const auto& [a0, a1] : moves) {
    for (const auto& [b0, b1] : moves) {
      const GridPath pa{a0, a1}, pb{b0, b1};
      const auto c = first_grid_conflict(g, pa, pb, 0, 1);
      const bool meet = points_meet(g, a0, a1, b0, b1);
      INFO("a " << a0 << "->" << a1 << ", b " << b0 << "->" << b1);
      REQUIRE(c.has_value() == meet);
      CHECK((count_grid_conflicts(g, pa, pb) > 0) == meet);
      meetings += meet;
      if (c && c->kind == GridConflict::Kind::Crossing) {
        ++crossings;
        CHECK(c->t == 0);
        CHECK((std::abs(g.col(a1) - g.col(a0)) == 1 && std::abs(g.row(a1) - g.row(a0)) == 1));
        CHECK((std::abs(g.col(b1) - g.col(b0)) == 1 && std::abs(g.row(b1) - g.row(b0)) == 1));
      }
    }
  }
  CHECK(meetings > 0);
  // Per 2 x 2 block (9 of them): a on one diagonal, b on the other, each either way, a on
  // either diagonal: 8 crossing pairs.
  CHECK(crossings == 9 * 8);
}

TEST_CASE("Grid conflicts: kinds, times and the parked agent", "[grid_cbs]") {
  // 5 x 2 grid, cells numbered row by row:
  //
  //   5 6 7 8 9
  //   0 1 2 3 4
  const GridCbsMap g = open_grid(5, 2);
  SECTION("vertex") {
    const auto c = first_grid_conflict(g, GridPath{0, 1, 2}, GridPath{4, 3, 2}, 0, 1);
    REQUIRE(c);
    CHECK(c->kind == GridConflict::Kind::Vertex);
    CHECK(c->t == 2);
    CHECK(c->a_from == 2);
  }
  SECTION("edge: a swap along an edge") {
    const auto c = first_grid_conflict(g, GridPath{0, 1, 2, 3}, GridPath{3, 2, 1, 0}, 0, 1);
    REQUIRE(c);
    CHECK(c->kind == GridConflict::Kind::Edge);
    CHECK(c->t == 1);
    CHECK((c->a_from == 1 && c->a_to == 2 && c->b_from == 2 && c->b_to == 1));
  }
  SECTION("crossing diagonals: 1 -> 7 against 2 -> 6") {
    const auto c = first_grid_conflict(g, GridPath{0, 1, 7}, GridPath{3, 2, 6}, 0, 1);
    REQUIRE(c);
    CHECK(c->kind == GridConflict::Kind::Crossing);
    CHECK(c->t == 1);
  }
  SECTION("following one cell behind is no conflict") {
    CHECK_FALSE(first_grid_conflict(g, GridPath{0, 1, 2, 3}, GridPath{1, 2, 3, 4}, 0, 1));
  }
  SECTION("an agent stays at its goal after its path ends") {
    const auto c = first_grid_conflict(g, GridPath{2}, GridPath{0, 1, 2, 3}, 0, 1);
    REQUIRE(c);
    CHECK(c->t == 2);
    CHECK(count_grid_conflicts(g, GridPath{2}, GridPath{0, 1, 2, 3}) == 1);
    CHECK_FALSE(first_grid_conflict(g, GridPath{2}, GridPath{5, 6, 7, 8}, 0, 1));
  }
  SECTION("the earliest conflict over all pairs; a vertex at t before a move conflict between t and t + 1") {
    // Agents 0 and 1 swap cells 1 and 2 between steps 1 and 2; agent 1 reaches agent
    // 2's cell 7 only at step 4. So the swap (t = 1) is first.
    const GridPath p0{0, 1, 2}, p1{3, 2, 1, 6, 7}, p2{7};
    std::vector<const GridPath*> all{&p0, &p1, &p2};
    const auto c = first_grid_conflict(g, all);
    REQUIRE(c);
    CHECK(c->kind == GridConflict::Kind::Edge);
    CHECK((c->a == 0 && c->b == 1 && c->t == 1));
    // A vertex conflict at step 1 between other agents comes first.
    const GridPath p3{6, 1};
    all.push_back(&p3);
    const auto d = first_grid_conflict(g, all);
    REQUIRE(d);
    CHECK(d->kind == GridConflict::Kind::Vertex);
    CHECK((d->a == 0 && d->b == 3 && d->t == 1));
  }
}
