#pragma once
// Plane geometry on Eigen: points, axis-aligned rectangles, segment helpers.
// Units: any consistent length unit.

#include <Eigen/Core>

namespace cecbs {

using Vec2 = Eigen::Vector2d;

// Axis-aligned rectangle [min.x, max.x] x [min.y, max.y]; min <= max componentwise.
struct Rect {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};

  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }
  double area() const { return width() * height(); }
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  // Nearest point of the (closed) rectangle to p.
  Vec2 clamp(const Vec2& p) const { return p.cwiseMax(min).cwiseMin(max); }
  // Euclidean distance from p to the rectangle (0 inside).
  double distance(const Vec2& p) const { return (p - clamp(p)).norm(); }
};

// A body's placement: its reference point and heading [rad, counter-clockwise
// from +x].
struct Pose {
  Vec2 p{0.0, 0.0};
  double theta = 0.0;
};

// |a - b| for two angles [rad], reduced to [0, pi]: how far apart two
// headings or directions are, whichever way round.
double angle_between(double a, double b);

// z component of the 3D cross product (u, 0) x (v, 0): > 0 when v lies
// counter-clockwise of u.
inline double cross(const Vec2& u, const Vec2& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// Closest point to p on segment [a, b] (a == b allowed).
Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b);

// Distance between point p and segment [a, b].
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);

// True iff the closed segment [a, b] (a == b allowed) and the closed rectangle
// share a point; grazing an edge or a corner counts. Liang-Barsky clipping: the
// segment a + t (b - a), t in [0, 1], is clipped against the slab
// min[k] <= x_k <= max[k] of each axis, and it meets the rectangle iff the
// clipped interval [t0, t1] stays non-empty. Exact but for the rounding of the
// two divisions per axis.
bool segment_intersects_rect(const Vec2& a, const Vec2& b, const Rect& rect);

// Minimum distance between segments [a0, a1] and [b0, b1] (0 if they intersect).
double segment_segment_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

// Interior angle at vertex b of the polyline a-b-c, in degrees: 180 = straight on,
// 0 = full reversal. Computed via the dot product as in the CE-CBS paper:
// theta = acos(v.w / (|v||w|)) with v = a - b, w = c - b. Degenerate (zero-length)
// legs give 180.
double interior_angle_deg(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace cecbs
