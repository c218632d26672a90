#include "shaped_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cecbs/core/convex_polygon.hpp"
#include "shaped_advance.hpp"

namespace cecbs::detail {

namespace {

bool finite(const Pose& q) {
  return q.p.allFinite() && std::isfinite(q.theta);
}

// Every vertex in the closed bounds: the bounds are convex, so the polygon is.
bool inside(const std::vector<Vec2>& outline, const Rect& bounds) {
  return std::all_of(outline.begin(), outline.end(), [&](const Vec2& v) { return bounds.contains(v); });
}

// The four slabs that surround the bounds, each `thick` deep: a turning body
// stays inside the bounds iff it never touches them (it starts inside).
std::vector<Rect> bound_slabs(const Rect& b, double thick) {
  const Vec2 lo = b.min.array() - thick;
  const Vec2 hi = b.max.array() + thick;
  return {Rect{lo, Vec2(b.min.x(), hi.y())}, Rect{Vec2(b.max.x(), lo.y()), hi},
          Rect{lo, Vec2(hi.x(), b.min.y())}, Rect{Vec2(lo.x(), b.max.y()), hi}};
}

bool overlaps(const Rect& r, const Vec2& lo, const Vec2& hi) {
  return r.min.x() <= hi.x() && r.max.x() >= lo.x() && r.min.y() <= hi.y() && r.max.y() >= lo.y();
}

}  // namespace

void swept_box(const Body& body, const Pose& a, const Pose& b, Vec2& lo, Vec2& hi) {
  const double r = body.bounding_radius();
  lo = a.p.cwiseMin(b.p).array() - r;
  hi = a.p.cwiseMax(b.p).array() + r;
}

bool polygon_pose_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& q) {
  if (!finite(q)) return false;
  const std::vector<Vec2> outline = body.outline(q.p, q.theta);
  if (!inside(outline, map.bounds)) return false;
  return std::none_of(candidates.begin(), candidates.end(), [&](int i) {
    return convex_distance(outline, rect_polygon(map.obstacles[static_cast<std::size_t>(i)])) == 0.0;
  });
}

bool polygon_motion_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& a,
                          const Pose& b, bool with_bounds) {
  if (!finite(a) || !finite(b)) return false;
  const std::vector<Vec2> out_a = body.outline(a.p, a.theta);
  const std::vector<Vec2> out_b = body.outline(b.p, b.theta);
  if (with_bounds && (!inside(out_a, map.bounds) || !inside(out_b, map.bounds))) return false;
  if (a.theta == b.theta) {
    // A translating convex body sweeps exactly the hull of its end outlines.
    std::vector<Vec2> ends = out_a;
    ends.insert(ends.end(), out_b.begin(), out_b.end());
    const std::vector<Vec2> hull = convex_hull(std::move(ends));
    return std::none_of(candidates.begin(), candidates.end(), [&](int i) {
      return convex_distance(hull, rect_polygon(map.obstacles[static_cast<std::size_t>(i)])) == 0.0;
    });
  }
  // Turning: conservative advancement against the candidates and the slabs
  // around the bounds that the swept box reaches.
  Vec2 lo;
  Vec2 hi;
  swept_box(body, a, b, lo, hi);
  std::vector<std::vector<Vec2>> rects;
  for (int i : candidates) rects.push_back(rect_polygon(map.obstacles[static_cast<std::size_t>(i)]));
  const double thick = std::max({map.bounds.width(), map.bounds.height(), body.bounding_radius()});
  for (const Rect& slab : bound_slabs(map.bounds, thick))
    if (with_bounds && overlaps(slab, lo, hi)) rects.push_back(rect_polygon(slab));
  if (rects.empty()) return true;
  const double eps = kShapedClearance * body.bounding_radius();
  const auto distance = [&](double s) {
    const Pose q = interpolate(a, b, s);
    const std::vector<Vec2> outline = body.outline(q.p, q.theta);
    double d = std::numeric_limits<double>::infinity();
    for (const std::vector<Vec2>& r : rects) d = std::min(d, convex_distance(outline, r));
    return d;
  };
  return !advance(distance, motion_bound(body, a, b), eps, 2.0 * eps).has_value();
}

}  // namespace cecbs::detail
