#pragma once
// The one constraint-tree search of highlevel/ (internal to cecbs_highlevel).
// CE-CBS (high_level_search.cpp) and grid CBS (grid_cbs_search.cpp) are its
// two domains: a domain plans the root, finds a node's conflict and replans one
// side of a conflict; the search owns the rest: the nodes (constraint_tree.hpp,
// sharing their parents' data), the order of the open list, focal selection,
// the termination checks and the tree's counters in HighLevelStats.
//
// Order of the open list: lowest bound (ConstraintTreeNode::bound(), the sum
// of costs unless the domain trades cost for fewer conflicts), then lowest sum
// of costs (both compared exactly, in the domain's cost type), then fewest
// conflicts (the domain's count), then lowest node id. Ids are given in
// generation order (root 0, then the children of each expansion, side 0 before
// side 1), so the order never depends on threads. Expanded next (ECBS's FOCAL,
// Barer et al. 2014): among the open nodes with cost <= W x the lowest open
// bound (W = Limits::suboptimality), the one with the fewest conflicts, ties
// broken by the open order. At W = 1 that is the open list's first node: plain
// best-first search. A domain that trades cost must keep every node's cost
// within W x its bound, so the first open node is always in FOCAL.
//
// One step of the loop, in this order:
//  1. the termination condition has fired: stop (reporting the lowest-cost open node);
//  2. the focal node has no conflict: it is the solution;
//  3. node_limit nodes have been expanded already: stop with NodeLimit;
//  4. expand it: replan both sides of its conflict (on two threads when the
//     domain allows); a side the domain could not plan (Infeasible) gives no
//     child; any other unsolved side means the stop fired, and the search stops.
// So node_limit bounds the expansions (HighLevelStats::expanded counts nodes
// split into children, not the solution node), and a conflict-free node taken
// after the last allowed expansion is still returned.
//
// A Domain provides:
//   Plan, Constraint (constraint_tree.hpp's requirements), Conflict, and State:
//     what it keeps beside each open node (e.g. its conflict detector);
//   Child: a replanned side, a TreeChild or a type derived from it;
//   std::optional<Conflict> conflict(const Node&, const State&) const;
//   Child replan(const Node& parent, const State&, const Conflict&, int side) const
//     (called for sides 0 and 1 at once from two threads when parallel());
//   void account(const Child&): adds a side's low-level counters (in side order);
//   bool parallel() const;
//   double value(const Cost&) const: a cost as a number, for the focal bound.

#include <chrono>
#include <cstdint>
#include <future>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "cecbs/core/status.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/solve.hpp"

#include "constraint_tree.hpp"

namespace cecbs {

// One side of an expansion as a domain replanned it.
template <class Plan, class Constraint, class State>
struct TreeChild {
  Status status = Status::Infeasible;  // Solved; Infeasible: no child; else the stop's reason
  Constraint constraint;               // the constraint the side added
  std::shared_ptr<const Plan> plan;    // when Solved, the agent's new plan
  std::size_t conflicts = 0;           // when Solved, the child's conflict count
  State state;                         // when Solved, the child's domain data
};

template <class Domain>
class ConstraintTreeSearch {
 public:
  using Node = ConstraintTreeNode<typename Domain::Plan, typename Domain::Constraint>;
  using NodePtr = std::shared_ptr<const Node>;
  using State = typename Domain::State;
  using Child = typename Domain::Child;

  struct Limits {
    double suboptimality = 1.0;  // W >= 1
    std::uint64_t node_limit = 0;
  };

  struct Outcome {
    enum class End { Solved, Stopped, Exhausted };
    End end = End::Exhausted;
    Status status = Status::Failed;  // Solved, or the reason of a stop (NodeLimit included)
    // The solution node; when stopped, the lowest-cost open node (or the node
    // being expanded when the stop fired during its replans).
    NodePtr node;
  };

  // All references must outlive run(). `stats` is added to.
  ConstraintTreeSearch(Domain& domain, const Limits& limits, const TerminationCondition& stop,
                       HighLevelStats& stats)
      : domain_(&domain), limits_(limits), stop_(&stop), stats_(&stats) {}

  // Searches from the root of `plans` (agent k's first plan at k) with
  // `conflicts` and `state` as its domain data.
  Outcome run(std::vector<std::shared_ptr<const typename Domain::Plan>> plans, std::size_t conflicts,
              State state) {
    OpenList open;
    ++stats_->generated;
    open.insert(Open{Node::root(next_id_++, std::move(plans), conflicts), std::move(state)});
    while (!open.empty()) {
      if (stop_->should_stop()) return stopped(stop_->reason().value_or(Status::Timeout), open.begin()->node);
      const auto pick = focal_pick(open);
      const std::optional<typename Domain::Conflict> conflict = domain_->conflict(*pick->node, pick->state);
      if (!conflict) {
        stats_->focal_lower_bound = domain_->value(open.begin()->node->bound());
        return {Outcome::End::Solved, Status::Solved, pick->node};
      }
      if (expanded_ >= limits_.node_limit) return stopped(Status::NodeLimit, open.begin()->node);
      const Open top = *pick;
      open.erase(pick);
      ++expanded_;
      ++stats_->expanded;
      std::optional<Status> stop = expand(top, *conflict, open);
      if (stop) return stopped(*stop, top.node);
    }
    return {Outcome::End::Exhausted, Status::Failed, nullptr};
  }

  std::uint64_t expanded() const { return expanded_; }
  std::uint64_t generated() const { return next_id_; }
  // Wall time spent replanning the sides of expansions (with two threads, for the pair together).
  double replan_wall_s() const { return replan_wall_s_; }

 private:
  struct Open {
    NodePtr node;
    State state;
  };
  struct Before {
    bool operator()(const Open& a, const Open& b) const {
      if (a.node->bound() < b.node->bound()) return true;
      if (b.node->bound() < a.node->bound()) return false;
      if (a.node->cost() < b.node->cost()) return true;
      if (b.node->cost() < a.node->cost()) return false;
      if (a.node->conflicts() != b.node->conflicts()) return a.node->conflicts() < b.node->conflicts();
      return a.node->id() < b.node->id();
    }
  };
  using OpenList = std::set<Open, Before>;

  typename OpenList::const_iterator focal_pick(const OpenList& open) const {
    auto best = open.begin();
    if (limits_.suboptimality == 1.0) return best;  // best-first, exactly in the cost type
    // The open list is sorted by bound, and a node's cost is at least its
    // bound, so FOCAL lies in the prefix with bound <= W x the lowest bound;
    // scanning it in order and keeping the first node with strictly fewer
    // conflicts breaks ties by the open order.
    const double limit = limits_.suboptimality * domain_->value(best->node->bound());
    for (auto it = std::next(best); it != open.end() && domain_->value(it->node->bound()) <= limit; ++it) {
      if (best->node->conflicts() == 0) break;
      if (it->node->conflicts() < best->node->conflicts() && domain_->value(it->node->cost()) <= limit)
        best = it;
    }
    return best;
  }

  // Adds the children of `top` to `open`; the stop's reason when the search must stop.
  std::optional<Status> expand(const Open& top, const typename Domain::Conflict& conflict, OpenList& open) {
    Child side[2];
    const auto t0 = std::chrono::steady_clock::now();
    if (domain_->parallel()) {
      auto second =
          std::async(std::launch::async, [&] { return domain_->replan(*top.node, top.state, conflict, 1); });
      side[0] = domain_->replan(*top.node, top.state, conflict, 0);
      side[1] = second.get();
    } else {
      side[0] = domain_->replan(*top.node, top.state, conflict, 0);
      if (stopping(side[0].status)) {
        replan_wall_s_ += seconds_since(t0);
        domain_->account(side[0]);
        return stop_->reason().value_or(side[0].status);
      }
      side[1] = domain_->replan(*top.node, top.state, conflict, 1);
    }
    replan_wall_s_ += seconds_since(t0);
    domain_->account(side[0]);
    domain_->account(side[1]);
    for (const Child& c : side)
      if (stopping(c.status)) return stop_->reason().value_or(c.status);
    for (Child& c : side) {
      if (c.status == Status::Infeasible) {
        ++stats_->dropped_children;  // the domain's planner found no plan: this branch is given up
        continue;
      }
      ++stats_->generated;
      NodePtr node =
          Node::child(top.node, next_id_++, std::move(c.constraint), std::move(c.plan), c.conflicts);
      open.insert(Open{std::move(node), std::move(c.state)});
    }
    return std::nullopt;
  }

  static bool stopping(Status s) { return s != Status::Solved && s != Status::Infeasible; }
  static double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  Outcome stopped(Status reason, NodePtr node) const {
    return {Outcome::End::Stopped, reason, std::move(node)};
  }

  Domain* domain_;
  Limits limits_;
  const TerminationCondition* stop_;
  HighLevelStats* stats_;
  std::uint64_t next_id_ = 0;  // also the number of nodes generated
  std::uint64_t expanded_ = 0;
  double replan_wall_s_ = 0.0;
};

}  // namespace cecbs
