#include "solver_parts.hpp"

#include <atomic>
#include <future>
#include <sstream>
#include <utility>

namespace cecbs {

std::string unreachable_message(const Scenario& scenario, const std::vector<int>& agents) {
  std::ostringstream msg;
  msg << "the goal of agent";
  if (agents.size() > 1) msg << 's';
  for (std::size_t k = 0; k < agents.size(); ++k)
    msg << (k ? ", '" : " '") << scenario.agents[static_cast<std::size_t>(agents[k])].name << "'";
  msg << " cannot be reached from the start in the static map: obstacles and bounds leave no passage wide "
         "enough for the body";
  return msg.str();
}

std::string no_path_alone_message(const Agent& agent, const LowLevelSettings& low) {
  std::ostringstream msg;
  msg << "agent '" << agent.name << "' has no path on its own: ";
  if (agent.is_car())
    msg << "no search of the car's low level (RRT* in (x, y, heading), from eta_max = " << low.eta_max
        << " nodes) found a way" << (agent.kinematics.reverse ? "" : " driving forward only");
  else
    msg << "the low level failed at eta_min = " << low.eta_min << " after " << low.max_replans << " replans";
  return msg.str();
}

std::shared_ptr<const PlannedPath> planned_path(LowLevelResult&& result, Waiting waiting) {
  auto plan = std::make_shared<PlannedPath>();
  plan->trajectory = std::make_shared<const Trajectory>(std::move(result.trajectory));
  plan->raw_path = std::move(result.raw_path);
  plan->spline = std::move(result.spline);
  plan->cost = waiting == Waiting::Allowed ? plan->trajectory->end_time() : plan->trajectory->length();
  plan->tree_edges = std::move(result.tree_edges);
  return plan;
}

void add_low_level(HighLevelStats& stats, const LowLevelStats& low, int calls, double seconds) {
  stats.low_level_calls += static_cast<std::uint64_t>(calls);
  stats.rrt_nodes += low.nodes_sampled;
  stats.replans += low.replans;
  stats.smoothing_tries += low.smoothing_tries;
  stats.raw_fallbacks += low.raw_fallbacks;
  stats.budget_growths += low.budget_growths;
  stats.guide_plans += low.guide_plans;
  stats.low_level_time_s += seconds;
}

void follow_plans(MovingBodies& bodies, const std::vector<std::shared_ptr<const PlannedPath>>& plans) {
  for (std::size_t j = 0; j < plans.size(); ++j) {
    const int agent = static_cast<int>(j);
    const std::shared_ptr<const Trajectory> now = plans[j] ? plans[j]->trajectory : nullptr;
    if (bodies.trajectory(agent) == now) continue;
    if (now)
      bodies.set(agent, now);
    else
      bodies.erase(agent);
  }
}

void run_indexed(std::size_t n, bool two_threads, const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) job(i);
  };
  if (two_threads && n > 1) {
    auto other = std::async(std::launch::async, work);
    work();
    other.get();
  } else {
    work();
  }
}

void fill_plans(SolveResult& result, const Scenario& scenario,
                const std::vector<std::shared_ptr<const PlannedPath>>& plans,
                const SolverSettings& settings) {
  for (std::size_t k = 0; k < scenario.agents.size(); ++k) {
    const PlannedPath& plan = *plans[k];
    AgentPlan out;
    out.name = scenario.agents[k].name;
    out.trajectory = *plan.trajectory;
    out.spline = plan.spline;
    out.raw_path = plan.raw_path;
    out.has_heading = scenario.agents[k].has_heading();
    result.solution.agents.push_back(std::move(out));
    if (settings.low.keep_tree) result.trees.push_back(plan.tree_edges);
  }
  result.solution.update_costs(objective_of(settings.low.waiting), agent_speeds(scenario));
}

std::vector<double> agent_speeds(const Scenario& scenario) {
  std::vector<double> out;
  out.reserve(scenario.agents.size());
  for (const Agent& a : scenario.agents) out.push_back(a.speed);
  return out;
}

}  // namespace cecbs
