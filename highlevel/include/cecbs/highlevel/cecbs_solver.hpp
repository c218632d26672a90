#pragma once
// CE-CBS (Janovska & Surynek), `algorithm: cecbs`: a CBS constraint tree over
// the sum of costs (the sum of arrival times with waiting allowed, of path
// lengths without). The root plans every agent alone; a node is expanded by
// finding its earliest conflict exactly and making two children, each adding
// one space-time constraint (keep clear of the other agent's moving body over
// the conflict's interval, widened by unsafe_margin) to one of the two agents
// and replanning only that agent with the low level. The tree's order, focal
// selection (suboptimality) and limits are the one constraint-tree search that
// grid CBS shares.
//
// Outcomes and guarantees are solve()'s (solve.hpp): Failed when an agent alone
// has no path within the low level's limits, or when every branch of the tree
// failed within those limits (not proofs: the low level is a sampling planner).
// Its counters: high_level_expanded, high_level_generated, dropped_children,
// relaxed_children, avoidance_calls, avoiding_children, then solve()'s, then,
// when solved, focal_lower_bound and achieved_bound (the
// returned plan's cost / focal_lower_bound: at most suboptimality for the tree's
// plan, below 1 when the polish made it cheaper).
//
// Settings read (settings_registry.hpp): the search's, the continuous low
// level's, the improvement's and the tree's (unsafe_margin, relax_on_failure,
// suboptimality, conflict_avoidance, threads).

#include "cecbs/highlevel/solve.hpp"

namespace cecbs {

// solve() with settings.algorithm = "cecbs".
SolveResult solve_cecbs(const Scenario& scenario, const SolverSettings& settings,
                        const TerminationCondition& stop = TerminationCondition());

}  // namespace cecbs
