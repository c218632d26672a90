#include "cecbs/highlevel/constraint_tree.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cecbs {

std::shared_ptr<const CtNode> CtNode::root(std::uint64_t id,
                                           std::vector<std::shared_ptr<const PlannedPath>> plans,
                                           std::size_t conflicts) {
  std::shared_ptr<CtNode> node(new CtNode());
  node->id_ = id;
  node->agent_count_ = plans.size();
  for (std::size_t k = 0; k < plans.size(); ++k) {
    if (!plans[k] || !plans[k]->trajectory)
      throw std::invalid_argument("CtNode::root: agent " + std::to_string(k) + " has no plan");
    node->cost_ += plans[k]->cost;
  }
  node->plans_ = std::move(plans);
  node->conflicts_ = conflicts;
  return node;
}

std::shared_ptr<const CtNode> CtNode::child(std::shared_ptr<const CtNode> parent, std::uint64_t id,
                                            Constraint constraint, std::shared_ptr<const PlannedPath> plan,
                                            std::size_t conflicts) {
  if (!parent) throw std::invalid_argument("CtNode::child: null parent");
  if (!plan || !plan->trajectory) throw std::invalid_argument("CtNode::child: null plan");
  parent->check_agent(constraint.agent);
  std::shared_ptr<CtNode> node(new CtNode());
  node->id_ = id;
  node->agent_count_ = parent->agent_count_;
  node->changed_agent_ = constraint.agent;
  // Sum of costs with one term swapped.
  node->cost_ = parent->cost_ - parent->plan(constraint.agent)->cost + plan->cost;
  node->depth_ = parent->depth_ + 1;
  node->parent_ = std::move(parent);
  node->constraint_ = std::move(constraint);
  node->plan_ = std::move(plan);
  node->conflicts_ = conflicts;
  return node;
}

CtNode::~CtNode() {
  // Unlink ancestors this node owned alone one by one instead of recursively.
  std::shared_ptr<const CtNode> up = std::move(parent_);
  while (up && up.use_count() == 1) {
    // The node is ours alone, so detaching its parent pointer races with nobody;
    // it was created non-const (CtNode::child), so the cast is well defined.
    std::shared_ptr<const CtNode> next = std::move(const_cast<CtNode&>(*up).parent_);
    up = std::move(next);
  }
}

void CtNode::check_agent(int k) const {
  if (k < 0 || static_cast<std::size_t>(k) >= agent_count_)
    throw std::out_of_range("CtNode: agent " + std::to_string(k) + " out of range [0, " +
                            std::to_string(agent_count_) + ")");
}

const std::shared_ptr<const PlannedPath>& CtNode::plan(int k) const {
  check_agent(k);
  const CtNode* n = this;
  while (n->parent_ && n->changed_agent_ != k) n = n->parent_.get();
  return n->parent_ ? n->plan_ : n->plans_[static_cast<std::size_t>(k)];
}

std::vector<Constraint> CtNode::constraints(int k) const {
  check_agent(k);
  std::vector<Constraint> out;
  for (const CtNode* n = this; n->parent_; n = n->parent_.get())
    if (n->changed_agent_ == k) out.push_back(*n->constraint_);
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace cecbs
