#pragma once
// Prioritized planning (Erdmann & Lozano-Perez 1987; over safe intervals in
// continuous space this is SI-CPP, Sim, Kim & Nam 2024), `algorithm: pp`. The
// agents are planned one at a time in a priority order, each by the low level
// (with waits allowed, safe-interval RRT*) against every earlier agent's whole
// timed trajectory as a moving obstacle (MovingBodies, moving_bodies.hpp, a
// space-time index of those trajectories: exact checks of the real bodies; with
// AtGoal::Park an earlier agent stays at its goal for ever, so the later ones
// route around it).
//
// Orders: the first is PpSettings::order; when an agent finds no plan among the
// earlier ones, the search restarts with a new order (PpSettings::restart)
// until one order plans every agent, node_limit orders were tried
// (Status::NodeLimit) or the termination condition fires. Every order and every
// low-level call draws its randomness from settings.high.seed, so the same
// scenario and settings give the same plan. There is no bound on the cost, and
// a failure is no proof that no plan exists.
//
// Outcomes and guarantees are solve()'s (solve.hpp): Failed when an agent
// planned first (no constraints) has no path within the low level's limits.
// Its counters: pp_orders (orders tried), pp_restarts (orders - 1),
// pp_failed_calls (low-level calls that found no plan, the polish's tries left
// out: they fail without harm) and pp_batch_replans (agents of a batch planned
// again, PpSettings::batch), then solve()'s. The polish is off unless asked
// for (LnsSettings::polish).
//
// Settings read (settings_registry.hpp): the search's, the continuous low
// level's, the improvement's, the orders' (pp_order, pp_restart, pp_batch) and
// threads (two agents of a batch at once; the same plans as on one thread).

#include "cecbs/highlevel/solve.hpp"

namespace cecbs {

// solve() with settings.algorithm = "pp".
SolveResult solve_pp(const Scenario& scenario, const SolverSettings& settings,
                     const TerminationCondition& stop = TerminationCondition());

}  // namespace cecbs
