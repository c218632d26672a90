#pragma once
// Exact closed-form narrowphase in the plane: a disk, or a disk swept along a
// segment (a capsule), against a map obstacle of any shape (core/obstacle.hpp).
// The fast path of CollisionWorld for disk bodies.
//
// For a segment [a, b] (a == b: a point), a capsule radius r >= 0 and an
// obstacle O, with d(seg, O) the least distance between their points:
//   - a box: disk_box.hpp, unchanged (d(seg, O) by the vertex rule there);
//   - a circle of centre c and radius R: d(seg, O) = max(0, d(c, [a, b]) - R),
//     d(c, [a, b]) by the closest point of the segment (closest_point_on_segment);
//   - a convex polygon: d(seg, O) = convex_distance of the two-vertex polygon
//     [a, b] (one vertex for a == b) and the obstacle's vertices.
// The capsule touches O iff d(seg, O) <= r: touching counts as a collision,
// and a NaN distance counts as touching.
//
// Inputs: finite coordinates and r >= 0; nothing is thrown.

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/obstacle.hpp"

namespace cecbs {

// max(0, d(seg, O) - radius): the gap between the capsule and the obstacle.
double capsule_obstacle_distance(const Vec2& a, const Vec2& b, double radius, const Obstacle& obstacle);

// d(seg, O) <= radius: the capsule touches or overlaps the obstacle. For a box
// exactly capsule_touches_rect (with its bounding-box reject); other shapes
// are not rejected by box here (CollisionWorld's broadphase does that).
bool capsule_touches_obstacle(const Vec2& a, const Vec2& b, double radius, const Obstacle& obstacle);

}  // namespace cecbs
