#pragma once
// The nodes of the CE-CBS constraint tree, stored persistently: a node keeps a
// pointer to its parent, the one agent it changed, the one constraint it added
// and that agent's new plan. Everything it did not change is its ancestors'
// (shared, never copied), so memory grows with the number of replans, not with
// nodes x agents. The root holds every agent's first plan.
//
// A node's view of agent k: its plan is the one of the nearest ancestor (self
// included) that changed k, or the root's; its constraints are those added by
// all ancestors that changed k, in the order they were added (root to node).
// Nodes are immutable once made and may be read from several threads.

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cecbs/core/solution.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs {

// One agent's plan as the low level returned it (immutable, shared by all the
// nodes that keep it).
struct PlannedPath {
  std::shared_ptr<const Trajectory> trajectory;  // dense, timed from t = 0, never null
  std::vector<Vec2> raw_path;
  std::optional<SplineData> spline;
  // The agent's term of the objective: trajectory->length(), or with waits
  // allowed trajectory->end_time() (its arrival).
  double cost = 0.0;
  std::vector<std::pair<Vec2, Vec2>> tree_edges;  // RRT* tree (only when kept)
};

class CtNode {
 public:
  // The root: plans[k] is agent k's plan (none null). Throws std::invalid_argument on a null plan.
  static std::shared_ptr<const CtNode> root(std::uint64_t id,
                                            std::vector<std::shared_ptr<const PlannedPath>> plans,
                                            std::size_t conflicts);
  // A child of `parent` that adds `constraint` to agent constraint.agent and
  // replaces that agent's plan. Its cost is the parent's with the agent's cost
  // swapped. Throws std::invalid_argument on a null parent or plan, or an agent
  // index out of range.
  static std::shared_ptr<const CtNode> child(std::shared_ptr<const CtNode> parent, std::uint64_t id,
                                             Constraint constraint, std::shared_ptr<const PlannedPath> plan,
                                             std::size_t conflicts);

  // Releases long parent chains iteratively, so a deep tree never exhausts the stack.
  ~CtNode();
  CtNode(const CtNode&) = delete;
  CtNode& operator=(const CtNode&) = delete;

  std::uint64_t id() const { return id_; }
  const std::shared_ptr<const CtNode>& parent() const { return parent_; }
  std::size_t agent_count() const { return agent_count_; }
  // The agent this node changed (-1 for the root).
  int changed_agent() const { return changed_agent_; }
  // The constraint this node added (nullopt for the root).
  const std::optional<Constraint>& added_constraint() const { return constraint_; }
  double cost() const { return cost_; }                 // sum of costs: sum of the agents' PlannedPath::cost
  std::size_t conflicts() const { return conflicts_; }  // conflicting pairs of this node's plans
  std::size_t depth() const { return depth_; }

  // Agent k's plan and constraints in this node (see the header comment).
  // Throw std::out_of_range for k outside [0, agent_count).
  const std::shared_ptr<const PlannedPath>& plan(int k) const;
  std::vector<Constraint> constraints(int k) const;

 private:
  CtNode() = default;
  void check_agent(int k) const;

  std::uint64_t id_ = 0;
  std::shared_ptr<const CtNode> parent_;
  std::size_t agent_count_ = 0;
  int changed_agent_ = -1;
  std::optional<Constraint> constraint_;
  std::shared_ptr<const PlannedPath> plan_;                // the changed agent's plan
  std::vector<std::shared_ptr<const PlannedPath>> plans_;  // root only: every agent's
  double cost_ = 0.0;
  std::size_t conflicts_ = 0;
  std::size_t depth_ = 0;
};

}  // namespace cecbs
