#include "cecbs/core/solution.hpp"

#include <algorithm>

namespace cecbs {

int Solution::find_agent(const std::string& name) const {
  for (std::size_t k = 0; k < agents.size(); ++k)
    if (agents[k].name == name) return static_cast<int>(k);
  return -1;
}

std::optional<double> Solution::counter(const std::string& name) const {
  for (const auto& [key, value] : counters)
    if (key == name) return value;
  return std::nullopt;
}

double standing_time(const Trajectory& trajectory) {
  double wait = 0.0;
  for (std::size_t k = 0; k + 1 < trajectory.size(); ++k)
    if (trajectory[k].p == trajectory[k + 1].p) wait += trajectory[k + 1].t - trajectory[k].t;
  return wait;
}

void Solution::update_costs(Objective objective) {
  double lengths = 0.0;
  double arrivals = 0.0;
  double wait = 0.0;
  double latest = 0.0;
  for (const AgentPlan& plan : agents) {
    if (plan.trajectory.empty()) continue;
    lengths += plan.trajectory.length();
    arrivals += plan.trajectory.end_time();
    wait += standing_time(plan.trajectory);
    latest = std::max(latest, plan.trajectory.end_time());
  }
  sum_of_costs = objective == Objective::Flowtime ? arrivals : lengths;
  makespan = latest;
  flowtime = arrivals;
  sum_of_lengths = lengths;
  total_wait = wait;
}

}  // namespace cecbs
