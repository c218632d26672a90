#include "cecbs/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace cecbs {

double angle_between(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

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

bool segment_intersects_rect(const Vec2& a, const Vec2& b, const Rect& rect) {
  double t0 = 0.0;
  double t1 = 1.0;
  for (int k = 0; k < 2; ++k) {
    const double d = b[k] - a[k];
    if (d == 0.0) {
      if (a[k] < rect.min[k] || a[k] > rect.max[k]) return false;
      continue;
    }
    double t_near = (rect.min[k] - a[k]) / d;
    double t_far = (rect.max[k] - a[k]) / d;
    if (t_near > t_far) std::swap(t_near, t_far);
    t0 = std::max(t0, t_near);
    t1 = std::min(t1, t_far);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace cecbs
