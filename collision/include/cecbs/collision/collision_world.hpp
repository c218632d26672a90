#pragma once
// The static world: the map's bounds and obstacles, with FCL's
// DynamicAABBTreeCollisionManager as the broadphase (see collision/src/fcl_settings.hpp for
// the pinned FCL settings). "Clear" means the body neither touches nor overlaps
// any (closed) obstacle (a box, circle or convex polygon, core/obstacle.hpp)
// and stays inside the bounds; touching counts as a collision. Disk and
// swept-disk (capsule) queries use an exact closed-form narrowphase for every
// shape (disk_box.hpp for boxes, disk_obstacle.hpp for the others),
// property-tested against FCL and dense sampling.
//
// For a disk body of radius r and a segment [a, b] (a == b: the disk at a):
//   segment_clear  <=>  both end disks inside the bounds  and
//                       dist([a, b], O) > r for every obstacle O.
//
// Variants (CollisionWorldOptions), for benchmarks and cross-checks; all give
// the same answers up to the narrowphase's accuracy:
//   - narrowphase: the exact closed form (default) or FCL's own collide and
//     distance of the capsule/sphere against the obstacle's FCL shape (box,
//     cylinder or convex prism; GJK, see fcl_settings.cpp for its accuracy);
//   - broadphase: FCL's AABB tree; a plain loop over the obstacles with a
//     bounding-box reject; or a uniform grid of the obstacles' bounding boxes (rect_grid.hpp;
//     clearance() then uses FCL's tree: the grid does not bound a nearest
//     search). Auto (default) takes the loop for maps of at most
//     kBruteForceMaxObstacles obstacles, where testing every bounding box costs
//     less than walking FCL's tree, and FCL's tree for every larger map.
//
// Bodies: the point and segment queries use body.radius(), which throws
// std::logic_error for a polygon; pose_clear and motion_clear take any body.
// Non-finite points (poses) are never clear; clearance() and
// first_obstacle_hit() throw std::invalid_argument for them.
//
// Polygon bodies (pose_clear, motion_clear; the method in shaped_motion.hpp):
//   - at a pose and on a translation (equal headings): exact. The outline (at
//     both ends) lies in the closed bounds, and the outline (the convex hull
//     of both end outlines, which a translating convex body sweeps) touches
//     no obstacle (a polygon or box: convex_distance > 0; a circle of centre
//     c and radius R: convex_point_distance(outline, c) > R);
//   - turning: against the obstacles and four slabs that surround the bounds
//     (a body that starts inside leaves only through them); a turn in place
//     by the least distance over the turn in closed form (each vertex on its
//     arc against the other polygon's edges, both ways; a circle as its
//     centre's arc seen from the body, minus R), a turn while moving by
//     conservative advancement on the exact distance (to a circle:
//     convex_point_distance - R), which shrinks no faster than the body's
//     fastest point moves. First, a motion whose capsule of the
//     bounding radius (grown by 1e-4 of it) is inside the bounds and clear of
//     every obstacle is clear at once. "Clear" then means: the end outlines
//     are inside the bounds and the body keeps a distance >= eps =
//     kShapedClearance * bounding_radius from every obstacle and from outside
//     the bounds throughout; a motion that comes within 2 eps of either is
//     not clear (in between, either).
//     So a turning body may not touch the boundary from inside, which a
//     translating one (and a disk) may.
//   The candidates are the obstacles that the box of the swept bounding
//   circle reaches, found by the broadphase in use. With Narrowphase::Fcl,
//   motion_clear hands the obstacles to FCL's own conservative advancement
//   instead (fcl_settings.cpp: its clearance is 1e-4 of the motion, set
//   inside FCL), for cross-checks; pose_clear stays exact.
//
// Thread safety: all queries are const and may run concurrently. A moved-from
// world may only be destroyed or assigned to.

#include <memory>
#include <optional>

#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs {

enum class Narrowphase { ClosedForm, Fcl };
enum class Broadphase { Auto, FclTree, BruteForce, Grid };

struct CollisionWorldOptions {
  Narrowphase narrowphase = Narrowphase::ClosedForm;
  Broadphase broadphase = Broadphase::Auto;
};

class CollisionWorld {
 public:
  // Auto picks BruteForce up to this many obstacles, FclTree above.
  static constexpr int kBruteForceMaxObstacles = 32;

  // Throws std::invalid_argument, naming the rectangle and its coordinates, if
  // the bounds or a box obstacle has a non-finite coordinate or min > max
  // (circles and polygons are valid by construction). Every variant supports
  // every obstacle shape.
  explicit CollisionWorld(const Map& map, CollisionWorldOptions options = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  const Map& map() const;
  const CollisionWorldOptions& options() const;
  // The broadphase in use (Auto resolved).
  Broadphase broadphase() const;

  // The body at p is inside the bounds (boundary contact allowed).
  bool inside_bounds(const Body& body, const Vec2& p) const;
  // The body at p is inside the bounds and touches no obstacle.
  bool point_clear(const Body& body, const Vec2& p) const;
  // The body swept along segment [a, b] (for a disk: a capsule) is inside the
  // bounds and touches no obstacle.
  bool segment_clear(const Body& body, const Vec2& a, const Vec2& b) const;
  // Distance from the swept body to the nearest obstacle (0 when touching or
  // overlapping; +infinity with no obstacles). Bounds are not included.
  double clearance(const Body& body, const Vec2& a, const Vec2& b) const;
  // Index (into map().obstacles) of an obstacle the swept body touches, if any
  // (for diagnostics); the lowest such index, whatever the variant.
  std::optional<int> first_obstacle_hit(const Body& body, const Vec2& a, const Vec2& b) const;

  // Any body at pose q: a disk as point_clear(body, q.p); a polygon as above.
  bool pose_clear(const Body& body, const Pose& q) const;
  // Any body moving from pose a to pose b, position and heading interpolated
  // linearly (interpolate() in shaped_motion.hpp; b.theta - a.theta may be
  // any value, a.p == b.p turns in place): a disk as segment_clear(body, a.p,
  // b.p), exact; a polygon as above.
  bool motion_clear(const Body& body, const Pose& a, const Pose& b) const;
  // A car's motion from pose a to pose b (any body): along the arc of
  // arc_pose (kinematics.hpp), the heading turning with it. Equal headings are
  // a straight translation, motion_clear exactly. A turning arc runs the
  // conservative advancement of the polygon bodies above, for a disk too, with
  // the bound arc length + |b.theta - a.theta| * bounding radius, and "clear"
  // in the same sense (distance >= eps throughout, from the obstacles and from
  // outside the bounds).
  bool arc_motion_clear(const Body& body, const Pose& a, const Pose& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cecbs
