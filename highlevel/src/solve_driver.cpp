// The one driver of every algorithm (solve.hpp): input checks, the time limit,
// the planning frame, reachability, the algorithm's first plan, the polish and
// anytime stages, the plans, counters and settings in force, and the log line.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/logger.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/reachability.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "lns_improver.hpp"
#include "planning_frame.hpp"
#include "priority_planner.hpp"
#include "solver.hpp"
#include "solver_parts.hpp"

namespace cecbs {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

const AlgorithmEntry& entry_of(const std::string& name) {
  for (const AlgorithmEntry& e : algorithm_entries())
    if (e.info.name == name) return e;
  algorithm_info(name);  // throws, naming the known algorithms
  throw std::logic_error("solve: no algorithm '" + name + "'");
}

// The continuous algorithms' stages after their first plan: the polish and
// anytime LNS (lns_improver.hpp), each plan kept only when it is cheaper.
struct Stages {
  std::optional<LnsReport> report;
  std::uint64_t failed_calls = 0;  // LNS's calls that found no plan
  double wall_s = 0.0;
};

Stages improve(const SolveContext& ctx, const AlgorithmInfo& info, FirstPlan& first, HighLevelStats& stats) {
  Stages out;
  const LnsSettings& lns = ctx.settings.lns;
  const bool polish = lns.polishes(!info.polishes);
  if (!polish && !lns.anytime) return out;
  const double low_before = stats.low_level_time_s;
  // The stages draw from their own seed streams (lns_improver.cpp), apart from the algorithm's.
  std::shared_ptr<PriorityPlanner> own;
  if (!first.sequence)
    own = std::make_shared<PriorityPlanner>(ctx.scenario, ctx.settings, *ctx.planner, ctx.stop, stats);
  PriorityPlanner& sequence = first.sequence ? *first.sequence : *own;
  Plans& plans = first.plans;
  out.report = start_improvement(plans, ctx.started);
  if (polish) polish_plans(ctx.scenario, ctx.settings, sequence, ctx.stop, plans, ctx.started, *out.report);
  if (lns.anytime)
    improve_by_lns(ctx.scenario, ctx.settings, sequence, ctx.stop, plans, ctx.started, *out.report);
  out.failed_calls = sequence.failed_calls();
  // The stages' time outside the low level's calls counts as the high level's.
  out.wall_s = stats.low_level_time_s - low_before;
  return out;
}

Counters low_level_counters(const HighLevelStats& s) {
  auto count = [](std::uint64_t v) { return static_cast<double>(v); };
  return {{"low_level_calls", count(s.low_level_calls)},
          {"rrt_nodes", count(s.rrt_nodes)},
          {"replans", count(s.replans)},
          {"smoothing_tries", count(s.smoothing_tries)},
          {"raw_fallbacks", count(s.raw_fallbacks)},
          {"budget_growths", count(s.budget_growths)},
          {"guide_plans", count(s.guide_plans)}};
}

void append(Counters& to, Counters more) {
  for (auto& c : more) to.push_back(std::move(c));
}

// The first plan of a continuous algorithm, after the reachability proof, and its stages.
FirstPlan plan_continuous(PlanningSolver& solver, const AlgorithmInfo& info, const Scenario& user,
                          const PlanningFrame& frame, const SolverSettings& used,
                          const TerminationCondition& stop, Clock::time_point started, SolveResult& result,
                          Stages& stages) {
  FirstPlan first;
  // Reachability is a proof, decided in the user's units.
  const std::vector<int> unreachable = unreachable_agents(user, stop);
  if (stop.should_stop()) {
    first.status = stop.reason().value_or(Status::Timeout);
    first.message = "stopped (" + std::string(to_string(first.status)) +
                    ") while checking that the goals are reachable, before the search";
    return first;
  }
  if (!unreachable.empty()) {
    first.status = Status::Infeasible;
    first.message = unreachable_message(user, unreachable);
    return first;
  }
  const Scenario& framed = frame.scenario();
  const CollisionWorld world(framed.map);
  const LowLevelPlanner planner(world, used.low, used.smoothing, used.high.at_goal);
  const SolveContext ctx{framed, used, &planner, stop, started, result.stats};
  first = solver.first_plan(ctx);
  if (first.status != Status::Solved) return first;
  stages = improve(ctx, info, first, result.stats);
  first.low_level_wall_s += stages.wall_s;
  fill_plans(result, framed, first.plans, used);
  return first;
}

std::optional<double> plan_cost(const Plans& plans) {
  double sum = 0.0;
  for (const auto& p : plans) sum += p->cost;
  return sum;
}

}  // namespace

TerminationCondition solve_stop(const TerminationCondition& stop, const SolverSettings& settings,
                                TerminationCondition::Clock::time_point started) {
  const double limit = settings.high.time_limit_s;
  if (!std::isfinite(limit)) return stop;
  return TerminationCondition::any_of(
      {stop, TerminationCondition::time_limit(std::max(0.0, limit - seconds_since(started)))});
}

void check_algorithm(const Scenario& scenario, const SolverSettings& settings) {
  const AlgorithmEntry& entry = entry_of(settings.algorithm);
  entry.make(settings)->check(scenario, settings);
}

Objective AlgorithmInfo::objective(const SolverSettings& settings) const {
  // Grid CBS's plans are costed by their lengths (grid_cbs.hpp); the continuous
  // algorithms' by the model's objective.
  return keeps_bodies_apart ? objective_of(settings.low.waiting) : Objective::SumOfLengths;
}

const std::vector<AlgorithmInfo>& algorithms() {
  static const std::vector<AlgorithmInfo> infos = [] {
    std::vector<AlgorithmInfo> out;
    for (const AlgorithmEntry& e : algorithm_entries()) out.push_back(e.info);
    return out;
  }();
  return infos;
}

const AlgorithmInfo& algorithm_info(std::string_view name) {
  for (const AlgorithmInfo& a : algorithms())
    if (a.name == name) return a;
  std::string known;
  for (const AlgorithmInfo& a : algorithms()) known += (known.empty() ? "" : ", ") + a.name;
  throw std::invalid_argument("unknown algorithm '" + std::string(name) + "' (expected one of: " + known +
                              ")");
}

// Grid CBS plans on a grid, with no car's turning radius.
void check_cars(const Scenario& scenario, const std::string& algorithm) {
  const auto car =
      std::find_if(scenario.agents.begin(), scenario.agents.end(), [](const Agent& a) { return a.is_car(); });
  if (car == scenario.agents.end() || algorithm != "grid-cbs") return;
  throw std::invalid_argument(
      "agent '" + car->name +
      "' is a car (kinematics: {type: car}): algorithm 'grid-cbs' does not plan cars; "
      "use cecbs, pp or auto");
}

SolveResult solve(const Scenario& scenario, const SolverSettings& settings, const TerminationCondition& stop,
                  std::optional<TerminationCondition::Clock::time_point> started) {
  return solve_traced(scenario, settings, stop, started, nullptr);
}

SolveResult solve_as(const std::string& algorithm, const Scenario& scenario, const SolverSettings& settings,
                     const TerminationCondition& stop) {
  SolverSettings s = settings;
  s.algorithm = algorithm;
  return solve(scenario, s, stop);
}

SolveResult solve_traced(const Scenario& scenario, const SolverSettings& settings,
                         const TerminationCondition& stop,
                         std::optional<TerminationCondition::Clock::time_point> started, SolveTrace* trace) {
  const Clock::time_point t0 = started.value_or(Clock::now());
  settings.validate();
  check_scenario(scenario);
  check_cars(scenario, settings.algorithm);
  const std::unique_ptr<Solver> solver = entry_of(settings.algorithm).make(settings);
  solver->check(scenario, settings);
  return solver->run(scenario, settings, stop, t0, trace);
}

SolveResult PlanningSolver::run(const Scenario& scenario, const SolverSettings& settings,
                                const TerminationCondition& stop, Clock::time_point t0, SolveTrace* trace) {
  const AlgorithmInfo& info = entry_of(settings.algorithm).info;
  const TerminationCondition limits = solve_stop(stop, settings, t0);

  SolveResult result;
  Solution& sol = result.solution;
  sol.settings = settings_in_force(settings, scenario.agents.size());
  if (uses(info.parts, SettingPart::Continuous)) sol.seed = settings.high.seed;
  Stages stages;
  FirstPlan first;
  std::optional<PlanningFrame> frame;
  if (continuous()) {
    // The search runs in the frame's units (planning_frame.hpp).
    frame.emplace(scenario, settings);
    first = plan_continuous(*this, info, scenario, *frame, frame->settings(), limits, t0, result, stages);
  } else {
    const SolveContext ctx{scenario, settings, nullptr, limits, t0, result.stats};
    first = first_plan(ctx);
    if (first.status == Status::Solved) {
      fill_plans(result, scenario, first.plans, settings);
      sol.update_costs(info.objective(settings), agent_speeds(scenario));
    }
  }
  sol.status = first.status;
  sol.message = std::move(first.message);
  sol.runtime_s = seconds_since(t0);
  result.stats.high_level_time_s = std::max(0.0, sol.runtime_s - first.low_level_wall_s);

  SolveOutcome outcome;
  outcome.improvement_failures = stages.failed_calls;
  if (stages.report)
    outcome.cost = stages.report->curve.back().sum_of_costs;
  else if (sol.status == Status::Solved)
    outcome.cost = plan_cost(first.plans);
  sol.counters = counters(result.stats, outcome);
  if (continuous()) append(sol.counters, low_level_counters(result.stats));
  sol.counters.emplace_back("high_level_time_s", result.stats.high_level_time_s);
  sol.counters.emplace_back("low_level_time_s", result.stats.low_level_time_s);
  append(sol.counters, outcome_counters(result.stats, outcome));
  if (stages.report) add_lns_statistics(sol, *stages.report, settings.lns.anytime);
  if (frame) frame->restore(result);
  if (trace) {
    trace->final_node = final_node();
    if (frame) {
      trace->length_unit = frame->length_unit();
      trace->time_unit = frame->time_unit();
      trace->cost_unit = frame->cost_unit();
    }
  }
  std::ostringstream note;
  note << info.label << ' ' << to_string(sol.status) << " in " << sol.runtime_s << " s, "
       << result.stats.expanded << ' ' << info.expansions << ", " << result.stats.low_level_calls
       << " low-level calls";
  log(LogLevel::Info, note.str());
  return result;
}

}  // namespace cecbs
