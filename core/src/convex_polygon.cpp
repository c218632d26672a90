#include "cecbs/core/convex_polygon.hpp"

#include <algorithm>
#include <limits>

namespace cecbs {

std::vector<Vec2> rect_polygon(const Rect& rect) {
  return {rect.min, Vec2(rect.max.x(), rect.min.y()), rect.max, Vec2(rect.min.x(), rect.max.y())};
}

bool convex_contains(const std::vector<Vec2>& polygon, const Vec2& p) {
  const std::size_t n = polygon.size();
  if (n < 3) return convex_point_distance(polygon, p) == 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (cross(polygon[(i + 1) % n] - polygon[i], p - polygon[i]) < 0.0) return false;
  return true;
}

double convex_point_distance(const std::vector<Vec2>& polygon, const Vec2& p) {
  const std::size_t n = polygon.size();
  if (n >= 3 && convex_contains(polygon, p)) return 0.0;
  if (n == 1) return (p - polygon[0]).norm();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    d = std::min(d, point_segment_distance(p, polygon[i], polygon[(i + 1) % n]));
  return d;
}

double convex_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  // One inside the other without crossing edges: a vertex of the inner one is
  // contained. Otherwise overlapping boundaries cross, at edge distance 0.
  if (a.size() >= 3 && convex_contains(a, b.front())) return 0.0;
  if (b.size() >= 3 && convex_contains(b, a.front())) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  const std::size_t na = a.size();
  const std::size_t nb = b.size();
  for (std::size_t i = 0; i < na; ++i) {
    const Vec2& a0 = a[i];
    const Vec2& a1 = a[(i + 1) % na];
    for (std::size_t j = 0; j < nb; ++j) {
      d = std::min(d, segment_segment_distance(a0, a1, b[j], b[(j + 1) % nb]));
      if (d == 0.0) return 0.0;
    }
  }
  return d;
}

std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& u, const Vec2& v) { return u.x() < v.x() || (u.x() == v.x() && u.y() < v.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  // Lower chain left to right, then upper chain right to left; a point that
  // does not turn left pops the previous one.
  for (const Vec2& p : points) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

}  // namespace cecbs
