#pragma once
// The pieces of grid CBS (grid_cbs.hpp, which says what the plans guarantee):
// the grid, exact costs, space-time A*, grid conflicts and the constraint tree
// (internal to cecbs_highlevel; the tests of those pieces use them).
//
// The constraint tree is CE-CBS's (constraint_tree_search.hpp): grid CBS is one
// of its domains, with cell paths as plans and exact GridCost sums as costs.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/grid_cbs.hpp"

namespace cecbs {

// A path cost a c + b sqrt(2) c held exactly: `straight` counts straight moves and
// waits, `diagonal` diagonal moves. Ordered by value, exactly (sqrt(2) is
// irrational, so two costs are equal only when both counts are).
struct GridCost {
  std::int64_t straight = 0;
  std::int64_t diagonal = 0;

  double value(double cell) const;  // a c + b sqrt(2) c
  GridCost operator+(const GridCost& o) const { return {straight + o.straight, diagonal + o.diagonal}; }
  GridCost operator-(const GridCost& o) const { return {straight - o.straight, diagonal - o.diagonal}; }
  friend bool operator==(const GridCost&, const GridCost&) = default;
};
// Sign of the value of a - b: -1, 0 or +1.
int compare(const GridCost& a, const GridCost& b);
inline bool operator<(const GridCost& a, const GridCost& b) {
  return compare(a, b) < 0;
}
// Octile distance between cells dx, dy apart: min(dx, dy) diagonals and
// |dx - dy| straight moves.
GridCost octile_cost(int dx, int dy);

// One grid for one clearance (0: bodies ignored; r: inflated for radius r). Not
// the MovingAI map (cecbs::GridMap, formats/movingai.hpp): this is the free-cell
// graph grid CBS searches, built from a scenario's rectangles.
class GridCbsMap {
 public:
  // Directions, counter-clockwise from east: E, NE, N, NW, W, SW, S, SE (odd = diagonal).
  static constexpr int kDirections = 8;
  static constexpr int kDx[kDirections] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDy[kDirections] = {0, 1, 1, 1, 0, -1, -1, -1};
  static bool diagonal(int dir) { return dir % 2 == 1; }
  // Grids of more cells are refused (memory); see build().
  static constexpr std::int64_t kMaxCells = std::int64_t{1} << 25;

  // Numbers of (cols, rows) the map's bounds give for `cell` (as described above),
  // as whole numbers in doubles (a tiny cell may give more than any int holds).
  static std::pair<double, double> dimensions(const Map& map, double cell);
  // The grid of `map` for cells of side `cell` (finite, > 0) and a body clearance
  // (0 or an agent radius, finite, >= 0). Throws std::invalid_argument on a bad
  // cell or clearance, on a grid with no cell, or with more than kMaxCells cells
  // ("grid: cell 0.001 gives 540000 x 540000 cells, more than 33554432; use a larger cell").
  static GridCbsMap build(const Map& map, double cell, double clearance);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int cells() const { return cols_ * rows_; }
  double cell() const { return cell_; }
  double clearance() const { return clearance_; }
  int index(int col, int row) const { return row * cols_ + col; }
  int col(int idx) const { return idx % cols_; }
  int row(int idx) const { return idx / cols_; }
  bool in_grid(int col, int row) const { return col >= 0 && row >= 0 && col < cols_ && row < rows_; }
  Vec2 centre(int idx) const;
  // The cell containing p (borders as described above), or nullopt outside the grid.
  std::optional<int> cell_of(const Vec2& p) const;
  bool free(int idx) const { return free_[static_cast<std::size_t>(idx)] != 0; }
  // True iff the move from free cell idx in direction dir is allowed (rules above).
  bool can_move(int idx, int dir) const { return (moves_[static_cast<std::size_t>(idx)] >> dir) & 1U; }
  // The cell one step from idx in direction dir (the caller ensures it is in the grid).
  int neighbour(int idx, int dir) const { return idx + kDy[dir] * cols_ + kDx[dir]; }
  int blocked_cells() const;

 private:
  GridCbsMap() = default;
  void block_obstacle_cells(const Map& map);
  void block_inflated_cells(const Map& map);
  void allow_moves();
  void forbid_touching_moves(const Map& map);

  int cols_ = 0;
  int rows_ = 0;
  double cell_ = 1.0;
  double clearance_ = 0.0;
  Vec2 origin_{0.0, 0.0};
  std::vector<std::uint8_t> free_;   // per cell: 1 free, 0 blocked
  std::vector<std::uint8_t> moves_;  // per cell: bit dir set iff can_move(idx, dir)
};

// True iff `to` can be reached from `from` by allowed moves (breadth-first search).
bool grid_reachable(const GridCbsMap& map, int from, int to);

// A cell path on the grid clock: path[t] is the cell at step t; after the last
// step the agent stays at path.back() for ever.
using GridPath = std::vector<int>;
inline int cell_at(const GridPath& path, int t) {
  return t < static_cast<int>(path.size()) ? path[static_cast<std::size_t>(t)] : path.back();
}
// The CBS cost of a path: its moves and waits up to its last step.
GridCost grid_path_cost(const GridCbsMap& map, const GridPath& path);

// A constraint on one agent: Vertex forbids being in `cell` at step t; Edge forbids
// the move from `cell` (at step t) to `to` (at step t + 1).
struct GridConstraint {
  enum class Kind { Vertex, Edge };
  Kind kind = Kind::Vertex;
  int cell = 0;
  int to = -1;  // Edge only
  int t = 0;
  int agent = -1;  // the agent it constrains (read by the constraint tree; A* ignores it)
};

struct GridAstarStats {
  std::uint64_t calls = 0;
  std::uint64_t expanded = 0;   // states (cell, step) taken off the open list
  std::uint64_t generated = 0;  // states pushed
  double seconds = 0.0;
};

struct GridAstarResult {
  Status status = Status::Infeasible;  // Solved, Infeasible (no path), or the stop's reason
  GridPath path;                       // when Solved: path[0] = start, path.back() = goal
  GridCost cost;
};

// Space-time A* (octile heuristic). A goal is accepted at step t only when no
// vertex constraint forbids the goal cell at any step >= t, so the agent can stay
// there. Past the last constrained step T, states (cell, t > T) are merged, so the
// search is finite and Infeasible is exact. Returns an optimal path under the
// constraints (constraints whose cells are out of the grid are ignored). Ties in f
// go to fewer conflicts with the paths in `avoid` (the other agents' current
// plans: the conflict avoidance table of CBS's low level, Sharon et al. 2015; it never
// changes the cost), then to deeper states. Checks `stop` every 1024 expansions.
// Throws std::invalid_argument when start or goal is not a cell index of the grid.
GridAstarResult plan_grid_path(const GridCbsMap& map, int start, int goal,
                               std::span<const GridConstraint> constraints, const TerminationCondition& stop,
                               GridAstarStats& stats, std::span<const GridPath* const> avoid = {});

// The same search on one grid, keeping its buffers between calls (a large search's
// cost is mostly fresh memory). Not thread-safe: one planner per thread. The grid
// must outlive the planner.
class GridPathPlanner {
 public:
  explicit GridPathPlanner(const GridCbsMap& map);
  ~GridPathPlanner();
  GridPathPlanner(GridPathPlanner&&) noexcept;
  GridPathPlanner& operator=(GridPathPlanner&&) noexcept;
  const GridCbsMap& map() const { return *map_; }
  // As plan_grid_path on map().
  GridAstarResult plan(int start, int goal, std::span<const GridConstraint> constraints,
                       std::span<const GridPath* const> avoid, const TerminationCondition& stop,
                       GridAstarStats& stats);
  struct Buffers;

 private:
  const GridCbsMap* map_;
  std::unique_ptr<Buffers> buffers_;
};

// A conflict between agents a < b on the grid clock. Vertex: both in a_from (=
// b_from) at step t. Edge: they swap a_from <-> a_to between t and t + 1. Crossing:
// both make a diagonal move between t and t + 1, and the two moves are the two
// diagonals of one 2 x 2 block.
struct GridConflict {
  enum class Kind { Vertex, Edge, Crossing };
  Kind kind = Kind::Vertex;
  int a = 0;
  int b = 0;
  int t = 0;
  int a_from = 0, a_to = 0, b_from = 0, b_to = 0;
};

// The earliest conflict between two paths (a vertex conflict at t comes before a
// move conflict between t and t + 1), with agent indices a, b filled in.
std::optional<GridConflict> first_grid_conflict(const GridCbsMap& map, const GridPath& pa, const GridPath& pb,
                                                int a, int b);
// The earliest conflict among all paths; ties go to the lowest pair (a, b).
std::optional<GridConflict> first_grid_conflict(const GridCbsMap& map,
                                                std::span<const GridPath* const> paths);
// Number of conflicts (vertex, edge and crossing events) between two paths.
int count_grid_conflicts(const GridCbsMap& map, const GridPath& pa, const GridPath& pb);

// The discrete problem: per agent its grid (all of one size), start and goal cells.
struct GridCbsProblem {
  std::vector<const GridCbsMap*> maps;
  std::vector<int> starts;
  std::vector<int> goals;
};

struct GridCbsOutcome {
  Status status = Status::Infeasible;
  std::string message;          // why not solved
  std::vector<GridPath> paths;  // when Solved, per agent
  GridCost objective;           // when Solved: sum of the paths' costs (optimal)
};

// Standard CBS on the shared constraint tree (constraint_tree_search.hpp, W = 1):
// best-first on the exact sum of costs, ties on fewer conflicts (the events of
// count_grid_conflicts over all pairs), then on generation order. Expanding a
// node splits its earliest conflict into two children, each with one constraint
// on one of the two agents (Vertex for a vertex conflict; Edge on each agent's
// own move for edge and crossing conflicts), and replans that agent with
// plan_grid_path. Checks `stop` before every expansion and inside A*; stops
// with NodeLimit when node_limit nodes were expanded and the next is not
// conflict-free. Adds to `stats` (expanded, generated, dropped_children,
// low_level_calls, low_level_time_s) and `astar`. Infeasible when the tree runs out of nodes (then
// no plan exists). Throws std::invalid_argument on inconsistent sizes.
GridCbsOutcome grid_cbs_search(const GridCbsProblem& problem, std::uint64_t node_limit,
                               const TerminationCondition& stop, HighLevelStats& stats,
                               GridAstarStats& astar);

}  // namespace cecbs
