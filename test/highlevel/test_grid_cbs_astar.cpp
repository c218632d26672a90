#include <catch2/catch.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <numbers>
#include <queue>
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

GridAstarResult plan(const GridCbsMap& g, int start, int goal, const std::vector<GridConstraint>& cons = {}) {
  GridAstarStats stats;
  return plan_grid_path(g, start, goal, cons, TerminationCondition(), stats);
}

// Independent shortest distances (Dijkstra on doubles over the allowed moves, no waits).
std::vector<double> dijkstra(const GridCbsMap& g, int from) {
  std::vector<double> dist(static_cast<std::size_t>(g.cells()), 1e300);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[static_cast<std::size_t>(from)] = 0.0;
  q.push({0.0, from});
  while (!q.empty()) {
    const auto [d, c] = q.top();
    q.pop();
    if (d > dist[static_cast<std::size_t>(c)]) continue;
    for (int k = 0; k < GridCbsMap::kDirections; ++k) {
      if (!g.can_move(c, k)) continue;
      const int n = g.neighbour(c, k);
      const double nd = d + (GridCbsMap::diagonal(k) ? std::numbers::sqrt2 : 1.0) * g.cell();
      if (nd < dist[static_cast<std::size_t>(n)]) {
        dist[static_cast<std::size_t>(n)] = nd;
        q.push({nd, n});
      }
    }
  }
  return dist;
}

// Path well formed: starts and ends where asked, every step a wait or an allowed move.
void check_path(const GridCbsMap& g, const GridPath& p, int start, int goal) {
  REQUIRE(!p.empty());
  CHECK(p.front() == start);
  CHECK(p.back() == goal);
  for (std::size_t t = 1; t < p.size(); ++t) {
    if (p[t] == p[t - 1]) continue;
    bool allowed = false;
    for (int k = 0; k < GridCbsMap::kDirections; ++k)
      allowed |= g.can_move(p[t - 1], k) && g.neighbour(p[t - 1], k) == p[t];
    CHECK(allowed);
  }
}

}  // namespace

TEST_CASE("A*: on an empty grid every cost is the octile distance", "[grid_cbs]") {
  const GridCbsMap g = GridCbsMap::build(room(6, 5), 1.0, 0.0);
  for (int s = 0; s < g.cells(); ++s) {
    for (int e = 0; e < g.cells(); ++e) {
      const GridAstarResult r = plan(g, s, e);
      REQUIRE(r.status == Status::Solved);
      CHECK(r.cost == octile_cost(g.col(s) - g.col(e), g.row(s) - g.row(e)));
      CHECK(grid_path_cost(g, r.path) == r.cost);
      check_path(g, r.path, s, e);
    }
  }
}

TEST_CASE("A*: around a wall, the sum of the octile legs", "[grid_cbs]") {
  // 7 x 5 grid, wall [3, 4] x [0, 4]: column 3 is open only in the top row. S = (1, 1),
  // G = (5, 1). The diagonals into and out of (3, 4) would cut the wall's corner, so
  // the path is S -> (2, 4) [octile: 1 diagonal + 2 straight], (2, 4) -> (3, 4) -> (4, 4)
  // [2 straight], (4, 4) -> G [1 diagonal + 2 straight]: 6 + 2 sqrt(2).
  //
  //   4 . . . . . . .
  //   3 . . . # . . .
  //   2 . . . # . . .
  //   1 . S . # . G .
  //   0 . . . # . . .
  //     0 1 2 3 4 5 6
  const GridCbsMap g = GridCbsMap::build(room(7, 5, {{Vec2(3, 0), Vec2(4, 4)}}), 1.0, 0.0);
  const GridAstarResult r = plan(g, g.index(1, 1), g.index(5, 1));
  REQUIRE(r.status == Status::Solved);
  const GridCost legs = octile_cost(1, 3) + GridCost{2, 0} + octile_cost(1, 3);
  CHECK(r.cost == legs);
  CHECK(r.cost == GridCost{6, 2});
  check_path(g, r.path, g.index(1, 1), g.index(5, 1));
  // In length units (cell 1).
  CHECK(r.cost.value(1.0) == Approx(6 + 2 * std::numbers::sqrt2));
}

TEST_CASE("A*: agrees with an independent Dijkstra on random grids", "[grid_cbs]") {
  Rng rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    Map m = room(16, 12);
    for (int k = 0; k < 14; ++k) {
      const Vec2 lo(uniform(rng, 0, 14), uniform(rng, 0, 10));
      m.obstacles.push_back({lo, lo + Vec2(uniform(rng, 0.2, 3), uniform(rng, 0.2, 3))});
    }
    const GridCbsMap g = GridCbsMap::build(m, 1.0, trial % 2 ? 0.3 : 0.0);
    for (int q = 0; q < 10; ++q) {
      const int s = static_cast<int>(uniform_index(rng, static_cast<std::uint64_t>(g.cells())));
      const int e = static_cast<int>(uniform_index(rng, static_cast<std::uint64_t>(g.cells())));
      if (!g.free(s) || !g.free(e)) continue;
      const double d = dijkstra(g, s)[static_cast<std::size_t>(e)];
      const GridAstarResult r = plan(g, s, e);
      INFO("trial " << trial << " query " << q);
      CHECK((r.status == Status::Solved) == (d < 1e300));
      CHECK((r.status == Status::Solved) == grid_reachable(g, s, e));
      if (r.status != Status::Solved) continue;
      CHECK(r.cost.value(1.0) == Approx(d).epsilon(1e-12));
      check_path(g, r.path, s, e);
    }
  }
}

TEST_CASE("A*: constraints are respected and cost what they must", "[grid_cbs]") {
  // 1 x 5 corridor (one row): S = 0, G = 4; no way around anything.
  //
  //   S . . . G
  const GridCbsMap g = GridCbsMap::build(room(5, 1), 1.0, 0.0);
  using K = GridConstraint::Kind;
  SECTION("a vertex constraint on the way costs one wait") {
    const GridAstarResult r = plan(g, 0, 4, {{K::Vertex, 2, -1, 2}});
    REQUIRE(r.status == Status::Solved);
    CHECK(r.cost == GridCost{5, 0});
    CHECK(cell_at(r.path, 2) != 2);
  }
  SECTION("an edge constraint forbids that move at that step only") {
    const GridAstarResult r = plan(g, 0, 4, {{K::Edge, 1, 2, 1}});
    REQUIRE(r.status == Status::Solved);
    CHECK(r.cost == GridCost{5, 0});
    CHECK_FALSE((cell_at(r.path, 1) == 1 && cell_at(r.path, 2) == 2));
  }
  SECTION("a later constraint on the goal delays the arrival until after it") {
    const GridAstarResult r = plan(g, 0, 4, {{K::Vertex, 4, -1, 9}});
    REQUIRE(r.status == Status::Solved);
    CHECK(r.path.size() == 11);  // at the goal at step 10, never at step 9
    CHECK(r.path.back() == 4);
    CHECK(cell_at(r.path, 9) != 4);
    CHECK(r.cost == GridCost{10, 0});
  }
  SECTION("a constraint on the start at step 0 leaves no plan") {
    CHECK(plan(g, 0, 4, {{K::Vertex, 0, -1, 0}}).status == Status::Infeasible);
  }
  SECTION("a blocked corridor at every time of a long window: wait it out") {
    std::vector<GridConstraint> cons;
    for (int t = 0; t <= 20; ++t) cons.push_back({K::Vertex, 3, -1, t});
    const GridAstarResult r = plan(g, 0, 4, cons);
    REQUIRE(r.status == Status::Solved);
    CHECK(r.path.size() == 23);  // cell 3 free from step 21, goal at 22
  }
}

TEST_CASE("A*: diagonal detour beats a wait when it is cheaper", "[grid_cbs]") {
  // 5 x 3 room, S = (0, 1), G = (4, 1); cell (2, 1) forbidden at step 2. Going
  // around through (2, 0) or (2, 2) takes two diagonals: 2 + 2 sqrt(2) < 5.
  const GridCbsMap g = GridCbsMap::build(room(5, 3), 1.0, 0.0);
  const GridAstarResult r =
      plan(g, g.index(0, 1), g.index(4, 1), {{GridConstraint::Kind::Vertex, g.index(2, 1), -1, 2}});
  REQUIRE(r.status == Status::Solved);
  CHECK(r.cost == GridCost{2, 2});
}

TEST_CASE("A*: stops when the termination condition fires", "[grid_cbs]") {
  // A goal walled off while the start's side is large: the search runs until it
  // has seen every state, far more than 1024, so the stop is checked on the way.
  const GridCbsMap g = GridCbsMap::build(room(200, 100, {{Vec2(190, 0), Vec2(191, 100)}}), 1.0, 0.0);
  auto flag = std::make_shared<std::atomic<bool>>(true);
  GridAstarStats stats;
  const GridAstarResult r =
      plan_grid_path(g, g.index(0, 0), g.index(199, 0), {}, TerminationCondition::cancel_flag(flag), stats);
  CHECK(r.status == Status::Cancelled);
  CHECK(stats.expanded < static_cast<std::uint64_t>(g.cells()));
  GridAstarStats all;
  CHECK(plan_grid_path(g, g.index(0, 0), g.index(199, 0), {}, TerminationCondition(), all).status ==
        Status::Infeasible);
  CHECK(all.expanded == 190u * 100u);
  CHECK_THROWS_WITH(plan_grid_path(g, -1, 0, {}, TerminationCondition(), all),
                    "plan_grid_path: start or goal cell outside the grid");
}

TEST_CASE("A*: among plans of equal cost, fewer conflicts with the other agents' paths", "[grid_cbs]") {
  // 4 x 3 room. A: (0, 0) -> (3, 1), octile 1 diagonal + 2 straight, in three
  // orders (D S S, S D S, S S D). B stands at (2, 1) for ever; only S S D misses it.
  //
  //   2 . . . .
  //   1 . . B G
  //   0 A . . .
  const GridCbsMap g = GridCbsMap::build(room(4, 3), 1.0, 0.0);
  const GridPath b{g.index(2, 1)};
  const std::vector<const GridPath*> avoid{&b};
  GridAstarStats stats;
  const GridAstarResult r =
      plan_grid_path(g, g.index(0, 0), g.index(3, 1), {}, TerminationCondition(), stats, avoid);
  REQUIRE(r.status == Status::Solved);
  CHECK(r.cost == GridCost{2, 1});
  CHECK(count_grid_conflicts(g, r.path, b) == 0);
  CHECK(r.path == GridPath{g.index(0, 0), g.index(1, 0), g.index(2, 0), g.index(3, 1)});
  // A: (0, 0) -> (2, 1), 1 diagonal + 1 straight: D S via (1, 1) or S D via (1, 0).
  // Between steps 0 and 1, B crosses A's first diagonal ((1, 0) -> (0, 1)), or
  // swaps with it ((1, 1) -> (0, 0)); both times only S D is free of conflicts.
  //
  //   1 . . G
  //   0 A . .
  for (const GridPath& other :
       {GridPath{g.index(1, 0), g.index(0, 1)}, GridPath{g.index(1, 1), g.index(0, 0)}}) {
    const std::vector<const GridPath*> one{&other};
    const GridAstarResult d =
        plan_grid_path(g, g.index(0, 0), g.index(2, 1), {}, TerminationCondition(), stats, one);
    REQUIRE(d.status == Status::Solved);
    CHECK(d.cost == GridCost{1, 1});
    CHECK(count_grid_conflicts(g, d.path, other) == 0);
    CHECK(d.path[1] == g.index(1, 0));
  }
  // Property on random maps: the avoidance never changes the cost.
  Rng rng(5);
  Map m = room(12, 9);
  for (int k = 0; k < 8; ++k) {
    const Vec2 lo(uniform(rng, 0, 11), uniform(rng, 0, 8));
    m.obstacles.push_back({lo, lo + Vec2(uniform(rng, 0.2, 2), uniform(rng, 0.2, 2))});
  }
  const GridCbsMap h = GridCbsMap::build(m, 1.0, 0.0);
  std::vector<int> free_cells;
  for (int c = 0; c < h.cells(); ++c)
    if (h.free(c)) free_cells.push_back(c);
  auto pick = [&] { return free_cells[uniform_index(rng, free_cells.size())]; };
  for (int q = 0; q < 40; ++q) {
    std::vector<GridPath> others;
    for (int k = 0; k < 3; ++k) {
      const GridAstarResult o = plan(h, pick(), pick());
      if (o.status == Status::Solved) others.push_back(o.path);
    }
    std::vector<const GridPath*> view;
    for (const GridPath& o : others) view.push_back(&o);
    const int s = pick(), e = pick();
    const GridAstarResult plain = plan(h, s, e);
    GridAstarStats st;
    const GridAstarResult avoiding = plan_grid_path(h, s, e, {}, TerminationCondition(), st, view);
    REQUIRE(plain.status == avoiding.status);
    if (plain.status != Status::Solved) continue;
    CHECK(plain.cost == avoiding.cost);
    check_path(h, avoiding.path, s, e);
  }
}
