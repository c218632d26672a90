#pragma once
// Anytime improvement of a complete plan by large neighbourhood search
// (MAPF-LNS, Li, Chen, Harabor, Stuckey & Koenig 2021), over the prioritized
// planner's primitive (internal to cecbs_highlevel; the anytime part of
// solve_pp and solve_cecbs, which differ only in how the first plan is found).
//
// Each iteration picks a neighbourhood of LnsSettings::neighbourhood agents
// (capped at one less than the agent count: a neighbourhood of everybody
// would replan from scratch, keeping nothing of the plan it improves; one
// agent alone is its own neighbourhood) by one of three rules, chosen by adaptive
// weights (ALNS: a rule's weight moves towards the cost its neighbourhoods
// saved): random agents; agents drawn with probability growing with their
// delay (cost minus their own shortest-path cost, lower_bound.hpp); or the
// agents whose trajectories pass nearest to a random point of a random agent's
// trajectory. Their plans are removed and the agents replanned in a random
// order against everybody else's trajectories (PriorityPlanner::plan_in_order);
// the new plans are kept only if the sum of costs falls, else the old ones are
// restored. So `plans` is complete and valid (as valid as the first plan) at
// every moment, and its cost never rises.
//
// Stops when `stop` fires or after LnsSettings::iterations iterations (when
// > 0). Every random choice draws from settings.high.seed (derive_seed): with
// an iteration cap and no stop firing the result is deterministic. The polish
// below is the same move, one agent at a time, without the random choices.

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/solve.hpp"
#include "priority_planner.hpp"

namespace cecbs {

struct LnsReport {
  // The first plan's point and one per improvement (polish and LNS) [s from t0, objective].
  std::vector<CostPoint> curve;
  std::uint64_t polish_replans = 0;       // agents the polish replanned
  std::uint64_t polish_improvements = 0;  // of those, the replans kept
  std::uint64_t iterations = 0;    // LNS neighbourhoods replanned (the last may be cut short by `stop`)
  std::uint64_t improvements = 0;  // LNS iterations whose plans were kept
};

// A report holding only the first plan's point: `plans` (one per agent, none
// null, a solution) at this moment. t0 is the moment the solve began, the
// origin of the curve's times.
LnsReport start_improvement(const std::vector<std::shared_ptr<const PlannedPath>>& plans,
                            std::chrono::steady_clock::time_point t0);

// The polish (LnsSettings::polish): one sweep over the agents whose cost
// exceeds their own shortest-path cost (lower_bound.hpp) by more than 0.5 %,
// most delayed first, each replanned alone against everybody else's
// trajectories (one RRT* search, no replans; with waits allowed a second one
// without waits) and each new plan kept only if the sum of costs falls. A
// plan found under constraints from other agents' earlier plans often detours
// round bodies that have since moved. Adds to report.polish_*, and a curve
// point per improvement; stops when `stop` fires, `plans` valid throughout.
void polish_plans(const Scenario& scenario, const SolverSettings& settings, PriorityPlanner& sequence,
                  const TerminationCondition& stop, std::vector<std::shared_ptr<const PlannedPath>>& plans,
                  std::chrono::steady_clock::time_point t0, LnsReport& report);

// Improves `plans` (a solution) in place by LNS, adding to `report`.
void improve_by_lns(const Scenario& scenario, const SolverSettings& settings, PriorityPlanner& sequence,
                    const TerminationCondition& stop, std::vector<std::shared_ptr<const PlannedPath>>& plans,
                    std::chrono::steady_clock::time_point t0, LnsReport& report);

// Adds the improvement's statistics to a solved solution: polish_replans,
// polish_improvements, first_solution_time_s and first_sum_of_costs (the plan
// before polish and LNS); for an anytime run also its cost curve and
// lns_iterations_done and lns_improvements.
void add_lns_statistics(Solution& solution, const LnsReport& lns, bool anytime);

}  // namespace cecbs
