#pragma once
// The rigid body of an agent: a disk, or a convex polygon given in the body
// frame. The body frame's origin is the agent's reference point (the point its
// trajectory moves); its x axis points along the heading theta [rad], so at pose
// (p, theta) a body-frame vertex v is at p + R(theta) v.
//
// Broadphases need only bounding_radius(); lower bounds and reachability use
// inscribed_radius(); exact checks use radius() (disks) or vertices() (polygons).

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

// A motion shorter than this multiple of the body's covering radius has no
// direction that a tangent heading must follow: the heading rule of the plan
// validator (plan_validator.hpp) skips such segments, and the tangent sampling
// of a smoothed curve (smoothing/arc_length.hpp) stops splitting below half of
// it. Relative to the body, so that one scene planned at any scale meets the
// same rule.
inline constexpr double kUndirectedChordRadii = 1e-9;

class Body {
 public:
  enum class Kind { Disk, Polygon };

  // A disk of the given radius centred on the reference point.
  // Throws std::invalid_argument unless radius is finite and > 0.
  static Body disk(double radius);
  // A centred rectangle, `length` along the body x axis, `width` along y: the
  // polygon (+-length/2, +-width/2). Throws std::invalid_argument unless both
  // are finite and > 0 (the message names which).
  static Body box(double length, double width);
  // A convex polygon, vertices counter-clockwise in the body frame, the
  // reference point (0, 0) strictly inside. Throws std::invalid_argument, naming
  // the problem and the vertex (0-based), for: fewer than 3 vertices; a
  // non-finite vertex; two consecutive vertices that coincide; three consecutive
  // vertices that are collinear; clockwise order; a non-convex vertex; a
  // self-intersecting (winding more than once) outline; (0, 0) on or outside an
  // edge. Collinear means |cross| <= 1e-12 |e_prev| |e_next| (relative, so any
  // length unit works).
  static Body polygon(std::vector<Vec2> vertices);

  Kind kind() const { return kind_; }
  bool is_disk() const { return kind_ == Kind::Disk; }
  bool is_polygon() const { return kind_ == Kind::Polygon; }
  // Radius of the disk. Throws std::logic_error for polygons.
  double radius() const;
  // Vertices of the polygon (body frame, counter-clockwise). Throws
  // std::logic_error for disks.
  const std::vector<Vec2>& vertices() const;
  // Radius of the smallest circle about the reference point that contains the
  // body (a disk: its radius; a polygon: its farthest vertex).
  double bounding_radius() const { return bounding_radius_; }
  // Radius of the largest circle about the reference point inside the body (a
  // disk: its radius; a polygon: the distance to its nearest edge line).
  double inscribed_radius() const { return inscribed_radius_; }
  // The body grown by `margin` (finite, >= 0; else std::invalid_argument). A
  // disk: radius + margin. A polygon: every edge moved out by margin along its
  // normal and the neighbouring edges extended to meet (mitered corners), which
  // contains the exact Minkowski sum with a disk of radius margin (each corner
  // of the sum is a circular arc inside the miter). margin 0 gives *this.
  Body inflated(double margin) const;
  // World-frame outline of the body at pose (p, theta): a polygon's vertices
  // p + R(theta) v, counter-clockwise; for a disk, the 32-gon circumscribing it
  // (its edges touch the circle, so the outline contains the disk).
  std::vector<Vec2> outline(const Vec2& p, double theta) const;
  // "disk(r=5)" or "polygon(4 vertices, r_bound=.., r_in=..)".
  std::string describe() const;

  friend bool operator==(const Body&, const Body&) = default;

 private:
  Body(Kind kind, double bounding_radius, double inscribed_radius, std::vector<Vec2> vertices)
      : kind_(kind),
        bounding_radius_(bounding_radius),
        inscribed_radius_(inscribed_radius),
        vertices_(std::move(vertices)) {}
  Kind kind_;
  double bounding_radius_;
  double inscribed_radius_;
  std::vector<Vec2> vertices_;  // empty for disks
};

}  // namespace cecbs
