#pragma once
// An independent reference for the shape tests of the planning modules: the
// signed separation of two bodies at fixed poses, from their outlines alone
// (no FCL, nothing of the collision module). > 0: apart by at least that much
// along some axis; < 0: overlapping. Exact for two disks; for polygons the
// separating-axis value (the largest gap over the edge normals, which is <= the
// true distance when apart and equals minus the penetration depth along the
// best normal when overlapping); a disk against a polygon uses the signed
// distance of its centre to the polygon minus its radius.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"

namespace cecbs::test {

// Largest gap between convex counter-clockwise polygons P and Q along the
// outward normals of P's edges.
inline double edge_gap(const std::vector<Vec2>& P, const std::vector<Vec2>& Q) {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec2 a = P[i];
    const Vec2 e = P[(i + 1) % P.size()] - a;
    const Vec2 n = Vec2(e.y(), -e.x()).normalized();
    double lo = std::numeric_limits<double>::infinity();
    for (const Vec2& q : Q) lo = std::min(lo, (q - a).dot(n));
    best = std::max(best, lo);
  }
  return best;
}

// Signed distance from point c to the convex polygon P (negative inside).
inline double signed_distance(const Vec2& c, const std::vector<Vec2>& P) {
  double d = std::numeric_limits<double>::infinity();
  double inside_depth = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec2 a = P[i];
    const Vec2 b = P[(i + 1) % P.size()];
    const Vec2 e = b - a;
    const double side = e.x() * (c.y() - a.y()) - e.y() * (c.x() - a.x());
    if (side < 0.0) inside = false;
    inside_depth = std::min(inside_depth, side / e.norm());
    d = std::min(d, point_segment_distance(c, a, b));
  }
  return inside ? -inside_depth : d;
}

inline double separation(const Body& a, const Vec2& pa, double ha, const Body& b, const Vec2& pb, double hb) {
  if (a.is_disk() && b.is_disk()) return (pa - pb).norm() - a.radius() - b.radius();
  if (a.is_disk()) return signed_distance(pa, b.outline(pb, hb)) - a.radius();
  if (b.is_disk()) return signed_distance(pb, a.outline(pa, ha)) - b.radius();
  const std::vector<Vec2> P = a.outline(pa, ha);
  const std::vector<Vec2> Q = b.outline(pb, hb);
  return std::max(edge_gap(P, Q), edge_gap(Q, P));
}

// Signed separation of a body from the closed rectangle R, as above.
inline double separation(const Body& a, const Vec2& pa, double ha, const Rect& r) {
  const std::vector<Vec2> R{r.min, {r.max.x(), r.min.y()}, r.max, {r.min.x(), r.max.y()}};
  if (a.is_disk()) return signed_distance(pa, R) - a.radius();
  const std::vector<Vec2> P = a.outline(pa, ha);
  return std::max(edge_gap(P, R), edge_gap(R, P));
}

}  // namespace cecbs::test
