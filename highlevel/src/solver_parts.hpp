#pragma once
// Pieces that every continuous solver of highlevel/ (CE-CBS, prioritized
// planning) uses the same way: the message of an unreachable goal, a low-level
// result turned into a PlannedPath, the low level's counters added to the
// stats, the other agents' plans as moving bodies, independent calls on one or
// two threads, and the solved plans written into the result (internal to
// cecbs_highlevel).

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/highlevel/solve.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"

#include "conflict_constraint.hpp"
#include "constraint_tree.hpp"

namespace cecbs {

// "the goal of agent 'a' cannot be reached ..." for unreachable_agents' indices.
std::string unreachable_message(const Scenario& scenario, const std::vector<int>& agents);

// "agent 'a' has no path on its own: ..." for an agent whose low-level call
// without constraints failed within `low`'s budgets.
std::string no_path_alone_message(const Agent& agent, const LowLevelSettings& low);

// A Solved low-level result as an immutable plan; its cost is the trajectory's
// arrival time with waits allowed, else its length (so costs equal
// Solution::update_costs).
std::shared_ptr<const PlannedPath> planned_path(LowLevelResult&& result, Waiting waiting);

// Adds one agent's low-level calls (`calls` of them, `seconds` of wall time) to `stats`.
void add_low_level(HighLevelStats& stats, const LowLevelStats& low, int calls, double seconds);

// Brings `bodies` to `plans` (one per agent, null: no plan): sets or erases
// exactly the agents whose trajectory differs from the one indexed, so the
// cost is that of the plans that changed.
void follow_plans(MovingBodies& bodies, const std::vector<std::shared_ptr<const PlannedPath>>& plans);

// Runs job(0) ... job(n - 1), on two threads when `two_threads` (each thread
// takes the next index not taken yet: the jobs' costs differ by orders of
// magnitude). The jobs must be independent; which thread runs one changes
// nothing in it, so the results are those of one thread.
void run_indexed(std::size_t n, bool two_threads, const std::function<void(std::size_t)>& job);

// The agents' speeds in scenario order, the order of the plans
// (Solution::update_costs measures the time lost below them).
std::vector<double> agent_speeds(const Scenario& scenario);

// Writes plans[k] (scenario order, none null) into result.solution.agents and,
// with settings.low.keep_tree, their trees into result.trees; then the costs.
void fill_plans(SolveResult& result, const Scenario& scenario,
                const std::vector<std::shared_ptr<const PlannedPath>>& plans, const SolverSettings& settings);

}  // namespace cecbs
