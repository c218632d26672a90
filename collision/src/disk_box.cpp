#include "cecbs/collision/disk_box.hpp"

#include <algorithm>
#include <cmath>

namespace cecbs {

// When the segment and the rectangle are disjoint, their distance is attained
// at a vertex of one of them: the distance between disjoint convex polygons is
// a vertex-to-edge distance, and a segment is a two-vertex polygon. So it is the
// least of: each endpoint to the rectangle (Rect::clamp) and each corner to the
// segment (closest_point_on_segment).
double segment_rect_distance_sq(const Vec2& a, const Vec2& b, const Rect& rect) {
  if (segment_intersects_rect(a, b, rect)) return 0.0;
  double best = std::min((a - rect.clamp(a)).squaredNorm(), (b - rect.clamp(b)).squaredNorm());
  const Vec2 corners[4] = {rect.min, rect.max, Vec2(rect.min.x(), rect.max.y()),
                           Vec2(rect.max.x(), rect.min.y())};
  for (const Vec2& c : corners) best = std::min(best, (c - closest_point_on_segment(c, a, b)).squaredNorm());
  return best;
}

double segment_rect_distance(const Vec2& a, const Vec2& b, const Rect& rect) {
  return std::sqrt(segment_rect_distance_sq(a, b, rect));
}

double capsule_rect_distance(const Vec2& a, const Vec2& b, double radius, const Rect& rect) {
  return std::max(0.0, segment_rect_distance(a, b, rect) - radius);
}

bool capsule_touches_rect(const Vec2& a, const Vec2& b, double radius, const Rect& rect) {
  // The capsule lies inside the segment's bounding box grown by the radius; a
  // rectangle strictly outside it is at distance > radius. Rounding is monotone
  // and the rectangle's coordinates are doubles, so this reject never drops a
  // rectangle at distance <= radius.
  if (std::min(a.x(), b.x()) - radius > rect.max.x() || std::max(a.x(), b.x()) + radius < rect.min.x() ||
      std::min(a.y(), b.y()) - radius > rect.max.y() || std::max(a.y(), b.y()) + radius < rect.min.y()) {
    return false;
  }
  // Written as !(d^2 > r^2) so that a NaN distance counts as touching.
  return !(segment_rect_distance_sq(a, b, rect) > radius * radius);
}

}  // namespace cecbs
