// solve_grid_cbs: scenario -> grids -> start and goal cells -> CBS -> timed
// polylines (the conversions are specified in grid_cbs.hpp).

#include "grid_cbs_internal.hpp"

#include <algorithm>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "cecbs/collision/disk_obstacle.hpp"
#include "constraint_tree.hpp"
#include "solver.hpp"

namespace cecbs {

namespace {

// The grids of one solve: the bodies-ignored grid, and with `inflate` one grid
// per distinct radius; per_agent[k] is agent k's.
struct Grids {
  std::unique_ptr<GridCbsMap> base;
  std::vector<std::pair<double, std::unique_ptr<GridCbsMap>>> inflated;
  std::vector<const GridCbsMap*> per_agent;
};

Grids build_grids(const Scenario& scenario, const GridCbsSettings& settings) {
  Grids g;
  g.base = std::make_unique<GridCbsMap>(GridCbsMap::build(scenario.map, settings.cell, 0.0));
  for (const Agent& a : scenario.agents) {
    if (!settings.inflate) {
      g.per_agent.push_back(g.base.get());
      continue;
    }
    const double r = a.radius();
    auto it = std::find_if(g.inflated.begin(), g.inflated.end(), [r](const auto& e) { return e.first == r; });
    if (it == g.inflated.end()) {
      g.inflated.emplace_back(
          r, std::make_unique<GridCbsMap>(GridCbsMap::build(scenario.map, settings.cell, r)));
      it = std::prev(g.inflated.end());
    }
    g.per_agent.push_back(it->second.get());
  }
  return g;
}

std::string point_text(const Vec2& p) {
  std::ostringstream s;
  s << '[' << p.x() << ", " << p.y() << ']';
  return s.str();
}

std::string cell_text(const GridCbsMap& map, int idx) {
  std::ostringstream s;  // a stream, not operator+ chains: GCC 12 -O3 warns falsely (-Wrestrict) on those
  s << '(' << map.col(idx) << ", " << map.row(idx) << ')';
  return s.str();
}

// Maps one endpoint to its cell; "" when usable, else why not.
std::string endpoint_cell(const Scenario& scenario, const Grids& grids, std::size_t k, bool goal, int& cell) {
  const Agent& a = scenario.agents[k];
  const GridCbsMap& map = *grids.per_agent[k];
  const Vec2& p = goal ? a.goal : a.start;
  const std::string head = "agent '" + a.name + "': " + (goal ? "goal " : "start ") + point_text(p);
  std::ostringstream msg;
  const std::optional<int> c = map.cell_of(p);
  if (!c) {
    msg << head << " lies outside the grid (" << map.cols() << " x " << map.rows() << " cells of side "
        << map.cell() << " from " << point_text(scenario.map.bounds.min) << ")";
    return msg.str();
  }
  cell = *c;
  if (!grids.base->free(cell))
    return head + " lies in grid cell " + cell_text(map, cell) + ", which an obstacle reaches into";
  const double r = map.clearance();
  if (!map.free(cell)) {
    msg << head << " lies in grid cell " << cell_text(map, cell) << ", blocked for its body (inflate, r=" << r
        << "): the centre is within r of an obstacle or closer than r to the bounds";
    return msg.str();
  }
  for (std::size_t o = 0; o < scenario.map.obstacles.size(); ++o) {
    if (r > 0.0 && capsule_touches_obstacle(p, map.centre(cell), r, scenario.map.obstacles[o])) {
      msg << head << ": with inflate, the line to the centre " << point_text(map.centre(cell))
          << " of its cell " << cell_text(map, cell) << " comes within r=" << r << " of obstacle " << o;
      return msg.str();
    }
  }
  return "";
}

// Fills the problem's cells; "" when every agent can be planned, else the first reason why not.
std::string map_agents(const Scenario& scenario, const Grids& grids, GridCbsProblem& problem) {
  const std::size_t n = scenario.agents.size();
  problem.maps = grids.per_agent;
  problem.starts.assign(n, 0);
  problem.goals.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    std::string why = endpoint_cell(scenario, grids, k, false, problem.starts[k]);
    if (why.empty()) why = endpoint_cell(scenario, grids, k, true, problem.goals[k]);
    if (!why.empty()) return why;
  }
  // Two agents in one cell at step 0 (or parked in one cell for ever) is a conflict no constraint can
  // resolve.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (const bool goal : {false, true}) {
        const int ci = goal ? problem.goals[i] : problem.starts[i];
        if (ci != (goal ? problem.goals[j] : problem.starts[j])) continue;
        return "agents '" + scenario.agents[i].name + "' and '" + scenario.agents[j].name + "' " +
               (goal ? "have their goals" : "start") + " in the same grid cell " +
               cell_text(*grids.base, ci) + "; use a smaller cell";
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (grid_reachable(*problem.maps[k], problem.starts[k], problem.goals[k])) continue;
    std::ostringstream msg;
    msg << "agent '" << scenario.agents[k].name << "': its goal cell "
        << cell_text(*problem.maps[k], problem.goals[k]) << " cannot be reached from its start cell "
        << cell_text(*problem.maps[k], problem.starts[k]) << " on the 8-connected grid of cell "
        << problem.maps[k]->cell() << (problem.maps[k]->clearance() > 0.0 ? " (inflated)" : "");
    return msg.str();
  }
  return "";
}

// Exact start, the cell centres, exact goal at the agent's speed; a wait is a pause of cell / speed.
Trajectory to_trajectory(const GridCbsMap& map, const GridPath& path, const Agent& agent) {
  std::vector<TimedPoint> points{{agent.start, 0.0}};
  double t = 0.0;
  auto go = [&](const Vec2& p) {
    const Vec2 last = points.back().p;
    if (p == last) return;
    t += (p - last).norm() / agent.speed;
    points.push_back({p, t});
  };
  go(map.centre(path.front()));
  for (std::size_t k = 1; k < path.size(); ++k) {
    if (path[k] == path[k - 1]) {
      t += map.cell() / agent.speed;
      points.push_back({points.back().p, t});
    } else {
      go(map.centre(path[k]));
    }
  }
  go(agent.goal);
  return Trajectory(std::move(points));
}

class GridCbsSolver final : public PlanningSolver {
 public:
  explicit GridCbsSolver(const GridCbsSettings& grid) : grid_(grid) {}

  void check(const Scenario& scenario, const SolverSettings& settings) const override {
    for (const Agent& a : scenario.agents)
      if (!a.body.is_disk())
        throw std::invalid_argument("grid CBS plans disks only: agent '" + a.name + "' has a " +
                                    a.body.describe() + " body; use --algorithm cecbs or pp");
    if (settings.high.at_goal == AtGoal::Vanish)
      throw std::invalid_argument("grid-cbs plans park at their goals; --at-goal vanish is not supported");
    if (settings.lns.anytime)
      throw std::invalid_argument(
          "--anytime (planner.anytime) applies only to --algorithm auto, cecbs and pp");
  }
  bool continuous() const override { return false; }

  FirstPlan first_plan(const SolveContext& ctx) override {
    const Scenario& scenario = ctx.scenario;
    FirstPlan first;
    grids_ = build_grids(scenario, grid_);
    GridCbsProblem problem;
    first.message = map_agents(scenario, grids_, problem);
    if (!first.message.empty()) {
      first.status = Status::Infeasible;
      return first;
    }
    GridCbsOutcome out = grid_cbs_search(problem, ctx.settings.high.node_limit, ctx.stop, ctx.stats, astar_);
    first.status = out.status;
    first.message = std::move(out.message);
    objective_ = out.objective;
    for (std::size_t k = 0; k < out.paths.size(); ++k) {
      auto plan = std::make_shared<PlannedPath>();
      plan->trajectory = std::make_shared<const Trajectory>(
          to_trajectory(*problem.maps[k], out.paths[k], scenario.agents[k]));
      plan->cost = plan->trajectory->length();
      first.plans.push_back(std::move(plan));
    }
    first.low_level_wall_s = ctx.stats.low_level_time_s;
    return first;
  }

  Counters counters(const HighLevelStats& st, const SolveOutcome&) const override {
    auto count = [](std::uint64_t v) { return static_cast<double>(v); };
    Counters out{{"high_level_expanded", count(st.expanded)},
                 {"high_level_generated", count(st.generated)},
                 {"low_level_calls", count(st.low_level_calls)},
                 {"low_level_expanded", count(astar_.expanded)}};
    if (!grids_.base) return out;
    const GridCbsMap& base = *grids_.base;
    out.insert(out.end(), {{"grid_cols", static_cast<double>(base.cols())},
                           {"grid_rows", static_cast<double>(base.rows())},
                           {"grid_cells", static_cast<double>(base.cells())},
                           {"grid_blocked_cells", static_cast<double>(base.blocked_cells())}});
    return out;
  }

  Counters outcome_counters(const HighLevelStats&, const SolveOutcome& outcome) const override {
    if (!outcome.cost) return {};
    return {{"grid_cbs_objective", objective_.value(grid_.cell)}};
  }

 private:
  GridCbsSettings grid_;
  Grids grids_;
  GridAstarStats astar_;
  GridCost objective_;
};

}  // namespace

std::unique_ptr<Solver> make_grid_cbs_solver(const SolverSettings& settings) {
  return std::make_unique<GridCbsSolver>(settings.grid);
}

SolveResult solve_grid_cbs(const Scenario& scenario, const SolverSettings& settings,
                           const TerminationCondition& stop) {
  return solve_as("grid-cbs", scenario, settings, stop);
}

}  // namespace cecbs
