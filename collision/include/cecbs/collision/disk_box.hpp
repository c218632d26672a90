#pragma once
// Exact closed-form narrowphase in the plane: a disk, or a disk swept along a
// segment (a capsule), against a closed axis-aligned rectangle. This is the fast
// path of CollisionWorld; test/collision/test_disk_box.cpp checks it against FCL
// (capsule/sphere vs box, settings of collision/src/fcl_settings.hpp) on 100,000+ random cases
// to 1e-9, distance and boolean answer alike.
//
// Definitions. For a segment [a, b] (a == b allowed: a point) and a rectangle R,
//   d(seg, R) = min { |p - q| : p in [a, b], q in R }   (0 iff they share a point).
// The capsule of radius r about [a, b] is { x : dist(x, [a, b]) <= r }, so
//   capsule-rectangle distance = max(0, d(seg, R) - r), and
//   the capsule touches R  iff  d(seg, R) <= r  (touching counts as collision).
//
// Inputs: finite coordinates, radius >= 0, rect.min <= rect.max componentwise
// (zero-width rectangles allowed); the answers for NaN inputs are unspecified
// (CollisionWorld rejects non-finite points before asking). Nothing is thrown.

#include "cecbs/core/geometry.hpp"

namespace cecbs {

// The segment-rectangle intersection test is core's segment_intersects_rect
// (cecbs/core/geometry.hpp).

// d(seg, R)^2, exact up to rounding; 0 when they intersect.
double segment_rect_distance_sq(const Vec2& a, const Vec2& b, const Rect& rect);

// d(seg, R); 0 when they intersect.
double segment_rect_distance(const Vec2& a, const Vec2& b, const Rect& rect);

// max(0, d(seg, R) - radius): the gap between the capsule and the rectangle.
double capsule_rect_distance(const Vec2& a, const Vec2& b, double radius, const Rect& rect);

// d(seg, R) <= radius: the capsule touches or overlaps the rectangle. Rejects
// with a bounding-box test first, so it is cheap for far-away rectangles.
bool capsule_touches_rect(const Vec2& a, const Vec2& b, double radius, const Rect& rect);

}  // namespace cecbs
