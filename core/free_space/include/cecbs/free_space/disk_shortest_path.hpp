#pragma once
// The shortest path of a disk's centre among axis-aligned boxes, circles and
// convex polygons, other agents ignored: the
// yardstick of the lower bound (free_space/lower_bound.hpp), the exact
// reachability test of the generator (for the goals that
// disk_reachable_grid.hpp cannot confirm), and the reference of the planner's
// tests. (The MovingAI importer judges reachability on the grid's own free cells.)
//
// Free space. For a disk of radius r in map M, the centre may be anywhere in
// F = { p : p in the bounds shrunk by r, dist(p, R) >= r for every obstacle R }
// (touching counts as free, so F is closed and the length below is an infimum).
// The boxes inflated by r are rounded rectangles whose corners are quarter
// circles of radius r about the rectangle corners; a circle of radius R
// inflates to the circle of radius R + r, taken as four quarters; a convex
// polygon inflates to its edges pushed out by r joined by arcs of radius r about
// its vertices, the arc at a vertex running between the outward normals of its
// two edges (pi minus the interior angle; a box corner's quarter is the case of
// a right angle).
//
// Method (exact, no polygonal approximation): a shortest path in F is made of
// straight segments tangent to those corner circles and arcs of them (a flat side
// of a rounded rectangle or polygon is the outer tangent of two of its corner
// circles). The
// graph has a node per tangent point and wrapping direction; its edges are the
// common tangents of two corner circles (outer and inner, for any two radii),
// the tangents from the start and to the goal, and the arcs between
// consecutive tangent points of one circle. Corner circles with one centre and
// radius (a box of zero width or height, boxes or polygons that share a corner
// point, the quarters of a circle obstacle) are one circle: where one arc ends
// and the next begins, both free, an edge of length 0 carries the path on. A* with the
// straight-line distance to the goal searches the graph.
//
// Tolerances, all on the short side, so that the result never exceeds the true
// infimum (the guarantee a lower bound needs): every test accepts what is within
// slack = 1e-9 * max(1, longer side of the bounds) of free (a segment or point
// is rejected only if it comes closer than r - slack to an obstacle or to the
// bounds; circles and polygons by Obstacle::distance and segment_distance);
// arcs are checked exactly against the obstacles grown by r - slack (R + r -
// slack about a circle obstacle; against a polygon, or on a polygon's arc, the
// arc is cut where it may cross that grown outline and each piece is judged by
// the exact distance at its middle) with a further 1e-12 rad of leeway at each
// end of a blocked range; and a corner is dropped only when its arc is
// certainly blocked, either exactly (a box corner lies in another rectangle
// whose normal cone there misses the quarter's open directions, as where two
// grid cells meet) or by those permissive tests.
// Hence: length <= the exact infimum, and >= the infimum for radius r - slack.
//
// Speed: the corner graph of one (map, radius) is built once (O(c^2) pairs of
// kept corners, a uniform grid of rectangles for the segment tests) and then
// answers queries for any start and goal.

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs {

struct ShortestPath {
  double length = std::numeric_limits<double>::infinity();  // +inf if there is no path
  std::vector<Vec2> waypoints;  // start, the tangent points where segments meet arcs, goal (arcs not sampled)
  // Per leg waypoints[k] -> waypoints[k + 1]: the centre of the circle it wraps
  // when the leg is an arc, NaN when it is straight.
  std::vector<Vec2> arc_centres;
  // Per leg: the radius R of the circle obstacle the arc wraps (the arc's
  // radius is R + r), 0 when it wraps a box corner or a polygon vertex (radius r), NaN when the
  // leg is straight.
  std::vector<double> arc_obstacle_radii;
};

// The path as a polyline that keeps at least `radius` (plus the leg's
// arc_obstacle_radii when positive) from every arc's centre: each arc is
// replaced by pieces of its tangent lines, turning at most
// `max_turn` (radians, in (0, pi/2]) at each vertex; straight legs are kept.
// Every vertex of an arc lies on or outside its circle, within its radius *
// (1 / cos(max_turn / 2) - 1) of it, and the polyline is longer than the path by
// at most the arcs' length times tan(h) / h - 1, h = max_turn / 2. The vertices
// where a leg meets an arc are the path's waypoints. Empty for a path of +inf.
// Throws std::invalid_argument on a max_turn outside (0, pi/2].
std::vector<Vec2> tangent_polyline(const ShortestPath& path, double radius, double max_turn);

class DiskShortestPaths {
 public:
  // Builds the corner graph of `map` for a disk of radius `radius` [length
  // units]. Keeps a copy of the map, which is map(). Throws std::invalid_argument unless
  // radius is finite and > 0 and the bounds and obstacles are finite with min < max (bounds) and min <= max
  // (obstacles).
  DiskShortestPaths(const Map& map, double radius);
  ~DiskShortestPaths();
  DiskShortestPaths(DiskShortestPaths&&) noexcept;
  DiskShortestPaths& operator=(DiskShortestPaths&&) noexcept;

  // The shortest path from `start` to `goal` (+inf and no waypoints if either is
  // not free or no path exists; length 0 if they are equal). Thread-safe: const,
  // each query uses its own scratch memory.
  ShortestPath shortest_path(const Vec2& start, const Vec2& goal) const;

  double radius() const;
  const Map& map() const;
  std::size_t corner_count() const;  // corner circles kept in the graph
  std::size_t node_count() const;    // tangent-point nodes of the corner graph
  std::size_t edge_count() const;    // segment and arc edges of the corner graph

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One query without keeping the graph: DiskShortestPaths(map, radius).shortest_path(start, goal).
ShortestPath shortest_disk_path(const Map& map, double radius, const Vec2& start, const Vec2& goal);

}  // namespace cecbs
