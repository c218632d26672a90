#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <memory>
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

// Independent: do points moving linearly a0 -> a1 and b0 -> b1 in one step meet?
bool points_meet(const GridCbsMap& g, int a0, int a1, int b0, int b1) {
  const long d0x = g.col(a0) - g.col(b0), d0y = g.row(a0) - g.row(b0);
  const long ddx = (g.col(a1) - g.col(a0)) - (g.col(b1) - g.col(b0));
  const long ddy = (g.row(a1) - g.row(a0)) - (g.row(b1) - g.row(b0));
  if (ddx == 0 && ddy == 0) return d0x == 0 && d0y == 0;
  if (d0x * ddy - d0y * ddx != 0) return false;
  const long num = -(d0x * ddx + d0y * ddy);
  return num >= 0 && num <= ddx * ddx + ddy * ddy;
}

bool allowed_step(const GridCbsMap& g, int from, int to) {
  if (from == to) return true;
  for (int d = 0; d < GridCbsMap::kDirections; ++d)
    if (g.can_move(from, d) && g.neighbour(from, d) == to) return true;
  return false;
}

// Every path legal and no two points ever meet on the grid clock (until all have stopped).
void check_plan(const GridCbsMap& g, const GridCbsProblem& p, const GridCbsOutcome& out) {
  REQUIRE(out.status == Status::Solved);
  REQUIRE(out.paths.size() == p.starts.size());
  GridCost sum;
  std::size_t horizon = 0;
  for (std::size_t k = 0; k < out.paths.size(); ++k) {
    const GridPath& path = out.paths[k];
    REQUIRE(!path.empty());
    CHECK(path.front() == p.starts[k]);
    CHECK(path.back() == p.goals[k]);
    for (std::size_t t = 1; t < path.size(); ++t) CHECK(allowed_step(g, path[t - 1], path[t]));
    sum = sum + grid_path_cost(g, path);
    horizon = std::max(horizon, path.size());
  }
  CHECK(sum == out.objective);
  for (std::size_t i = 0; i < out.paths.size(); ++i)
    for (std::size_t j = i + 1; j < out.paths.size(); ++j)
      for (int t = 0; t < static_cast<int>(horizon); ++t) {
        INFO("agents " << i << ", " << j << ", step " << t);
        CHECK_FALSE(points_meet(g, cell_at(out.paths[i], t), cell_at(out.paths[i], t + 1),
                                cell_at(out.paths[j], t), cell_at(out.paths[j], t + 1)));
      }
}

// Independent optimum: Dijkstra in the joint space of all agents. An agent that has
// not finished pays for every action (move or wait); at its goal it may finish,
// after which it stays there for free. This is the sum of costs of standard CBS.
// A state is (cells of all agents, finished bits), encoded as one integer.
GridCost joint_optimum(const GridCbsMap& g, const GridCbsProblem& p) {
  const std::size_t n = p.starts.size();
  const long cells = g.cells();
  auto encode = [&](const std::vector<int>& at, unsigned done) {
    long key = 0;
    for (std::size_t k = 0; k < n; ++k) key = key * cells + at[k];
    return key * (1L << n) + static_cast<long>(done);
  };
  long states = 1L << n;
  for (std::size_t k = 0; k < n; ++k) states *= cells;
  std::vector<GridCost> best(static_cast<std::size_t>(states), GridCost{-1, 0});
  std::vector<std::vector<int>> at_of(static_cast<std::size_t>(states));
  struct Item {
    GridCost cost;
    long key;
    unsigned done;
  };
  auto later = [](const Item& a, const Item& b) { return compare(a.cost, b.cost) > 0; };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> q(later);
  const long k0 = encode(p.starts, 0);
  best[static_cast<std::size_t>(k0)] = {};
  at_of[static_cast<std::size_t>(k0)] = p.starts;
  q.push({{}, k0, 0});
  const unsigned all_done = (1U << n) - 1;
  while (!q.empty()) {
    const Item it = q.top();
    q.pop();
    if (compare(it.cost, best[static_cast<std::size_t>(it.key)]) > 0) continue;
    if (it.done == all_done) return it.cost;
    const std::vector<int> at = at_of[static_cast<std::size_t>(it.key)];
    // Actions per agent: 8 wait, 0..7 move, 9 finish (only at its goal), 10 stay finished.
    std::vector<std::vector<int>> options(n);
    for (std::size_t k = 0; k < n; ++k) {
      if ((it.done >> k) & 1U) {
        options[k] = {10};
        continue;
      }
      options[k] = {8};
      if (at[k] == p.goals[k]) options[k].push_back(9);
      for (int d = 0; d < GridCbsMap::kDirections; ++d)
        if (g.can_move(at[k], d)) options[k].push_back(d);
    }
    std::vector<std::size_t> pick(n, 0);
    std::vector<int> next(n);
    while (true) {
      GridCost cost = it.cost;
      unsigned done = it.done;
      for (std::size_t k = 0; k < n; ++k) {
        const int a = options[k][pick[k]];
        next[k] = a < 8 ? g.neighbour(at[k], a) : at[k];
        if (a == 9) done |= 1U << k;
        if (a <= 8) cost = cost + (a < 8 && GridCbsMap::diagonal(a) ? GridCost{0, 1} : GridCost{1, 0});
      }
      bool ok = true;
      for (std::size_t i = 0; i < n && ok; ++i)
        for (std::size_t j = i + 1; j < n && ok; ++j) ok = !points_meet(g, at[i], next[i], at[j], next[j]);
      const long key = encode(next, done);
      GridCost& b = best[static_cast<std::size_t>(key)];
      if (ok && (b.straight < 0 || compare(cost, b) < 0)) {
        b = cost;
        at_of[static_cast<std::size_t>(key)] = next;
        q.push({cost, key, done});
      }
      std::size_t k = 0;
      while (k < n && ++pick[k] == options[k].size()) pick[k++] = 0;
      if (k == n) break;
    }
  }
  return {-1, 0};  // no plan
}

GridCbsOutcome search(const GridCbsProblem& p, std::uint64_t node_limit = 100000,
                      const TerminationCondition& stop = TerminationCondition()) {
  HighLevelStats stats;
  GridAstarStats astar;
  return grid_cbs_search(p, node_limit, stop, stats, astar);
}

}  // namespace

TEST_CASE("Grid CBS search: swap in a corridor with a side pocket, optimal by hand", "[grid_cbs]") {
  // 5 x 2 cells; the pocket P = (2, 1) is the only free cell of the top row.
  //
  //   1 # # P # #
  //   0 A . . . B       A: (0, 0) -> (4, 0), B: (4, 0) -> (0, 0)
  //     0 1 2 3 4
  //
  // One agent must step into P while the other passes (a detour of 2 moves). The
  // pocket agent is in P at step 3 at the earliest, and the other agent, 2 moves
  // from (2, 0), may only be there while P is occupied: it must lose 1 step. So
  // the optimum is 4 + 4 + 2 + 1 = 11 cells (e.g. A: 0 1 2 P 2 3 4, B: 4 3 3 2 1 0).
  const GridCbsMap g =
      GridCbsMap::build(room(5, 2, {{Vec2(0, 1), Vec2(2, 2)}, {Vec2(3, 1), Vec2(5, 2)}}), 1.0, 0.0);
  const GridCbsProblem p{{&g, &g}, {g.index(0, 0), g.index(4, 0)}, {g.index(4, 0), g.index(0, 0)}};
  const GridCbsOutcome out = search(p);
  check_plan(g, p, out);
  CHECK(out.objective == GridCost{11, 0});
  CHECK(joint_optimum(g, p) == GridCost{11, 0});
}

TEST_CASE("Grid CBS search: two agents crossing, optimal by hand", "[grid_cbs]") {
  // 5 x 5 room. A: (0, 2) -> (4, 2), B: (2, 0) -> (2, 4); both straight lines pass
  // (2, 2) at step 2. Cheapest repair: one agent swaps two straight moves for two
  // diagonals around it (+ 2 sqrt(2) - 2 < 1, a wait). Optimum 6 + 2 sqrt(2).
  //
  //   4 . . B . .
  //   3 . . | . .
  //   2 A - + - A
  //   1 . . | . .
  //   0 . . B . .
  const GridCbsMap g = GridCbsMap::build(room(5, 5), 1.0, 0.0);
  const GridCbsProblem p{{&g, &g}, {g.index(0, 2), g.index(2, 0)}, {g.index(4, 2), g.index(2, 4)}};
  const GridCbsOutcome out = search(p);
  check_plan(g, p, out);
  CHECK(out.objective == GridCost{6, 2});
  CHECK(joint_optimum(g, p) == GridCost{6, 2});
}

TEST_CASE("Grid CBS search: optimal against the joint-space optimum on random small grids", "[grid_cbs]") {
  Rng rng(2024);
  int solved = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const bool three = trial % 4 == 0;
    const int w = three ? 4 : 5;
    const int h = three ? 3 : 4;
    Map m = room(w, h);
    for (int k = 0; k < 2; ++k) {
      const Vec2 lo(static_cast<double>(uniform_index(rng, static_cast<std::uint64_t>(w))),
                    static_cast<double>(uniform_index(rng, static_cast<std::uint64_t>(h))));
      m.obstacles.push_back({lo + Vec2(0.2, 0.2), lo + Vec2(0.8, 0.8)});
    }
    const GridCbsMap g = GridCbsMap::build(m, 1.0, 0.0);
    std::vector<int> free_cells;
    for (int c = 0; c < g.cells(); ++c)
      if (g.free(c)) free_cells.push_back(c);
    const std::size_t n = three ? 3 : 2;
    GridCbsProblem p;
    std::vector<int> starts = free_cells, goals = free_cells;
    for (std::size_t k = 0; k < n; ++k) {
      std::swap(starts[k], starts[k + uniform_index(rng, starts.size() - k)]);
      std::swap(goals[k], goals[k + uniform_index(rng, goals.size() - k)]);
      p.maps.push_back(&g);
      p.starts.push_back(starts[k]);
      p.goals.push_back(goals[k]);
    }
    bool connected = true;
    for (std::size_t k = 0; k < n; ++k) connected &= grid_reachable(g, p.starts[k], p.goals[k]);
    if (!connected) continue;
    INFO("trial " << trial);
    const GridCost best = joint_optimum(g, p);
    if (best.straight < 0) continue;  // no plan at all (CBS would not stop by itself)
    const GridCbsOutcome out = search(p);
    check_plan(g, p, out);
    CHECK(out.objective == best);
    ++solved;
  }
  CHECK(solved >= 12);
}

TEST_CASE("Grid CBS search: limits, determinism and bad input", "[grid_cbs]") {
  const GridCbsMap g =
      GridCbsMap::build(room(5, 2, {{Vec2(0, 1), Vec2(2, 2)}, {Vec2(3, 1), Vec2(5, 2)}}), 1.0, 0.0);
  const GridCbsProblem p{{&g, &g}, {g.index(0, 0), g.index(4, 0)}, {g.index(4, 0), g.index(0, 0)}};
  SECTION("node limit") {
    HighLevelStats stats;
    GridAstarStats astar;
    const GridCbsOutcome out = grid_cbs_search(p, 1, TerminationCondition(), stats, astar);
    CHECK(out.status == Status::NodeLimit);
    CHECK(stats.expanded == 1);
    CHECK(out.message.rfind("grid CBS stopped (node_limit) after 1 expansions, ", 0) == 0);
  }
  SECTION("cancel") {
    auto flag = std::make_shared<std::atomic<bool>>(true);
    const GridCbsOutcome out = search(p, 100000, TerminationCondition::cancel_flag(flag));
    CHECK(out.status == Status::Cancelled);
  }
  SECTION("determinism") {
    const GridCbsOutcome a = search(p);
    const GridCbsOutcome b = search(p);
    CHECK(a.paths == b.paths);
  }
  SECTION("an impossible swap runs into the node limit (CBS cannot prove it)") {
    //   A . B    a 1 x 3 corridor: the agents can never pass each other
    const GridCbsMap c = GridCbsMap::build(room(3, 1), 1.0, 0.0);
    const GridCbsProblem q{{&c, &c}, {0, 2}, {2, 0}};
    CHECK(search(q, 200).status == Status::NodeLimit);
  }
  SECTION("two agents in one cell at step 0: both children fail, the tree runs dry") {
    const GridCbsProblem q{{&g, &g}, {g.index(1, 0), g.index(1, 0)}, {g.index(0, 0), g.index(4, 0)}};
    const GridCbsOutcome out = search(q);
    CHECK(out.status == Status::Infeasible);
    CHECK(out.message ==
          "grid CBS: every branch of the constraint tree failed, so no conflict-free plan exists");
  }
  SECTION("sizes") {
    const GridCbsProblem bad{{&g}, {0, 1}, {1, 0}};
    CHECK_THROWS_WITH(search(bad),
                      "grid_cbs_search: maps, starts and goals must be non-empty and of one size");
  }
}
