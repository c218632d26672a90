#pragma once
// Test and benchmark helper: the exact shortest path of a disk of radius r from
// `start` to `goal` among the axis-aligned rectangles of a map, inside its
// bounds. Independent of CollisionWorld and of the planner, so tests can measure
// plans against it.
//
// A thin forwarder to the product code, cecbs::shortest_disk_path
// (free_space/disk_shortest_path.hpp: the tangent graph over the rounded corners that
// also gives `cecbs bound` its lower bound), so tests, benchmarks and the bound
// use one yardstick. It lives in core rather than highlevel because the tests and
// benchmarks of the lower modules link only their own module and what is below it.
//
// Guarantee: the length never exceeds the true infimum (paths touching the
// obstacles count) and is within ~1e-9 relative of it; +infinity when no path
// exists. Waypoints: start, the tangent points in order, goal (arcs not sampled).

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"

namespace cecbs::test_support {

using ShortestPath = cecbs::ShortestPath;

// Shortest path of a disk of radius `r` from `start` to `goal` (both free) in `map`.
inline ShortestPath shortest_path(const Map& map, double r, const Vec2& start, const Vec2& goal) {
  return shortest_disk_path(map, r, start, goal);
}

}  // namespace cecbs::test_support
