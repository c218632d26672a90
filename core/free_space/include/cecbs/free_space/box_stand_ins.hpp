#pragma once
// Boxes that stand in for convex polygons where a free-space computation
// handles boxes and circles only (the tangent graph of disk_shortest_path.hpp).
// Two directions, each sound for one use:
//   - boxes_within: every polygon replaced by a box inside it. The free space
//     among them contains the true one, so a shortest path among them is never
//     longer than the true one (a lower bound stays a lower bound), but it may
//     cross a polygon.
//   - boxes_around: every polygon replaced by its bounding box. The free space
//     among them lies inside the true one, so a path among them is a valid path
//     (a guide stays valid), but it may be longer than needed or not exist.
// Boxes and circles are kept as they are, so a map without polygons comes back
// unchanged.

#include "cecbs/core/scenario.hpp"

namespace cecbs {

// The map with each convex polygon replaced by the largest axis-aligned square
// about the mean of its vertices that it contains, shrunk towards its centre by
// a relative 1e-12 so that rounding keeps it inside the polygon (a square that
// this leaves without area is dropped). Every stand-in has positive width and
// height.
Map boxes_within(const Map& map);

// The map with each convex polygon replaced by Obstacle::bounding_box().
Map boxes_around(const Map& map);

// Whether the map holds a polygon (else both functions above return it unchanged).
bool has_polygon(const Map& map);

}  // namespace cecbs
