#pragma once
// The algorithm interface of the driver (solve.hpp; internal to
// cecbs_highlevel). An algorithm is a Solver made for one solve (configured
// once by its factory from the settings) and asked for a first plan under the
// solve's termination condition; the driver (solve_driver.cpp) does everything
// the algorithms share around that call. A new algorithm is one file that
// implements Solver plus one line of the algorithm registry (solver_registry.cpp).

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/solve.hpp"

#include "constraint_tree.hpp"

namespace cecbs {

class LowLevelPlanner;
class PriorityPlanner;

using Counters = std::vector<std::pair<std::string, double>>;
using Plans = std::vector<std::shared_ptr<const PlannedPath>>;

// What an algorithm is given for its solve. For a continuous algorithm the
// scenario and settings are in the planning frame's units (planning_frame.hpp)
// and `planner` is the solve's low level; for the others they are the user's
// and `planner` is null.
struct SolveContext {
  const Scenario& scenario;
  const SolverSettings& settings;
  const LowLevelPlanner* planner;
  const TerminationCondition& stop;  // the caller's condition and the time limit
  std::chrono::steady_clock::time_point started;
  HighLevelStats& stats;  // to add to
};

// An algorithm's answer: its first plan, or why there is none.
struct FirstPlan {
  Status status = Status::Failed;
  std::string message;  // why not solved
  Plans plans;          // when Solved: one per agent, in scenario order
  // Wall time spent in low-level calls [s] (with two threads, for the pair
  // together), so that high_level_time_s is the rest.
  double low_level_wall_s = 0.0;
  // The planner the first plan was made with, when the improvement stages are
  // to go on with it and its index of the plans (prioritized planning); null:
  // they get one of their own.
  std::shared_ptr<PriorityPlanner> sequence;
};

// What the driver tells an algorithm when it asks for its counters.
struct SolveOutcome {
  std::optional<double> cost;              // the returned plan's cost (the frame's units), when solved
  std::uint64_t improvement_failures = 0;  // LNS's low-level calls that found no plan
};

// What white-box tests read of a solve beside its result: the constraint-tree
// node a CE-CBS search ended at (the solution node when solved, else the best
// open node; null without a tree) and the units the plans were made in
// (planning_frame.hpp: lengths / length_unit, times / time_unit, costs /
// cost_unit). After a polish or an anytime improvement the node's plans are the
// first plan's, which the solution improves on.
struct SolveTrace {
  std::shared_ptr<const CtNode> final_node;
  double length_unit = 1.0;
  double time_unit = 1.0;
  double cost_unit = 1.0;
};

// What the registry makes for one solve (configured once from the settings by
// its factory). solve() (solve_driver.cpp) has validated the settings and
// checked the scenario before it calls run().
class Solver {
 public:
  virtual ~Solver() = default;

  // Throws std::invalid_argument for a scenario or settings it cannot plan
  // (after the settings validated and the scenario passed check_scenario).
  virtual void check(const Scenario&, const SolverSettings&) const {}
  // The whole solve; `stop` is the caller's condition (the time limit runs
  // from `started`).
  virtual SolveResult run(const Scenario& scenario, const SolverSettings& settings,
                          const TerminationCondition& stop, std::chrono::steady_clock::time_point started,
                          SolveTrace* trace) = 0;
};

// An algorithm that the one driver runs (drive(), solve_driver.cpp): the driver
// does what every algorithm shares and asks it for its first plan in between.
class PlanningSolver : public Solver {
 public:
  SolveResult run(const Scenario& scenario, const SolverSettings& settings, const TerminationCondition& stop,
                  std::chrono::steady_clock::time_point started, SolveTrace* trace) final;

  // True for the continuous algorithms: planned in the frame with the low
  // level, after the reachability proof, and improved by the polish and LNS.
  virtual bool continuous() const { return true; }
  virtual FirstPlan first_plan(const SolveContext& context) = 0;
  // Its own counters, before the low level's and the times.
  virtual Counters counters(const HighLevelStats& stats, const SolveOutcome& outcome) const = 0;
  // Counters that follow the times (the quality of the result).
  virtual Counters outcome_counters(const HighLevelStats&, const SolveOutcome&) const { return {}; }
  // The constraint-tree node the search ended at, for SolveTrace (null without a tree).
  virtual std::shared_ptr<const CtNode> final_node() const { return nullptr; }
};

// The algorithm registry: every AlgorithmInfo (solve.hpp) and its factory.
struct AlgorithmEntry {
  AlgorithmInfo info;
  std::unique_ptr<Solver> (*make)(const SolverSettings& settings);
};
const std::vector<AlgorithmEntry>& algorithm_entries();

// The algorithms' factories (one per algorithm file).
std::unique_ptr<Solver> make_cecbs_solver(const SolverSettings& settings);
std::unique_ptr<Solver> make_pp_solver(const SolverSettings& settings);
std::unique_ptr<Solver> make_grid_cbs_solver(const SolverSettings& settings);
std::unique_ptr<Solver> make_auto_solver(const SolverSettings& settings);

// solve() with settings.algorithm = `algorithm` (solve_cecbs, solve_pp, ...).
SolveResult solve_as(const std::string& algorithm, const Scenario& scenario, const SolverSettings& settings,
                     const TerminationCondition& stop);

// solve() that also fills `trace` (when not null).
SolveResult solve_traced(const Scenario& scenario, const SolverSettings& settings,
                         const TerminationCondition& stop,
                         std::optional<TerminationCondition::Clock::time_point> started, SolveTrace* trace);

// Throws std::invalid_argument if the scenario has a car and `algorithm` is
// grid CBS, which does not plan cars.
void check_cars(const Scenario& scenario, const std::string& algorithm);

}  // namespace cecbs
