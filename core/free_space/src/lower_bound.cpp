// lower_bound and make_reachability_check: per-agent shortest disk paths
// (free_space/disk_shortest_path.hpp), one tangent graph per distinct radius, and for
// reachability first the reachable-cell grid (disk_reachable_grid.hpp). A
// body that is not a disk is bounded by its inscribed disk (lower_bound.hpp).

#include "cecbs/free_space/lower_bound.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "cecbs/free_space/car_curve.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"

#include "disk_reachable_grid.hpp"

namespace cecbs {

namespace {

bool same_rect(const Rect& a, const Rect& b) {
  return a.min == b.min && a.max == b.max;
}

bool same_map(const Map& a, const Map& b) {
  if (!same_rect(a.bounds, b.bounds) || a.obstacles.size() != b.obstacles.size()) return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    if (!(a.obstacles[i] == b.obstacles[i])) return false;
  return true;
}

// The tangent graphs of one map by radius, and its reachable-cell grids by
// grid radius (each built on first use).
class MapCache {
 public:
  // Keep what was built for `map` if it is the map of the last call, else forget it.
  void select(const Map& map) {
    if (same_map(map, map_)) return;
    graphs_.clear();
    grids_.clear();
    map_ = map;
  }

  const DiskShortestPaths& graph(double radius) {
    auto it = graphs_.find(radius);
    if (it == graphs_.end()) it = graphs_.emplace(radius, DiskShortestPaths(map_, radius)).first;
    return it->second;
  }

  // The grid of the least grid radius >= radius: r rounded up to {0.5, 0.75, 1}
  // times a power of two (exact in floating point), so that agents of many radii
  // share a few grids; a grid of a larger radius only confirms less.
  const DiskReachableGrid& grid(double radius) {
    int e = 0;
    const double m = std::frexp(radius, &e);  // radius = m 2^e, m in [0.5, 1)
    const double key = std::ldexp(std::ceil(4.0 * m) / 4.0, e);
    auto it = grids_.find(key);
    if (it != grids_.end()) return it->second;
    if (grids_.size() >= kMaxGrids) grids_.clear();  // bounds the memory (lower_bound.hpp)
    return grids_.emplace(key, DiskReachableGrid(map_, key)).first->second;
  }

 private:
  static constexpr std::size_t kMaxGrids = 4;
  Map map_;
  std::map<double, DiskShortestPaths> graphs_;
  std::map<double, DiskReachableGrid> grids_;
};

}  // namespace

LowerBound lower_bound(const Scenario& scenario) {
  MapCache cache;
  cache.select(scenario.map);
  LowerBound out;
  for (const Agent& a : scenario.agents) {
    const ShortestPath p = cache.graph(a.body.inscribed_radius()).shortest_path(a.start, a.goal);
    double length = p.length;
    // A car's path is a curve of its kind, so no shorter than the free plane's
    // shortest one (to a goal heading; with any heading the disk's path alone).
    if (a.is_car() && a.goal_theta && std::isfinite(length))
      length = std::max(length, car_distance({a.start, a.start_theta}, {a.goal, *a.goal_theta},
                                             a.kinematics.turning_radius, a.kinematics.reverse));
    out.agents.push_back({length, std::isfinite(length)});
    out.sum += length;
  }
  return out;
}

ReachabilityCheck make_reachability_check(std::size_t max_exact_obstacles) {
  auto cache = std::make_shared<MapCache>();
  return [cache, max_exact_obstacles](const Map& map, const Agent& agent) {
    const double r = agent.body.inscribed_radius();
    cache->select(map);
    // The grid's "yes" is certain, so the answer is the exact one whenever the graph may be built.
    if (cache->grid(r).connected(agent.start, agent.goal)) return true;
    if (map.obstacles.size() > max_exact_obstacles) return false;
    return std::isfinite(cache->graph(r).shortest_path(agent.start, agent.goal).length);
  };
}

double agent_objective_bound(const Scenario& scenario, const LowerBound& bound, std::size_t agent,
                             Objective objective) {
  const double length = bound.agents.at(agent).length;
  return objective == Objective::SumOfLengths ? length : length / scenario.agents.at(agent).speed;
}

double objective_bound(const Scenario& scenario, const LowerBound& bound, Objective objective) {
  if (objective == Objective::SumOfLengths) return bound.sum;
  double sum = 0.0;
  for (std::size_t k = 0; k < bound.agents.size() && k < scenario.agents.size(); ++k)
    sum += agent_objective_bound(scenario, bound, k, objective);
  return sum;
}

}  // namespace cecbs
