#include "shaped_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/kinematics.hpp"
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

constexpr double kTwoPi = 6.283185307179586;

// An obstacle as the polygon checks see it: the points within `radius` of a
// convex polygon (a box: its four corners, radius 0; a polygon: its vertices,
// radius 0; a circle: its centre alone, radius R). The distance from a convex
// outline to it is then convex_distance(outline, polygon) - radius, exactly,
// and a turning outline's least distance to it is turn_distance(...) - radius.
struct Rounded {
  std::vector<Vec2> polygon;
  double radius = 0.0;
};

Rounded rounded(const Obstacle& obstacle) {
  switch (obstacle.kind()) {
    case Obstacle::Kind::Box:
      return {rect_polygon(obstacle.box()), 0.0};
    case Obstacle::Kind::Circle:
      return {{obstacle.center()}, obstacle.radius()};
    case Obstacle::Kind::Polygon:
      return {obstacle.vertices(), 0.0};
  }
  return {};
}

// The outline touches or overlaps the obstacle (NaN counts as touching).
bool touches(const std::vector<Vec2>& outline, const Obstacle& obstacle) {
  const Rounded o = rounded(obstacle);
  return !(convex_distance(outline, o.polygon) > o.radius);
}

// What a moving body must stay clear of: the candidates, and (with_bounds)
// the slabs around the bounds that its swept box [lo, hi] reaches.
std::vector<Rounded> fixed_sets(const Map& map, const std::vector<int>& candidates, const Body& body,
                                const Vec2& lo, const Vec2& hi, bool with_bounds) {
  std::vector<Rounded> fixed;
  for (int i : candidates) fixed.push_back(rounded(map.obstacles[static_cast<std::size_t>(i)]));
  const double thick = std::max({map.bounds.width(), map.bounds.height(), body.bounding_radius()});
  for (const Rect& slab : bound_slabs(map.bounds, thick))
    if (with_bounds && overlaps(slab, lo, hi)) fixed.push_back({rect_polygon(slab), 0.0});
  return fixed;
}

// The exact distance of `body` at pose q to the nearest of `fixed` (a disk as
// its centre, less its radius).
double fixed_distance(const Body& body, const Pose& q, const std::vector<Rounded>& fixed) {
  const std::vector<Vec2> outline = body.is_disk() ? std::vector<Vec2>{q.p} : body.outline(q.p, q.theta);
  const double inflate = body.is_disk() ? body.radius() : 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const Rounded& r : fixed) d = std::min(d, convex_distance(outline, r.polygon) - r.radius - inflate);
  return d;
}

// phi lies on the arc that starts at phi0 and turns by dphi (either way).
bool on_arc(double phi, double phi0, double dphi) {
  if (std::abs(dphi) >= kTwoPi) return true;
  double d = std::fmod(dphi < 0.0 ? phi0 - phi : phi - phi0, kTwoPi);
  if (d < 0.0) d += kTwoPi;
  return d <= std::abs(dphi);
}

}  // namespace

double arc_segment_distance(const Vec2& c, double rho, double phi0, double dphi, const Vec2& s0,
                            const Vec2& s1) {
  const auto at = [&](double phi) { return Vec2(c + rho * Vec2(std::cos(phi), std::sin(phi))); };
  if (!(rho > 0.0)) return point_segment_distance(c, s0, s1);
  double best =
      std::min(point_segment_distance(at(phi0), s0, s1), point_segment_distance(at(phi0 + dphi), s0, s1));
  const auto consider = [&](const Vec2& towards) {
    const Vec2 d = towards - c;
    if (d == Vec2::Zero()) return;
    const double phi = std::atan2(d.y(), d.x());
    if (on_arc(phi, phi0, dphi)) best = std::min(best, point_segment_distance(at(phi), s0, s1));
  };
  // The distance to the segment is the distance to its line where the foot
  // falls inside it, else to the nearer end. Its local minima on the circle:
  // the points nearest each end (towards it), those nearest the line (the
  // radius along its normal), and the crossings of the line (distance 0).
  consider(s0);
  consider(s1);
  const Vec2 d = s1 - s0;
  const double len = d.norm();
  if (!(len > 0.0)) return best;
  const Vec2 u = d / len;
  const Vec2 n(-u.y(), u.x());
  consider(c + n);
  consider(c - n);
  const double h = n.dot(c - s0);
  if (std::abs(h) <= rho) {
    const double along = std::sqrt(rho * rho - h * h);
    const Vec2 foot = c - h * n;
    consider(foot + along * u);
    consider(foot - along * u);
  }
  return best;
}

double turn_distance(const std::vector<Vec2>& outline, const Vec2& pivot, double dtheta,
                     const std::vector<Vec2>& other) {
  double best = convex_distance(outline, other);
  if (best == 0.0) return 0.0;
  // Two convex polygons that start apart first touch where a vertex of one
  // meets an edge of the other: the least vertex-edge distance over the turn,
  // each of the body's vertices on its arc about the pivot against the
  // other's edges, and each of the other's vertices on its arc seen from the
  // body (turning by -dtheta) against the body's edges at the start.
  const auto arcs = [&](const std::vector<Vec2>& moving, double turn, const std::vector<Vec2>& fixed) {
    for (const Vec2& v : moving) {
      const Vec2 r = v - pivot;
      const double rho = r.norm();
      const double phi0 = std::atan2(r.y(), r.x());
      for (std::size_t k = 0; k < fixed.size(); ++k)
        best = std::min(
            best, arc_segment_distance(pivot, rho, phi0, turn, fixed[k], fixed[(k + 1) % fixed.size()]));
    }
  };
  arcs(outline, dtheta, other);
  arcs(other, -dtheta, outline);
  return best;
}

void swept_box(const Body& body, const Pose& a, const Pose& b, Vec2& lo, Vec2& hi) {
  const double r = body.bounding_radius();
  lo = a.p.cwiseMin(b.p).array() - r;
  hi = a.p.cwiseMax(b.p).array() + r;
}

bool polygon_pose_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& q) {
  if (!finite(q)) return false;
  const std::vector<Vec2> outline = body.outline(q.p, q.theta);
  if (!inside(outline, map.bounds)) return false;
  return std::none_of(candidates.begin(), candidates.end(),
                      [&](int i) { return touches(outline, map.obstacles[static_cast<std::size_t>(i)]); });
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
    return std::none_of(candidates.begin(), candidates.end(),
                        [&](int i) { return touches(hull, map.obstacles[static_cast<std::size_t>(i)]); });
  }
  // Turning: conservative advancement against the candidates and the slabs
  // around the bounds that the swept box reaches.
  Vec2 lo;
  Vec2 hi;
  swept_box(body, a, b, lo, hi);
  const std::vector<Rounded> fixed = fixed_sets(map, candidates, body, lo, hi, with_bounds);
  if (fixed.empty()) return true;
  const double eps = kShapedClearance * body.bounding_radius();
  if (a.p == b.p) {
    // A turn in place: the least distance over the turn in closed form.
    return std::all_of(fixed.begin(), fixed.end(), [&](const Rounded& r) {
      return turn_distance(out_a, a.p, b.theta - a.theta, r.polygon) - r.radius > 2.0 * eps;
    });
  }
  // The exact distance to each obstacle; no point of the body moves faster
  // than motion_bound, so neither does the distance to a fixed set shrink.
  const auto distance = [&](double s) { return fixed_distance(body, interpolate(a, b, s), fixed); };
  return !advance(distance, motion_bound(body, a, b), eps, 2.0 * eps).has_value();
}

void arc_swept_box(const Body& body, const Pose& a, const Pose& b, Vec2& lo, Vec2& hi) {
  const double grow = arc_bulge(a, b) + body.bounding_radius();
  lo = a.p.cwiseMin(b.p).array() - grow;
  hi = a.p.cwiseMax(b.p).array() + grow;
}

bool arc_motion_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& a,
                      const Pose& b, bool with_bounds) {
  if (!finite(a) || !finite(b)) return false;
  const auto clear_at = [&](const Pose& q) {
    if (body.is_disk()) {
      const double r = body.radius();
      const Rect& bd = map.bounds;
      if (with_bounds && (q.p.x() - bd.min.x() < r || bd.max.x() - q.p.x() < r || q.p.y() - bd.min.y() < r ||
                          bd.max.y() - q.p.y() < r))
        return false;
      return std::all_of(candidates.begin(), candidates.end(),
                         [&](int i) { return map.obstacles[static_cast<std::size_t>(i)].distance(q.p) > r; });
    }
    const std::vector<Vec2> outline = body.outline(q.p, q.theta);
    if (with_bounds && !inside(outline, map.bounds)) return false;
    return std::none_of(candidates.begin(), candidates.end(),
                        [&](int i) { return touches(outline, map.obstacles[static_cast<std::size_t>(i)]); });
  };
  if (!clear_at(a) || !clear_at(b)) return false;
  Vec2 lo;
  Vec2 hi;
  arc_swept_box(body, a, b, lo, hi);
  const std::vector<Rounded> fixed = fixed_sets(map, candidates, body, lo, hi, with_bounds);
  if (fixed.empty()) return true;
  const double eps = kShapedClearance * body.bounding_radius();
  // The exact distance to each obstacle at the pose on the arc. No point of
  // the body moves more than (arc length + |turn| R) per unit of s, so neither
  // does the distance to a fixed set shrink faster.
  const auto distance = [&](double s) { return fixed_distance(body, arc_pose(a, b, s), fixed); };
  return !advance(distance, arc_motion_bound(body, a, b), eps, 2.0 * eps).has_value();
}

}  // namespace cecbs::detail
