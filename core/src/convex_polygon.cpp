#include "cecbs/core/convex_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace cecbs {

namespace {

// Relative collinearity threshold of check_convex_outline.
constexpr double kCollinear = 1e-12;

std::string show(const Vec2& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

}  // namespace

void check_convex_outline(const std::vector<Vec2>& v, const std::string& who) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument(who + ": " + what); };
  const std::size_t n = v.size();
  if (n < 3) fail("needs at least 3 vertices (got " + std::to_string(n) + ")");
  for (std::size_t i = 0; i < n; ++i)
    if (!v[i].allFinite()) fail("vertex " + std::to_string(i) + " " + show(v[i]) + " is not finite");
  for (std::size_t i = 0; i < n; ++i)
    if (v[i] == v[(i + 1) % n])
      fail("vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide at " +
           show(v[i]));
  // Turn at vertex i: from edge (i-1 -> i) to edge (i -> i+1).
  int left = 0;
  int right = 0;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e_prev = v[i] - v[(i + n - 1) % n];
    const Vec2 e_next = v[(i + 1) % n] - v[i];
    const double c = cross(e_prev, e_next);
    if (std::abs(c) <= kCollinear * e_prev.norm() * e_next.norm())
      fail("vertex " + std::to_string(i) + " " + show(v[i]) + " is collinear with its neighbours");
    (c > 0.0 ? left : right) += 1;
    turning += std::atan2(c, e_prev.dot(e_next));
  }
  if (left == 0) fail("vertices are in clockwise order (expected counter-clockwise)");
  if (right > 0) {
    // Name the first vertex that turns against the majority.
    for (std::size_t i = 0; i < n; ++i) {
      const double c = cross(v[i] - v[(i + n - 1) % n], v[(i + 1) % n] - v[i]);
      if ((c < 0.0) == (left >= right)) fail("not convex at vertex " + std::to_string(i) + " " + show(v[i]));
    }
  }
  // All turns left: a simple convex outline turns exactly 2 pi, a star that
  // winds k times turns 2 pi k.
  if (turning > 3.0 * std::numbers::pi)
    fail("the outline intersects itself (it winds " +
         std::to_string(static_cast<int>(std::lround(turning / (2.0 * std::numbers::pi)))) +
         " times around)");
}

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

bool convex_interiors_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  // Separating axis theorem: convex polygons have disjoint interiors iff the
  // line of an edge of one has the other wholly on or beyond it.
  auto separates = [](const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = p[(i + 1) % n] - p[i];
      if (std::all_of(q.begin(), q.end(), [&](const Vec2& v) { return cross(e, v - p[i]) <= 0.0; }))
        return true;
    }
    return false;
  };
  return !separates(a, b) && !separates(b, a);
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
