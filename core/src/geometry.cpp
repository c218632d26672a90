#include "cecbs/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cecbs {

Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + u * ab;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closest_point_on_segment(p, a, b)).norm();
}

namespace {
bool segments_intersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 r = a1 - a0;
  const Vec2 s = b1 - b0;
  const double denom = cross(r, s);
  if (denom == 0.0) return false;  // parallel: endpoint distances decide
  const double t = cross(b0 - a0, s) / denom;
  const double u = cross(b0 - a0, r) / denom;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}
}  // namespace

double segment_segment_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  if (segments_intersect(a0, a1, b0, b1)) return 0.0;
  return std::min({point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1),
                   point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)});
}

double interior_angle_deg(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 v = a - b;
  const Vec2 w = c - b;
  const double nv = v.norm();
  const double nw = w.norm();
  if (nv <= 0.0 || nw <= 0.0) return 180.0;
  const double cosang = std::clamp(v.dot(w) / (nv * nw), -1.0, 1.0);
  return std::acos(cosang) * 180.0 / std::numbers::pi;
}

}  // namespace cecbs
