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

double slowdown_time(const Trajectory& trajectory, double speed) {
  double slow = 0.0;
  for (std::size_t k = 0; k + 1 < trajectory.size(); ++k)
    if (trajectory[k].p != trajectory[k + 1].p)
      slow += trajectory[k + 1].t - trajectory[k].t - trajectory.segment_length(k) / speed;
  return slow;
}

void Solution::update_costs(Objective objective, const std::vector<double>& speeds) {
  double lengths = 0.0;
  double arrivals = 0.0;
  double wait = 0.0;
  double slow = 0.0;
  double latest = 0.0;
  const bool known_speeds = speeds.size() == agents.size();
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const Trajectory& tr = agents[k].trajectory;
    if (tr.empty()) continue;
    lengths += tr.length();
    arrivals += tr.end_time();
    wait += standing_time(tr);
    if (known_speeds) slow += slowdown_time(tr, speeds[k]);
    latest = std::max(latest, tr.end_time());
  }
  sum_of_costs = objective == Objective::Flowtime ? arrivals : lengths;
  makespan = latest;
  flowtime = arrivals;
  sum_of_lengths = lengths;
  total_wait = wait;
  total_slowdown = known_speeds ? std::optional<double>(slow) : std::nullopt;
}

}  // namespace cecbs
