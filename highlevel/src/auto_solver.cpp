// `auto` as an algorithm of the registry (solver.hpp): two whole solves of the
// one driver, CE-CBS's and, when it runs out, prioritized planning's.

#include "cecbs/highlevel/auto_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "cecbs/core/logger.hpp"
#include "solver.hpp"

namespace cecbs {

namespace {

using Clock = std::chrono::steady_clock;

// The stage's solution relabelled as auto's: `algorithm: auto`, `solved_by`,
// then the stage's own settings after its `algorithm` entry.
void relabel(Solution& sol, const std::string& stage) {
  std::vector<std::pair<std::string, std::string>> settings{{"algorithm", "auto"}, {"solved_by", stage}};
  for (auto& kv : sol.settings)
    if (kv.first != "algorithm") settings.push_back(std::move(kv));
  sol.settings = std::move(settings);
}

bool ends_the_solve(Status s) {
  return s != Status::Timeout && s != Status::NodeLimit;
}

class AutoSolver final : public Solver {
 public:
  SolveResult run(const Scenario& scenario, const SolverSettings& settings, const TerminationCondition& stop,
                  Clock::time_point t0, SolveTrace* trace) override {
    // The stages' own limits run from here; the whole limit from `t0` (which
    // the caller may have taken before reading the scenario) holds too.
    const Clock::time_point begun = Clock::now();
    const TerminationCondition limits = solve_stop(stop, settings, t0);
    const double limit = settings.high.time_limit_s;
    const bool limited = std::isfinite(limit);

    SolverSettings first = settings;
    first.algorithm = "cecbs";
    if (limited) first.high.time_limit_s = settings.automatic.cecbs_share * limit;
    SolveResult tree = make_cecbs_solver(first)->run(scenario, first, limits, begun, trace);
    const double tree_s = std::chrono::duration<double>(Clock::now() - begun).count();
    if (ends_the_solve(tree.solution.status) || limits.should_stop() || (limited && tree_s >= limit)) {
      relabel(tree.solution, "cecbs");
      tree.solution.counters.emplace_back("auto_cecbs_time_s", limited ? first.high.time_limit_s : 0.0);
      return tree;
    }

    std::ostringstream note;
    note << "auto: CE-CBS ended with " << to_string(tree.solution.status) << " after " << tree.stats.expanded
         << " expansions in " << tree_s << " s; prioritized planning for the rest";
    log(LogLevel::Info, note.str());
    SolverSettings second = settings;
    second.algorithm = "pp";
    if (limited) {
      second.high.time_limit_s = std::max(limit - tree_s, 1e-9);
      second.lns.anytime = true;  // the rest of the limit improves the plan
    }
    SolveResult pp = make_pp_solver(second)->run(scenario, second, limits, Clock::now(), trace);
    Solution& sol = pp.solution;
    relabel(sol, "pp");
    sol.counters.emplace_back("auto_cecbs_time_s", limited ? first.high.time_limit_s : 0.0);
    sol.counters.emplace_back("cecbs_expanded", static_cast<double>(tree.stats.expanded));
    if (!has_plan(sol.status) && !tree.solution.message.empty())
      sol.message = "CE-CBS: " + tree.solution.message + "; then pp: " + sol.message;
    // The curve's times are pp's own; they count from the start of the solve.
    for (CostPoint& p : sol.cost_curve) p.time_s += tree_s;
    for (auto& [name, value] : sol.counters)
      if (name == "first_solution_time_s") value += tree_s;
    sol.runtime_s = std::chrono::duration<double>(Clock::now() - begun).count();
    return pp;
  }
};

}  // namespace

std::unique_ptr<Solver> make_auto_solver(const SolverSettings&) {
  return std::make_unique<AutoSolver>();
}

std::string solved_by(const Solution& solution) {
  for (const auto& [key, value] : solution.settings)
    if (key == "solved_by") return value;
  return {};
}

SolveResult solve_auto(const Scenario& scenario, const SolverSettings& settings,
                       const TerminationCondition& stop) {
  return solve_as("auto", scenario, settings, stop);
}

}  // namespace cecbs
