// lower_bound and make_reachability_check: per-agent shortest disk paths
// (core/disk_shortest_path.hpp), one tangent graph per distinct radius. A
// body that is not a disk is bounded by its inscribed disk (lower_bound.hpp).

#include "cecbs/highlevel/lower_bound.hpp"

#include <cmath>
#include <map>
#include <memory>

#include "cecbs/core/disk_shortest_path.hpp"

namespace cecbs {

namespace {

bool same_rect(const Rect& a, const Rect& b) {
  return a.min == b.min && a.max == b.max;
}

bool same_map(const Map& a, const Map& b) {
  if (!same_rect(a.bounds, b.bounds) || a.obstacles.size() != b.obstacles.size()) return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    if (!same_rect(a.obstacles[i], b.obstacles[i])) return false;
  return true;
}

// The graphs of one map, by radius (built on first use).
class GraphCache {
 public:
  const DiskShortestPaths& graph(const Map& map, double radius) {
    if (!same_map(map, map_)) {
      graphs_.clear();
      map_ = map;
    }
    auto it = graphs_.find(radius);
    if (it == graphs_.end()) it = graphs_.emplace(radius, DiskShortestPaths(map_, radius)).first;
    return it->second;
  }

 private:
  Map map_;
  std::map<double, DiskShortestPaths> graphs_;
};

}  // namespace

LowerBound lower_bound(const Scenario& scenario) {
  GraphCache cache;
  LowerBound out;
  for (const Agent& a : scenario.agents) {
    const ShortestPath p =
        cache.graph(scenario.map, a.body.inscribed_radius()).shortest_path(a.start, a.goal);
    out.agents.push_back({p.length, std::isfinite(p.length)});
    out.sum += p.length;
  }
  return out;
}

ReachabilityCheck make_reachability_check() {
  auto cache = std::make_shared<GraphCache>();
  return [cache](const Map& map, const Agent& agent) {
    return std::isfinite(
        cache->graph(map, agent.body.inscribed_radius()).shortest_path(agent.start, agent.goal).length);
  };
}

double objective_bound(const Scenario& scenario, const LowerBound& bound, Objective objective) {
  if (objective == Objective::SumOfLengths) return bound.sum;
  double sum = 0.0;
  for (std::size_t k = 0; k < bound.agents.size() && k < scenario.agents.size(); ++k)
    sum += bound.agents[k].length / scenario.agents[k].speed;
  return sum;
}

}  // namespace cecbs
