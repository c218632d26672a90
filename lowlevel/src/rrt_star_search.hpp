#pragma once
// Private to rrt_star*.cpp: RRT* without waits (rrt_star.hpp states it). A
// node's cost is its arc length from the start and its arrival time cost /
// speed. The variant supplies choose-parent (the cheapest valid candidate) and
// rewiring (a neighbour reached more cheaply through the new node is re-parented
// once its subtree stays constraint-free at the earlier times); the loop is
// TreeSearch's.

#include <cstdint>
#include <optional>

#include "rrt_tree_search.hpp"

namespace cecbs::rrt_detail {

struct Node {
  Vec2 p;
  double cost = 0.0;  // arc length from the start; arrival time = cost / speed
  double edge = 0.0;  // length of the edge from the parent
  // Heading of the edge from the parent [rad], kept only for an agent that
  // turns (MotionValidator::turns()); the root has none (the start heading is free).
  double heading = 0.0;
  std::uint32_t parent = kNone;
  std::uint32_t first_child = kNone;
  std::uint32_t next_sibling = kNone;
};

class Search : public TreeSearch<Search, Node> {
 public:
  Search(const MotionValidator& validator, const LowLevelSettings& settings, const RrtOptions& options,
         double gamma, std::size_t eta_max, Rng& rng, const TerminationCondition& stop,
         const Sampler& sampler);

 private:
  friend class TreeSearch<Search, Node>;
  static constexpr bool kWaits = false;

  std::optional<Node> make_root() const;
  double cost_through(std::uint32_t id, double dist) const { return nodes_[id].cost + dist; }
  // Adds x through its cheapest valid parent among its neighbours and
  // `nearest` (always a candidate), then rewires; the new node, if any.
  std::optional<std::uint32_t> insert(const Vec2& x, std::uint32_t nearest);
  // Index into cands_ of the cheapest valid parent of x, if any: the cheapest
  // candidate is found by one scan and is almost always valid; only when it is
  // not are the candidates sorted (by cost through them, then id).
  std::optional<std::size_t> choose_parent(const Vec2& x);
  bool parent_valid(std::size_t cand_index, const Vec2& x);
  std::uint32_t add_node(const Vec2& x, std::size_t parent_cand);
  void rewire(std::uint32_t x, std::uint32_t parent);
  bool subtree_constraint_free(std::uint32_t x, double delta);
  void reparent(std::uint32_t x, std::uint32_t parent, double edge);
  std::optional<GoalPick> best_goal();
  bool obstacle_free(std::size_t cand_index, const Vec2& x);
  bool constraint_free(const Vec2& a, double cost_a, const Vec2& b);
};

}  // namespace cecbs::rrt_detail
