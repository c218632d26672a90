#pragma once
// The default algorithm (`algorithm: auto`, SolverSettings' default):
// the best plan the time limit allows. CE-CBS (cecbs_solver.hpp) runs first
// with AutoSettings::cecbs_share of the time limit; its plan, when it finds one,
// is the answer (with its bound: CE-CBS's optimality, or focal search's
// achieved_bound). When it ends without a plan for want of time or nodes,
// prioritized planning (pp_solver.hpp) plans with the rest of the time and, unless
// settings.lns.iterations caps it, improves its plan by LNS until the limit
// (lns_improver.hpp): the plan has no bound beyond its ratio to the lower
// bound. A proof (Infeasible) or an agent with no path on its own (Failed) from
// CE-CBS ends the solve: prioritized planning would fail the same way.
//
// Without a time limit CE-CBS runs until settings.high.node_limit and
// prioritized planning then gets no limit either (LNS only with
// settings.lns.anytime).
//
// Solution::settings is `algorithm: auto`, `solved_by: cecbs` or `pp` (the
// stage whose result is returned) and the settings of that stage
// (settings_in_force); the counters are that stage's, plus auto_cecbs_time_s
// (the time CE-CBS had, 0 if it was not cut) and, after prioritized planning,
// cecbs_expanded (the constraint tree's expansions before it gave up).
// runtime_s counts both stages.

#include <string>

#include "cecbs/core/solution.hpp"
#include "cecbs/highlevel/solve.hpp"

namespace cecbs {

// The stage whose plan an `auto` result holds: "cecbs" or "pp" (Solution::settings' solved_by).
std::string solved_by(const Solution& solution);

// solve() with settings.algorithm = "auto".
SolveResult solve_auto(const Scenario& scenario, const SolverSettings& settings,
                       const TerminationCondition& stop = TerminationCondition());

}  // namespace cecbs
