// Grid CBS as a domain of the constraint-tree search: the high level of
// standard CBS (Sharon et al. 2015) over cell paths, best-first on the exact sum
// of costs.

#include <algorithm>
#include <chrono>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "constraint_tree_search.hpp"
#include "grid_cbs_internal.hpp"

namespace cecbs {

namespace {

// One agent's cell path and its exact cost (a constraint tree plan).
struct GridPlan {
  GridPath path;
  GridCost cost;
};

class GridCbsDomain {
 public:
  using Plan = GridPlan;
  using Constraint = GridConstraint;
  using Conflict = GridConflict;
  using Node = ConstraintTreeNode<GridPlan, GridConstraint>;
  struct State {};  // everything a node needs is in its plans
  using Child = TreeChild<GridPlan, GridConstraint, State>;

  GridCbsDomain(const GridCbsProblem& problem, const TerminationCondition& stop, HighLevelStats& stats,
                GridAstarStats& astar)
      : problem_(problem), stop_(stop), stats_(stats), astar_(astar) {
    // One A* (and its buffers) per distinct grid: with inflate, agents of one radius share theirs.
    for (const GridCbsMap* m : problem.maps) {
      std::size_t k = 0;
      while (k < planners_.size() && &planners_[k].map() != m) ++k;
      if (k == planners_.size()) planners_.emplace_back(*m);
      planner_of_.push_back(k);
    }
  }

  GridCbsOutcome run(std::uint64_t node_limit) {
    GridCbsOutcome out;
    std::vector<std::shared_ptr<const GridPlan>> plans;
    if (!plan_root(plans, out)) return out;
    std::size_t conflicts = 0;
    for (std::size_t i = 0; i < plans.size(); ++i)
      for (std::size_t j = i + 1; j < plans.size(); ++j)
        conflicts += static_cast<std::size_t>(count_grid_conflicts(map0(), plans[i]->path, plans[j]->path));
    using Tree = ConstraintTreeSearch<GridCbsDomain>;
    Tree tree(*this, {1.0, node_limit}, stop_, stats_);
    const Tree::Outcome end = tree.run(std::move(plans), conflicts, State{});
    switch (end.end) {
      case Tree::Outcome::End::Solved:
        out.status = Status::Solved;
        out.objective = end.node->cost();
        for (const auto& p : end.node->plans()) out.paths.push_back(p->path);
        return out;
      case Tree::Outcome::End::Stopped:
        return stopped(end.status, tree.expanded(), tree.generated());
      case Tree::Outcome::End::Exhausted:
        break;
    }
    out.status = Status::Infeasible;
    out.message = "grid CBS: every branch of the constraint tree failed, so no conflict-free plan exists";
    return out;
  }

  // The domain interface of ConstraintTreeSearch.
  std::optional<GridConflict> conflict(const Node& node, const State&) const {
    const auto plans = node.plans();
    std::vector<const GridPath*> view;
    for (const auto& p : plans) view.push_back(&p->path);
    return first_grid_conflict(map0(), view);
  }

  Child replan(const Node& parent, const State&, const GridConflict& c, int side) {
    Child r;
    r.constraint.agent = side == 0 ? c.a : c.b;
    if (c.kind == GridConflict::Kind::Vertex) {
      r.constraint.kind = GridConstraint::Kind::Vertex;
      r.constraint.cell = c.a_from;
    } else {
      r.constraint.kind = GridConstraint::Kind::Edge;
      r.constraint.cell = side == 0 ? c.a_from : c.b_from;
      r.constraint.to = side == 0 ? c.a_to : c.b_to;
    }
    r.constraint.t = c.t;
    const int agent = r.constraint.agent;
    // The new constraint, then the branch's on this agent from the node up to the root.
    std::vector<GridConstraint> cons = parent.constraints(agent);
    cons.push_back(r.constraint);
    std::reverse(cons.begin(), cons.end());
    const auto plans = parent.plans();
    GridAstarResult a = plan(agent, cons, plans);
    r.status = a.status;
    if (a.status != Status::Solved) return r;
    const GridPath& old = plans[static_cast<std::size_t>(agent)]->path;
    r.conflicts = parent.conflicts() - conflicts_of(plans, agent, old) + conflicts_of(plans, agent, a.path);
    r.plan = std::make_shared<const GridPlan>(GridPlan{std::move(a.path), a.cost});
    return r;
  }

  void account(const Child&) {}            // plan() counts each A* call as it is made
  bool parallel() const { return false; }  // the A* buffers are one per grid
  double value(const GridCost& cost) const { return cost.value(map0().cell()); }

 private:
  const GridCbsMap& map0() const { return *problem_.maps[0]; }

  std::size_t conflicts_of(const std::vector<std::shared_ptr<const GridPlan>>& plans, int agent,
                           const GridPath& path) const {
    std::size_t n = 0;
    for (std::size_t j = 0; j < plans.size(); ++j)
      if (static_cast<int>(j) != agent)
        n += static_cast<std::size_t>(count_grid_conflicts(map0(), path, plans[j]->path));
    return n;
  }

  // Plans `agent` under `constraints`, avoiding (on ties) the other agents' paths in `others`.
  GridAstarResult plan(int agent, std::span<const GridConstraint> constraints,
                       const std::vector<std::shared_ptr<const GridPlan>>& others) {
    std::vector<const GridPath*> avoid;
    for (std::size_t j = 0; j < others.size(); ++j)
      if (static_cast<int>(j) != agent && others[j]) avoid.push_back(&others[j]->path);
    const auto k = static_cast<std::size_t>(agent);
    const auto t0 = std::chrono::steady_clock::now();
    GridAstarResult r = planners_[planner_of_[k]].plan(problem_.starts[k], problem_.goals[k], constraints,
                                                       avoid, stop_, astar_);
    ++stats_.low_level_calls;
    stats_.low_level_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  // Each agent in turn, avoiding (on ties) the agents planned before it.
  bool plan_root(std::vector<std::shared_ptr<const GridPlan>>& plans, GridCbsOutcome& out) {
    for (std::size_t k = 0; k < problem_.starts.size(); ++k) {
      GridAstarResult r = plan(static_cast<int>(k), {}, plans);
      if (r.status == Status::Infeasible) {
        out.status = Status::Infeasible;
        out.message = "grid CBS: agent " + std::to_string(k) + " has no path from its start to its goal cell";
        return false;
      }
      if (r.status != Status::Solved) {
        out = stopped(r.status, 0, 0);
        return false;
      }
      plans.push_back(std::make_shared<const GridPlan>(GridPlan{std::move(r.path), r.cost}));
    }
    return true;
  }

  static GridCbsOutcome stopped(Status reason, std::uint64_t expanded, std::uint64_t generated) {
    GridCbsOutcome out;
    out.status = reason;
    std::ostringstream msg;
    msg << "grid CBS stopped (" << to_string(reason) << ") after " << expanded << " expansions, " << generated
        << " nodes generated";
    out.message = msg.str();
    return out;
  }

  const GridCbsProblem& problem_;
  const TerminationCondition& stop_;
  HighLevelStats& stats_;
  GridAstarStats& astar_;
  std::vector<GridPathPlanner> planners_;
  std::vector<std::size_t> planner_of_;  // per agent, its planner
};

}  // namespace

GridCbsOutcome grid_cbs_search(const GridCbsProblem& problem, std::uint64_t node_limit,
                               const TerminationCondition& stop, HighLevelStats& stats,
                               GridAstarStats& astar) {
  const std::size_t n = problem.maps.size();
  if (n == 0 || problem.starts.size() != n || problem.goals.size() != n)
    throw std::invalid_argument("grid_cbs_search: maps, starts and goals must be non-empty and of one size");
  for (const GridCbsMap* m : problem.maps)
    if (!m || m->cols() != problem.maps[0]->cols() || m->rows() != problem.maps[0]->rows())
      throw std::invalid_argument("grid_cbs_search: every agent's grid must have the same size");
  GridCbsDomain domain(problem, stop, stats, astar);
  return domain.run(node_limit);
}

}  // namespace cecbs
