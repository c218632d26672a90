#pragma once
// One entry for every algorithm: solve(scenario, settings, stop) runs the
// algorithm settings.algorithm names (auto, the default: CE-CBS then
// prioritized planning, auto_solver.hpp; cecbs: CE-CBS, cecbs_solver.hpp; pp:
// prioritized planning, pp_solver.hpp; grid-cbs: the grid CBS baseline,
// grid_cbs.hpp) inside one driver that does for each what they share: it
// checks the input, runs the time limit from the start, plans the continuous
// algorithms in the scenario's own units (PlanningFrame) after a reachability
// proof, polishes and improves their first plan (settings.lns), records the
// settings in force and the counters, and logs one line.
//
// Outcomes (Solution::status): Solved; Infeasible when a goal is certainly
// unreachable (a proof: continuous algorithms check the static map before any
// planning, grid CBS its grid); Failed when the algorithm gave up within its own
// budgets (not a proof); Timeout, NodeLimit and Cancelled when the termination
// condition or the node limit ended it first. Solution::agents holds the plans
// only when solved; message says why not.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/highlevel/solver_settings.hpp"

namespace cecbs {

struct HighLevelStats {
  // Nodes expanded: split into children (cecbs, grid-cbs), or priority orders
  // tried (pp). The solution node is not counted (it is taken from the open list
  // but not split), so the paper's "CE-CBS iterations" are expanded + 1 on a
  // solved run; node_limit bounds this count.
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;  // nodes generated (root included)
  std::uint64_t low_level_calls = 0;
  std::uint64_t rrt_nodes = 0;  // RRT* nodes sampled in total
  std::uint64_t replans = 0;    // low-level replans (smaller eta) in total
  std::uint64_t smoothing_tries = 0;
  std::uint64_t dropped_children = 0;  // children whose replanning failed
  std::uint64_t raw_fallbacks = 0;     // low-level calls solved with an unsmoothed raw path
  std::uint64_t budget_growths = 0;    // RRT* budgets doubled because no path was found
  std::uint64_t guide_plans = 0;       // low-level calls solved by the agent's guide, without sampling
  std::uint64_t relaxed_children = 0;  // children planned under the relaxed constraint
  // Children planned a second time to avoid every other agent
  // (conflict_avoidance), and those that kept the conflict-avoiding plan.
  std::uint64_t avoidance_calls = 0;
  std::uint64_t avoiding_children = 0;
  // Wall time of the solve outside low-level calls (reachability, conflict
  // detection, tree bookkeeping) [s].
  double high_level_time_s = 0.0;
  // Sum of the low-level calls' wall times [s]; with threads = 2 it may exceed
  // the solve's runtime, as two calls run at once.
  double low_level_time_s = 0.0;
  // The lowest bound (the cost without conflict avoidance's preferred plans)
  // among the open nodes, the solution node included, when the solution was
  // taken from the open list; 0 unless solved. The solution's cost is at most
  // HighLevelSettings::suboptimality times this.
  double focal_lower_bound = 0.0;
};

struct SolveResult {
  Solution solution;  // status, plans (when solved), statistics and the settings in force
  HighLevelStats stats;
  // Per agent (scenario order), the RRT* tree of its final plan; filled when
  // solved with keep_tree, else empty.
  std::vector<std::vector<std::pair<Vec2, Vec2>>> trees;
};

// What the driver knows of an algorithm.
struct AlgorithmInfo {
  std::string name;        // settings.algorithm: "auto", "cecbs", "pp", "grid-cbs"
  std::string label;       // its name in the log: "auto", "CE-CBS", "PP", "grid CBS"
  std::string expansions;  // what HighLevelStats::expanded counts, in the log: "expansions", "order(s)"
  SettingParts parts;      // the settings it reads (settings_registry.hpp)
  bool polishes = true;    // what LnsSettings::polish = auto means for it
  // True when its plans keep the bodies apart (the continuous algorithms);
  // false for grid CBS, whose plans may have bodies in contact (grid_cbs.hpp).
  bool keeps_bodies_apart = true;
  // The objective of its plans' sum_of_costs under `settings`.
  Objective objective(const SolverSettings& settings) const;
};

// Every algorithm, in the order help texts list them.
const std::vector<AlgorithmInfo>& algorithms();
// The algorithm of that name; throws std::invalid_argument naming the known ones.
const AlgorithmInfo& algorithm_info(std::string_view name);

// The condition a solve stops on: `stop`, and the time limit
// (settings.high.time_limit_s) counted from `started`.
TerminationCondition solve_stop(const TerminationCondition& stop, const SolverSettings& settings,
                                TerminationCondition::Clock::time_point started);

// Throws std::invalid_argument when settings.algorithm cannot plan `scenario`
// with `settings`: what solve() refuses beyond settings that do not validate and
// a scenario that fails check_scenario (grid CBS: a body that is not a disk,
// at_goal vanish, anytime).
void check_algorithm(const Scenario& scenario, const SolverSettings& settings);

// Solves the scenario with settings.algorithm. Throws std::invalid_argument if
// the settings do not validate, the scenario fails check_scenario, or the
// algorithm cannot plan it (check_algorithm; for grid CBS also a grid that is
// too large). Checks solve_stop(stop, settings, started), `started` by default
// the call (a caller that read the scenario first passes when it began), and
// the algorithm's node limit.
//
// Solution::settings is settings_in_force(settings, agent count); counters:
// the algorithm's own (its header lists them), then for the continuous
// algorithms the low level's (low_level_calls, rrt_nodes, replans,
// smoothing_tries, raw_fallbacks, budget_growths, guide_plans), then
// high_level_time_s and low_level_time_s, then the algorithm's outcome counters
// when solved (cecbs: focal_lower_bound and achieved_bound; grid-cbs:
// grid_cbs_objective). When the algorithm's plan is polished or
// improved (settings.lns: the polish, by default for cecbs, and anytime LNS
// for cecbs and pp) also polish_replans, polish_improvements,
// first_solution_time_s and first_sum_of_costs (the first plan's cost), and
// when anytime lns_iterations_done, lns_improvements and Solution::cost_curve.
//
// Guarantee of the continuous algorithms: a Solution with status Solved has no
// two bodies closer than r_i + r_j at any time (for polygons: their outlines
// never touch, to the contact tolerance of collision/shaped_motion.hpp where a
// polygon turns or meets another body), no body touching an obstacle or leaving
// the bounds, and every agent moving at its speed (or, with waiting allowed,
// standing still) from its start (t = 0) to its goal; a Tangent agent's
// heading follows its direction of motion, a Fixed one's is Agent::theta
// throughout. A caller should still re-check it with the independent validator
// (validate_plan), as `cecbs solve` does. Deterministic: the same scenario and
// settings give the same plans and counters (times aside), on 1 or 2 threads,
// unless the time limit or `stop` ends the run.
SolveResult solve(const Scenario& scenario, const SolverSettings& settings,
                  const TerminationCondition& stop = TerminationCondition(),
                  std::optional<TerminationCondition::Clock::time_point> started = std::nullopt);

}  // namespace cecbs
