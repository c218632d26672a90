#include "cecbs/collision/disk_obstacle.hpp"

#include <algorithm>
#include <vector>

#include "cecbs/collision/disk_box.hpp"
#include "cecbs/core/convex_polygon.hpp"

namespace cecbs {

namespace {

// d(c, [a, b]) - R for a circle, d(seg, O) for a polygon: the distance the
// capsule radius is compared with (negative inside a circle).
double core_distance(const Vec2& a, const Vec2& b, const Obstacle& obstacle) {
  if (obstacle.is_circle()) return point_segment_distance(obstacle.center(), a, b) - obstacle.radius();
  if (a == b) return convex_distance({a}, obstacle.vertices());
  return convex_distance({a, b}, obstacle.vertices());
}

}  // namespace

double capsule_obstacle_distance(const Vec2& a, const Vec2& b, double radius, const Obstacle& obstacle) {
  if (obstacle.is_box()) return capsule_rect_distance(a, b, radius, obstacle.box());
  return std::max(0.0, core_distance(a, b, obstacle) - radius);
}

bool capsule_touches_obstacle(const Vec2& a, const Vec2& b, double radius, const Obstacle& obstacle) {
  if (obstacle.is_box()) return capsule_touches_rect(a, b, radius, obstacle.box());
  // Written as !(d > r) so that a NaN distance counts as touching.
  return !(core_distance(a, b, obstacle) > radius);
}

}  // namespace cecbs
