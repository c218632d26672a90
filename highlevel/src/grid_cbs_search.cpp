// The constraint tree of grid CBS: the high level of standard CBS (Sharon et al. 2015)
// over GridPath plans, best-first on the exact sum of costs.

#include <chrono>
#include <memory>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>

#include "grid_cbs_internal.hpp"

namespace cecbs {

namespace {

struct TreeNode {
  std::int64_t parent = -1;  // index in the tree, -1 for the root
  int agent = -1;            // the agent constrained by `constraint` (-1 at the root)
  GridConstraint constraint;
  // Per agent plan and cost; released once the node is expanded (only open nodes need them).
  std::vector<std::shared_ptr<const GridPath>> paths;
  std::vector<GridCost> costs;
  GridCost cost;
  int conflicts = 0;
};

struct OpenItem {
  GridCost cost;
  int conflicts;
  std::uint64_t id;
};

// Lowest sum of costs, then fewer conflicts, then the earlier generated.
struct Worse {
  bool operator()(const OpenItem& x, const OpenItem& y) const {
    if (const int c = compare(x.cost, y.cost); c != 0) return c > 0;
    if (x.conflicts != y.conflicts) return x.conflicts > y.conflicts;
    return x.id > y.id;
  }
};

class GridCbsTree {
 public:
  GridCbsTree(const GridCbsProblem& problem, const TerminationCondition& stop, HighLevelStats& stats,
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
    if (!plan_root(out)) return out;
    while (!open_.empty()) {
      if (stop_.should_stop()) return stopped(stop_.reason().value_or(Status::Timeout));
      const std::uint64_t id = open_.top().id;
      open_.pop();
      const auto conflict = first_conflict(nodes_[id]);
      if (!conflict) return solved(id);
      if (expanded_ >= node_limit) return stopped(Status::NodeLimit);
      ++expanded_;
      ++stats_.expanded;
      if (!branch(id, *conflict, out)) return out;
      nodes_[id].paths.clear();  // a closed node's plans are never read again
      nodes_[id].costs.clear();
    }
    out.status = Status::Infeasible;
    out.message = "grid CBS: every branch of the constraint tree failed, so no conflict-free plan exists";
    return out;
  }

 private:
  std::vector<const GridPath*> path_view(const TreeNode& node) const {
    std::vector<const GridPath*> view;
    for (const auto& p : node.paths) view.push_back(p.get());
    return view;
  }

  std::optional<GridConflict> first_conflict(const TreeNode& node) const {
    const std::vector<const GridPath*> view = path_view(node);
    return first_grid_conflict(*problem_.maps[0], view);
  }

  int conflicts_of(const TreeNode& node, int agent, const GridPath& path) const {
    int n = 0;
    for (std::size_t j = 0; j < node.paths.size(); ++j)
      if (static_cast<int>(j) != agent) n += count_grid_conflicts(*problem_.maps[0], path, *node.paths[j]);
    return n;
  }

  // Plans `agent` under `constraints`, avoiding (on ties) the other agents' paths in `others`.
  GridAstarResult plan(int agent, std::span<const GridConstraint> constraints,
                       const std::vector<std::shared_ptr<const GridPath>>& others) {
    std::vector<const GridPath*> avoid;
    for (std::size_t j = 0; j < others.size(); ++j)
      if (static_cast<int>(j) != agent && others[j]) avoid.push_back(others[j].get());
    const auto k = static_cast<std::size_t>(agent);
    const auto t0 = std::chrono::steady_clock::now();
    GridAstarResult r = planners_[planner_of_[k]].plan(problem_.starts[k], problem_.goals[k], constraints,
                                                       avoid, stop_, astar_);
    ++stats_.low_level_calls;
    stats_.low_level_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  bool plan_root(GridCbsOutcome& out) {
    TreeNode root;
    for (std::size_t k = 0; k < problem_.starts.size(); ++k) {
      GridAstarResult r = plan(static_cast<int>(k), {}, root.paths);  // avoiding the agents planned so far
      if (r.status == Status::Infeasible) {
        out.status = Status::Infeasible;
        out.message = "grid CBS: agent " + std::to_string(k) + " has no path from its start to its goal cell";
        return false;
      }
      if (r.status != Status::Solved) {
        out = stopped(r.status);
        return false;
      }
      root.cost = root.cost + r.cost;
      root.costs.push_back(r.cost);
      root.paths.push_back(std::make_shared<const GridPath>(std::move(r.path)));
    }
    for (std::size_t i = 0; i < root.paths.size(); ++i)
      for (std::size_t j = i + 1; j < root.paths.size(); ++j)
        root.conflicts += count_grid_conflicts(*problem_.maps[0], *root.paths[i], *root.paths[j]);
    push(std::move(root));
    return true;
  }

  // The constraints on `agent` along the branch from the root to node `id`, plus `extra`.
  std::vector<GridConstraint> constraints_of(std::uint64_t id, int agent, const GridConstraint& extra) const {
    std::vector<GridConstraint> out{extra};
    for (std::int64_t n = static_cast<std::int64_t>(id); n >= 0;
         n = nodes_[static_cast<std::size_t>(n)].parent) {
      const TreeNode& node = nodes_[static_cast<std::size_t>(n)];
      if (node.agent == agent) out.push_back(node.constraint);
    }
    return out;
  }

  // Both children of node `id`: false (with `out` set) when the search must stop.
  bool branch(std::uint64_t id, const GridConflict& c, GridCbsOutcome& out) {
    for (int side = 0; side < 2; ++side) {
      const int agent = side == 0 ? c.a : c.b;
      GridConstraint con;
      if (c.kind == GridConflict::Kind::Vertex) {
        con = {GridConstraint::Kind::Vertex, c.a_from, -1, c.t};
      } else {
        con = {GridConstraint::Kind::Edge, side == 0 ? c.a_from : c.b_from, side == 0 ? c.a_to : c.b_to, c.t};
      }
      const std::vector<GridConstraint> cons = constraints_of(id, agent, con);
      GridAstarResult r = plan(agent, cons, nodes_[id].paths);
      if (r.status == Status::Infeasible) continue;  // this side has no plan: the child is not generated
      if (r.status != Status::Solved) {
        out = stopped(r.status);
        return false;
      }
      const TreeNode& parent = nodes_[id];
      const auto k = static_cast<std::size_t>(agent);
      TreeNode child;
      child.parent = static_cast<std::int64_t>(id);
      child.agent = agent;
      child.constraint = con;
      child.paths = parent.paths;
      child.costs = parent.costs;
      child.cost = parent.cost - parent.costs[k] + r.cost;
      child.conflicts = parent.conflicts - conflicts_of(parent, agent, *parent.paths[k]) +
                        conflicts_of(parent, agent, r.path);
      child.costs[k] = r.cost;
      child.paths[k] = std::make_shared<const GridPath>(std::move(r.path));
      push(std::move(child));
    }
    return true;
  }

  void push(TreeNode node) {
    const std::uint64_t id = nodes_.size();
    open_.push({node.cost, node.conflicts, id});
    nodes_.push_back(std::move(node));
    ++stats_.generated;
  }

  GridCbsOutcome solved(std::uint64_t id) const {
    GridCbsOutcome out;
    out.status = Status::Solved;
    out.objective = nodes_[id].cost;
    for (const auto& p : nodes_[id].paths) out.paths.push_back(*p);
    return out;
  }

  GridCbsOutcome stopped(Status reason) const {
    GridCbsOutcome out;
    out.status = reason;
    std::ostringstream msg;
    msg << "grid CBS stopped (" << to_string(reason) << ") after " << expanded_ << " expansions, "
        << nodes_.size() << " nodes generated";
    out.message = msg.str();
    return out;
  }

  const GridCbsProblem& problem_;
  const TerminationCondition& stop_;
  HighLevelStats& stats_;
  GridAstarStats& astar_;
  std::vector<GridPathPlanner> planners_;
  std::vector<std::size_t> planner_of_;  // per agent, its planner
  std::vector<TreeNode> nodes_;
  std::uint64_t expanded_ = 0;
  std::priority_queue<OpenItem, std::vector<OpenItem>, Worse> open_;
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
  GridCbsTree tree(problem, stop, stats, astar);
  return tree.run(node_limit);
}

}  // namespace cecbs
