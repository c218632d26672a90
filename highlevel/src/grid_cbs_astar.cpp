// Space-time A* of grid CBS (the low level of standard CBS, Sharon et al. 2015):
// states (cell, step), one step per action, octile heuristic, and ties broken by
// a conflict avoidance table.

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "grid_cbs_internal.hpp"

namespace cecbs {

namespace {

// The constraints of one agent as hash sets, and the steps that bound them.
class ConstraintTable {
 public:
  ConstraintTable(const GridCbsMap& map, int goal, std::span<const GridConstraint> constraints)
      : cells_(static_cast<std::uint64_t>(map.cells())) {
    for (const GridConstraint& c : constraints) {
      if (c.cell < 0 || c.cell >= map.cells() || c.t < 0) continue;
      if (c.kind == GridConstraint::Kind::Vertex) {
        vertex_.insert(vertex_key(c.cell, c.t));
        last_step_ = std::max(last_step_, c.t);
        if (c.cell == goal) goal_free_from_ = std::max(goal_free_from_, c.t + 1);
      } else if (const int d = direction(map, c.cell, c.to); d >= 0) {
        edge_.insert(edge_key(c.cell, d, c.t));
        last_step_ = std::max(last_step_, c.t + 1);
      }
    }
  }

  // Vertex constraints have t <= last step, edge constraints t + 1 <= last step.
  bool vertex_forbidden(int cell, int t) const {
    return t <= last_step_ && !vertex_.empty() && vertex_.count(vertex_key(cell, t));
  }
  bool edge_forbidden(int cell, int dir, int t) const {
    return t < last_step_ && !edge_.empty() && edge_.count(edge_key(cell, dir, t));
  }
  // The goal may be accepted at step t iff t >= goal_free_from (no vertex constraint on it at or after t).
  int goal_free_from() const { return goal_free_from_; }
  // Past this step nothing is constrained, so (cell, t) and (cell, t') with t, t' >= it are one state.
  int merge_step() const { return last_step_ + 1; }

 private:
  static int direction(const GridCbsMap& map, int from, int to) {
    for (int d = 0; d < GridCbsMap::kDirections; ++d) {
      const int c = map.col(from) + GridCbsMap::kDx[d];
      const int r = map.row(from) + GridCbsMap::kDy[d];
      if (map.in_grid(c, r) && map.index(c, r) == to) return d;
    }
    return -1;  // not a move of the grid: it can never be taken, nothing to forbid
  }
  std::uint64_t vertex_key(int cell, int t) const {
    return static_cast<std::uint64_t>(t) * cells_ + static_cast<std::uint64_t>(cell);
  }
  std::uint64_t edge_key(int cell, int dir, int t) const {
    return vertex_key(cell, t) * GridCbsMap::kDirections + static_cast<std::uint64_t>(dir);
  }

  std::uint64_t cells_;
  std::unordered_set<std::uint64_t> vertex_;
  std::unordered_set<std::uint64_t> edge_;
  int last_step_ = -1;
  int goal_free_from_ = 0;
};

// The direction of the step from cell a to its neighbour b, or -1.
int step_direction(const GridCbsMap& map, int a, int b) {
  const int dc = map.col(b) - map.col(a);
  const int dr = map.row(b) - map.row(a);
  for (int d = 0; d < GridCbsMap::kDirections; ++d)
    if (GridCbsMap::kDx[d] == dc && GridCbsMap::kDy[d] == dr) return d;
  return -1;
}

// The conflict avoidance table, as CBS's low level uses it (Sharon et al. 2015):
// the other agents' paths, so that among plans of equal cost A* prefers the ones
// with fewer conflicts (vertex, edge, crossing, as in grid_cbs_conflicts.cpp) with them.
class AvoidanceTable {
 public:
  AvoidanceTable(const GridCbsMap& map, std::span<const GridPath* const> paths)
      : map_(map), cells_(static_cast<std::uint64_t>(map.cells())) {
    for (const GridPath* p : paths) {
      if (!p || p->empty()) continue;
      const int last = static_cast<int>(p->size()) - 1;
      for (int t = 0; t < last; ++t) {
        const int a = (*p)[static_cast<std::size_t>(t)];
        const int b = (*p)[static_cast<std::size_t>(t) + 1];
        ++vertex_[key(a, t)];
        if (const int d = a != b ? step_direction(map, a, b) : -1; d >= 0) moves_.insert(key(a, t) * 8 + d);
      }
      parked_[p->back()].push_back(last);  // there from step `last` on, for ever
    }
  }

  bool empty() const { return parked_.empty(); }

  // Conflicts of the move (or wait) cell -> next between steps t and t + 1.
  int conflicts(int cell, int next, int t) const {
    int n = 0;
    if (const auto it = vertex_.find(key(next, t + 1)); it != vertex_.end()) n += it->second;
    if (const auto it = parked_.find(next); it != parked_.end())
      for (const int from : it->second) n += from <= t + 1;
    if (next == cell) return n;
    const int d = step_direction(map_, cell, next);
    n += moves_.count(key(next, t) * 8 + static_cast<std::uint64_t>((d + 4) % 8));  // a swap
    if (GridCbsMap::diagonal(d)) {
      // The other diagonal of the block, either way: side cells a = cell + dx, b = cell + dy.
      const int a = map_.index(map_.col(cell) + GridCbsMap::kDx[d], map_.row(cell));
      const int b = map_.index(map_.col(cell), map_.row(cell) + GridCbsMap::kDy[d]);
      n += moves_.count(key(a, t) * 8 + static_cast<std::uint64_t>(step_direction(map_, a, b)));
      n += moves_.count(key(b, t) * 8 + static_cast<std::uint64_t>(step_direction(map_, b, a)));
    }
    return n;
  }

 private:
  std::uint64_t key(int cell, int t) const {
    return static_cast<std::uint64_t>(t) * cells_ + static_cast<std::uint64_t>(cell);
  }

  const GridCbsMap& map_;
  std::uint64_t cells_;
  std::unordered_map<std::uint64_t, int> vertex_;     // (cell, step) -> agents there, before their last step
  std::unordered_set<std::uint64_t> moves_;           // (cell, step, direction) of every move
  std::unordered_map<int, std::vector<int>> parked_;  // goal cell -> last steps of the paths ending there
};

constexpr std::uint32_t kNone = 0xffffffffU;

struct SearchNode {
  int cell;
  int t;
  std::uint32_t parent;
  std::uint32_t slot;  // its state's entry in the state index
  GridCost g;
  int conflicts;  // with the avoidance table, along the path to here
  bool closed;
};

struct OpenEntry {
  double f_value;  // f.value(1) and g.value(1): they decide whenever they differ by more than
  double g_value;  // kClear, the exact counts decide near-ties
  GridCost f;
  GridCost g;
  int conflicts;
  std::uint32_t node;
};

// Doubles of costs below 2^40 steps are off by far less than this, so a larger difference is decisive.
constexpr double kClear = 1e-3;

// Lowest f first; among equal f fewer conflicts with the avoidance table, then the
// deeper state (larger g: fewer states opened on long optimal plateaus), then the
// earlier pushed, so the order is total.
// (A "less" for std::push_heap, whose top is the greatest.)
struct Later {
  bool operator()(const OpenEntry& x, const OpenEntry& y) const {
    if (x.f_value > y.f_value + kClear) return true;
    if (x.f_value < y.f_value - kClear) return false;
    if (const int c = compare(x.f, y.f); c != 0) return c > 0;
    if (x.conflicts != y.conflicts) return x.conflicts > y.conflicts;
    if (x.g_value < y.g_value - kClear) return true;
    if (x.g_value > y.g_value + kClear) return false;
    if (const int c = compare(x.g, y.g); c != 0) return c < 0;
    return x.node > y.node;
  }
};

}  // namespace

// The buffers of one search, kept between calls (their memory is the cost of a
// large search, not the work). The state index maps (cell, merged step) to its
// cheapest node: per cell a chain of the steps seen there (one array read per
// cell, chains as long as the number of distinct steps the cell was reached at).
struct GridPathPlanner::Buffers {
  struct Entry {
    int cell;
    int step;
    std::uint32_t node;
    std::uint32_t next;
  };
  std::vector<std::uint32_t> head;  // per cell: first entry, or kNone
  std::vector<Entry> entries;
  std::vector<SearchNode> nodes;
  std::vector<OpenEntry> open;  // a binary heap under Later

  void reset(int cells) {
    if (head.size() != static_cast<std::size_t>(cells)) head.assign(static_cast<std::size_t>(cells), kNone);
    for (const Entry& e : entries) head[static_cast<std::size_t>(e.cell)] = kNone;
    entries.clear();
    nodes.clear();
    open.clear();
  }
  // Entry of the state, created with node kNone if new.
  std::uint32_t find_or_add(int cell, int step) {
    std::uint32_t& first = head[static_cast<std::size_t>(cell)];
    for (std::uint32_t e = first; e != kNone; e = entries[e].next)
      if (entries[e].step == step) return e;
    entries.push_back({cell, step, kNone, first});
    first = static_cast<std::uint32_t>(entries.size() - 1);
    return first;
  }
};

namespace {

class SpaceTimeAstar {
 public:
  using Buffers = GridPathPlanner::Buffers;
  SpaceTimeAstar(const GridCbsMap& map, int goal, const ConstraintTable& table, const AvoidanceTable& avoid,
                 Buffers& buf, GridAstarStats& stats)
      : map_(map), goal_(goal), table_(table), avoid_(avoid), buf_(buf), stats_(stats) {
    buf_.reset(map.cells());
  }

  GridAstarResult run(int start, const TerminationCondition& stop) {
    GridAstarResult result;
    if (!map_.free(start) || !map_.free(goal_) || table_.vertex_forbidden(start, 0)) return result;
    push(start, 0, kNone, GridCost{}, 0);
    std::uint64_t pops = 0;
    while (!buf_.open.empty()) {
      if ((++pops & 1023U) == 0 && stop.should_stop()) {
        result.status = stop.reason().value_or(Status::Timeout);
        return result;
      }
      std::pop_heap(buf_.open.begin(), buf_.open.end(), Later{});
      const std::uint32_t id = buf_.open.back().node;
      buf_.open.pop_back();
      const SearchNode node = buf_.nodes[id];
      if (buf_.entries[node.slot].node != id) continue;  // superseded by a better push
      buf_.nodes[id].closed = true;
      ++stats_.expanded;
      if (node.cell == goal_ && node.t >= table_.goal_free_from()) return finish(id);
      expand(id, node);
    }
    return result;  // every state reachable under the constraints was expanded
  }

 private:
  GridCost heuristic(int cell) const {
    return octile_cost(map_.col(cell) - map_.col(goal_), map_.row(cell) - map_.row(goal_));
  }

  // Keeps the cheapest node per state; at equal cost the one with fewer conflicts, while still open.
  void push(int cell, int t, std::uint32_t parent, GridCost g, int conflicts) {
    const std::uint32_t slot = buf_.find_or_add(cell, std::min(t, table_.merge_step()));
    if (const std::uint32_t best = buf_.entries[slot].node; best != kNone) {
      const SearchNode& b = buf_.nodes[best];
      const int c = compare(g, b.g);
      if (c > 0 || (c == 0 && (b.closed || conflicts >= b.conflicts))) return;
    }
    const auto id = static_cast<std::uint32_t>(buf_.nodes.size());
    buf_.nodes.push_back({cell, t, parent, slot, g, conflicts, false});
    buf_.entries[slot].node = id;
    const GridCost f = g + heuristic(cell);
    buf_.open.push_back({f.value(1.0), g.value(1.0), f, g, conflicts, id});
    std::push_heap(buf_.open.begin(), buf_.open.end(), Later{});
    ++stats_.generated;
  }

  void expand(std::uint32_t id, const SearchNode& node) {
    const int t1 = node.t + 1;
    auto conflicts = [&](int next) {
      return avoid_.empty() ? node.conflicts : node.conflicts + avoid_.conflicts(node.cell, next, node.t);
    };
    if (!table_.vertex_forbidden(node.cell, t1))
      push(node.cell, t1, id, node.g + GridCost{1, 0}, conflicts(node.cell));  // wait
    for (int d = 0; d < GridCbsMap::kDirections; ++d) {
      if (!map_.can_move(node.cell, d)) continue;
      const int next = map_.neighbour(node.cell, d);
      if (table_.vertex_forbidden(next, t1) || table_.edge_forbidden(node.cell, d, node.t)) continue;
      push(next, t1, id, node.g + (GridCbsMap::diagonal(d) ? GridCost{0, 1} : GridCost{1, 0}),
           conflicts(next));
    }
  }

  GridAstarResult finish(std::uint32_t id) const {
    GridAstarResult result;
    result.status = Status::Solved;
    result.cost = buf_.nodes[id].g;
    for (std::uint32_t k = id; k != kNone; k = buf_.nodes[k].parent)
      result.path.push_back(buf_.nodes[k].cell);
    std::reverse(result.path.begin(), result.path.end());
    return result;
  }

  const GridCbsMap& map_;
  int goal_;
  const ConstraintTable& table_;
  const AvoidanceTable& avoid_;
  Buffers& buf_;
  GridAstarStats& stats_;
};

}  // namespace

GridPathPlanner::GridPathPlanner(const GridCbsMap& map) : map_(&map), buffers_(std::make_unique<Buffers>()) {}
GridPathPlanner::~GridPathPlanner() = default;
GridPathPlanner::GridPathPlanner(GridPathPlanner&&) noexcept = default;
GridPathPlanner& GridPathPlanner::operator=(GridPathPlanner&&) noexcept = default;

GridAstarResult GridPathPlanner::plan(int start, int goal, std::span<const GridConstraint> constraints,
                                      std::span<const GridPath* const> avoid,
                                      const TerminationCondition& stop, GridAstarStats& stats) {
  const GridCbsMap& map = *map_;
  if (start < 0 || start >= map.cells() || goal < 0 || goal >= map.cells())
    throw std::invalid_argument("plan_grid_path: start or goal cell outside the grid");
  const auto t0 = std::chrono::steady_clock::now();
  ++stats.calls;
  const ConstraintTable table(map, goal, constraints);
  const AvoidanceTable others(map, avoid);
  SpaceTimeAstar search(map, goal, table, others, *buffers_, stats);
  GridAstarResult result = search.run(start, stop);
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

GridAstarResult plan_grid_path(const GridCbsMap& map, int start, int goal,
                               std::span<const GridConstraint> constraints, const TerminationCondition& stop,
                               GridAstarStats& stats, std::span<const GridPath* const> avoid) {
  GridPathPlanner planner(map);
  return planner.plan(start, goal, constraints, avoid, stop, stats);
}

}  // namespace cecbs
