#pragma once
// Boxes that stand in for circles and polygons where a free-space computation
// handles boxes only (the tangent graph of disk_shortest_path.hpp). Two
// directions, each sound for one use:
//   - boxes_within: every obstacle replaced by boxes inside it. The free space
//     among them contains the true one, so a shortest path among them is never
//     longer than the true one (a lower bound stays a lower bound), but it may
//     cross a circle or a polygon.
//   - boxes_around: every obstacle replaced by its bounding box. The free space
//     among them lies inside the true one, so a path among them is a valid path
//     (a guide stays valid), but it may be longer than needed or not exist.
// A box is kept as it is by both, so a map of boxes comes back unchanged.

#include "cecbs/core/scenario.hpp"

namespace cecbs {

// The map with each circle replaced by its inscribed axis-aligned square and
// each convex polygon by the largest axis-aligned square about the mean of its
// vertices that it contains, each shrunk towards its centre by a relative
// 1e-12 so that rounding keeps it inside the shape (a square that this leaves
// without area is dropped). Every stand-in has positive width and height.
Map boxes_within(const Map& map);

// The map with each obstacle replaced by Obstacle::bounding_box().
Map boxes_around(const Map& map);

// Whether every obstacle of the map is a box (then both functions above return it unchanged).
bool only_boxes(const Map& map);

}  // namespace cecbs
