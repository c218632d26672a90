#pragma once
// The nodes of a CBS constraint tree, stored persistently: a node keeps a
// pointer to its parent, the one agent it changed, the one constraint it added
// and that agent's new plan. Everything it did not change is its ancestors'
// (shared, never copied), so memory grows with the number of replans, not with
// nodes x agents. The root holds every agent's first plan.
//
// A node's view of agent k: its plan is the one of the nearest ancestor (self
// included) that changed k, or the root's; its constraints are those added by
// all ancestors that changed k, in the order they were added (root to node).
// Nodes are immutable once made and may be read from several threads.
//
// One template for every CBS of highlevel/: CE-CBS's nodes are CtNode (plans
// from the continuous low level, space-time constraints), grid CBS's hold cell
// paths and grid constraints. A Plan has a member `cost` (its agent's term of
// the sum of costs: a type with + and -) and may have a member function
// bound() (its term of the node's bound, see bound() below; else its cost); a
// Constraint has a member `agent`.

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cecbs/core/solution.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs {

template <class Plan, class Constraint>
class ConstraintTreeNode {
  static auto bound_of(const Plan& p) {
    if constexpr (requires { p.bound(); })
      return p.bound();
    else
      return p.cost;
  }

 public:
  using Cost = decltype(Plan::cost);
  using Ptr = std::shared_ptr<const ConstraintTreeNode>;

  // The root: plans[k] is agent k's plan (none null). Throws std::invalid_argument on a null plan.
  static Ptr root(std::uint64_t id, std::vector<std::shared_ptr<const Plan>> plans, std::size_t conflicts) {
    std::shared_ptr<ConstraintTreeNode> node(new ConstraintTreeNode());
    node->id_ = id;
    node->agent_count_ = plans.size();
    for (std::size_t k = 0; k < plans.size(); ++k) {
      if (!plans[k])
        throw std::invalid_argument("constraint tree node: the root's agent " + std::to_string(k) +
                                    " has no plan");
      node->cost_ = node->cost_ + plans[k]->cost;
      node->bound_ = node->bound_ + bound_of(*plans[k]);
    }
    node->plans_ = std::move(plans);
    node->conflicts_ = conflicts;
    return node;
  }
  // A child of `parent` that adds `constraint` to agent constraint.agent and
  // replaces that agent's plan. Its cost is the parent's with the agent's cost
  // swapped. Throws std::invalid_argument on a null parent or plan, or an agent
  // index out of range.
  static Ptr child(Ptr parent, std::uint64_t id, Constraint constraint, std::shared_ptr<const Plan> plan,
                   std::size_t conflicts) {
    if (!parent) throw std::invalid_argument("constraint tree node: a child needs a parent");
    if (!plan) throw std::invalid_argument("constraint tree node: a child needs a plan");
    parent->check_agent(constraint.agent);
    std::shared_ptr<ConstraintTreeNode> node(new ConstraintTreeNode());
    node->id_ = id;
    node->agent_count_ = parent->agent_count_;
    node->changed_agent_ = constraint.agent;
    const Plan& old = *parent->plan(constraint.agent);
    node->cost_ = parent->cost_ - old.cost + plan->cost;
    node->bound_ = parent->bound_ - bound_of(old) + bound_of(*plan);
    node->depth_ = parent->depth_ + 1;
    node->parent_ = std::move(parent);
    node->constraint_ = std::move(constraint);
    node->plan_ = std::move(plan);
    node->conflicts_ = conflicts;
    return node;
  }

  // Releases long parent chains iteratively, so a deep tree never exhausts the stack.
  ~ConstraintTreeNode() {
    // Unlink ancestors this node owned alone one by one instead of recursively.
    Ptr up = std::move(parent_);
    while (up && up.use_count() == 1) {
      // The node is ours alone, so detaching its parent pointer races with nobody;
      // it was created non-const (child()), so the cast is well defined.
      Ptr next = std::move(const_cast<ConstraintTreeNode&>(*up).parent_);
      up = std::move(next);
    }
  }
  ConstraintTreeNode(const ConstraintTreeNode&) = delete;
  ConstraintTreeNode& operator=(const ConstraintTreeNode&) = delete;

  std::uint64_t id() const { return id_; }
  const Ptr& parent() const { return parent_; }
  std::size_t agent_count() const { return agent_count_; }
  // The agent this node changed (-1 for the root).
  int changed_agent() const { return changed_agent_; }
  // The constraint this node added (nullopt for the root).
  const std::optional<Constraint>& added_constraint() const { return constraint_; }
  const Cost& cost() const { return cost_; }  // sum of the agents' Plan::cost
  // Sum of the agents' Plan::bound(): the cost the node's constraints would
  // have given without a preference the domain traded cost for (CE-CBS's
  // conflict avoidance); equal to cost() without one. Focal search bounds
  // costs by it.
  const Cost& bound() const { return bound_; }
  std::size_t conflicts() const { return conflicts_; }  // the conflict count its search gave it
  std::size_t depth() const { return depth_; }

  // Agent k's plan and constraints in this node (see the header comment).
  // Throw std::out_of_range for k outside [0, agent_count).
  const std::shared_ptr<const Plan>& plan(int k) const {
    check_agent(k);
    const ConstraintTreeNode* n = this;
    while (n->parent_ && n->changed_agent_ != k) n = n->parent_.get();
    return n->parent_ ? n->plan_ : n->plans_[static_cast<std::size_t>(k)];
  }
  std::vector<Constraint> constraints(int k) const {
    check_agent(k);
    std::vector<Constraint> out;
    for (const ConstraintTreeNode* n = this; n->parent_; n = n->parent_.get())
      if (n->changed_agent_ == k) out.push_back(*n->constraint_);
    std::reverse(out.begin(), out.end());
    return out;
  }
  // Every agent's plan (index k: plan(k)), in one walk to the root.
  std::vector<std::shared_ptr<const Plan>> plans() const {
    std::vector<std::shared_ptr<const Plan>> out(agent_count_);
    const ConstraintTreeNode* n = this;
    for (; n->parent_; n = n->parent_.get()) {
      auto& slot = out[static_cast<std::size_t>(n->changed_agent_)];
      if (!slot) slot = n->plan_;
    }
    for (std::size_t k = 0; k < agent_count_; ++k)
      if (!out[k]) out[k] = n->plans_[k];
    return out;
  }

 private:
  ConstraintTreeNode() = default;
  void check_agent(int k) const {
    if (k < 0 || static_cast<std::size_t>(k) >= agent_count_)
      throw std::out_of_range("constraint tree node: agent " + std::to_string(k) + " out of range [0, " +
                              std::to_string(agent_count_) + ")");
  }

  std::uint64_t id_ = 0;
  Ptr parent_;
  std::size_t agent_count_ = 0;
  int changed_agent_ = -1;
  std::optional<Constraint> constraint_;
  std::shared_ptr<const Plan> plan_;                // the changed agent's plan
  std::vector<std::shared_ptr<const Plan>> plans_;  // root only: every agent's
  Cost cost_{};
  Cost bound_{};
  std::size_t conflicts_ = 0;
  std::size_t depth_ = 0;
};

// One agent's plan as CE-CBS's low level returned it (immutable, shared by all
// the nodes that keep it).
struct PlannedPath {
  std::shared_ptr<const Trajectory> trajectory;  // dense, timed from t = 0, never null
  std::vector<Vec2> raw_path;
  std::optional<SplineData> spline;
  // The agent's term of the objective: trajectory->length(), or with waits
  // allowed trajectory->end_time() (its arrival).
  double cost = 0.0;
  // When this plan was preferred for avoiding conflicts with the other agents
  // (HighLevelSettings::conflict_avoidance), the cost of the plan the low level
  // found under the same constraints without that preference.
  std::optional<double> unpreferred_cost;
  std::vector<std::pair<Vec2, Vec2>> tree_edges;  // RRT* tree (only when kept)

  double bound() const { return unpreferred_cost.value_or(cost); }
};

// A node of the CE-CBS constraint tree.
using CtNode = ConstraintTreeNode<PlannedPath, Constraint>;

}  // namespace cecbs
