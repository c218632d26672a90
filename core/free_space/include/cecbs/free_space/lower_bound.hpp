#pragma once
// A lower bound on the sum of costs of any plan for a scenario (`cecbs bound`).
//
// For each agent: the length of the shortest path of its centre from start to
// goal around the obstacles inflated by its radius (rounded rectangles, circles, rounded polygons), inside
// the bounds shrunk by the radius, other agents ignored. Computed exactly with
// the tangent graph over the rounded corners (cecbs::DiskShortestPaths,
// free_space/disk_shortest_path.hpp), not with inscribed polygons. Every tolerance of
// that computation errs on the short side: paths that touch an obstacle count
// as free, segments and points are rejected only when they come closer than
// r - slack (slack = 1e-9 of the map's size, at most 1e-6 r), arcs are checked
// permissively, and a corner is dropped only when its arc is certainly blocked.
// So each agent's length never exceeds what any valid plan needs, and the sum
// never exceeds any plan's sum of costs (the sum of its path lengths): a plan
// whose bodies never touch the obstacles or leave the bounds has paths inside
// this free space, each no shorter than its bound. Boxes, circles and convex
// polygons are all searched exactly.
//
// A car (kinematics.hpp) with a goal heading: the larger of that length and
// its shortest Dubins / Reeds-Shepp curve in the open plane (car_curve.hpp),
// which no curve of its turning radius beats.
//
// Cost: one tangent graph per distinct radius, which grows with the square of
// the obstacles' corners, then one A* query per agent.

#include <cstddef>
#include <limits>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/free_space/scenario_generator.hpp"

namespace cecbs {

struct AgentBound {
  double length = std::numeric_limits<double>::infinity();  // [length units]; +inf when unreachable
  bool reachable = false;  // false: no path exists, or the start or goal body is not free
};

struct LowerBound {
  std::vector<AgentBound> agents;  // one per agent, in the scenario's order
  double sum = 0.0;                // sum of the lengths; +inf if any agent is unreachable
};

// The bound of every agent. A disk agent's bound is its own disk's shortest
// path; any other body's is that of its inscribed disk (Body::inscribed_radius()):
// the body contains that disk at every heading, so every valid motion of the
// body is one of the disk and the disk's shortest path is still a lower bound
// (a weaker one: a long box in a narrow passage may need far more). Throws std::invalid_argument when the map
// cannot be used (non-finite numbers, bounds with min >= max, an obstacle with min > max). An agent whose
// start or goal is not free is unreachable, not an error.
LowerBound lower_bound(const Scenario& scenario);

// The bound on a plan's sum_of_costs under `objective`: bound.sum for the sum
// of lengths; for flowtime the sum of each agent's length over its speed (no
// agent arrives before it has driven its shortest path at full speed).
double objective_bound(const Scenario& scenario, const LowerBound& bound, Objective objective);
// Agent `agent`'s part of objective_bound: its length, or for flowtime its
// length over its speed (its earliest arrival). Throws std::out_of_range for
// an index past the bound's or the scenario's agents.
double agent_objective_bound(const Scenario& scenario, const LowerBound& bound, std::size_t agent,
                             Objective objective);

// The lower bound's reachability for the generator (core's ReachabilityCheck): true iff the
// agent's bound is finite. Each query first asks the reachable-cell grid of the agent's
// inscribed radius rounded up (core/free_space/src/disk_reachable_grid.hpp, linear in the obstacles to
// build), whose "yes" is certain; only a pair it cannot confirm goes to the tangent graph, which grows with
// the square of the obstacles. So the answers are those of the bound alone, unless the map has more than
// `max_exact_obstacles` obstacles: then the graph is not built and a pair the grid cannot confirm is reported
// false (not confirmed, which is not unreachable).
// Keeps the grids and graphs of the last map it was called with (at most four grids, each up to about 150 MB
// at a million obstacles), so that repeated calls on one map build each once. Not thread-safe (the cache is
// shared by the copies of the returned function).
ReachabilityCheck make_reachability_check(
    std::size_t max_exact_obstacles = std::numeric_limits<std::size_t>::max());

}  // namespace cecbs
