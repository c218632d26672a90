#pragma once
// Every FCL setting cecbs uses, pinned in this one place with the reason next to
// it (fcl_settings.cpp), and the one embedding of the 2D world into FCL's 3D one.
//
// Internal to collision/: FCL is a PRIVATE dependency of cecbs_collision, so only
// collision/ sources and the collision tests and benchmarks include this header.
// Everybody else asks CollisionWorld, whose header names no FCL type.
//
// The 2D -> 3D embedding:
//   - an obstacle rectangle is an fcl::Box of the rectangle's width and height
//     and some z thickness (fcl_box_thickness), centred at z = 0, unrotated;
//     an obstacle circle an fcl::Cylinder of its radius and that thickness
//     about the z axis through its centre; an obstacle polygon an fcl::Convex
//     prism of that thickness (fcl_prism);
//   - a disk of radius r at p is an fcl::Sphere at (p, 0);
//   - a convex polygon body is an fcl::Convex prism (fcl_prism), posed by
//     fcl_pose at (p, theta);
//   - a disk swept along [a, b], a != b, is an fcl::Capsule of radius r and
//     length |b - a| centred at ((a + b) / 2, 0), rotated so that its local z
//     axis (FCL's capsule axis) lies along b - a.
// Every shape meets the plane z = 0 in exactly its 2D shape and the closest
// points of two such shapes can be taken in that plane, so FCL's 3D distances and
// collisions are the 2D ones.

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/continuous_collision_request.h>
#include <fcl/narrowphase/distance_request.h>

#include <memory>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/obstacle.hpp"

namespace cecbs {

// Request for boolean fcl::collide (yes/no questions).
fcl::CollisionRequestd fcl_collision_request();
// Request for fcl::distance between convex shapes (unsigned distance; FCL
// reports a negative value when the shapes overlap).
fcl::DistanceRequestd fcl_distance_request();
// Request for fcl::continuousCollide of a translating shape.
fcl::ContinuousCollisionRequestd fcl_continuous_collision_request();
// Request for fcl::continuousCollide of a polygon prism that translates and
// turns (CollisionWorld's FCL narrowphase for polygons; see fcl_settings.cpp
// for what FCL 0.7 does with it and why it is not the default).
fcl::ContinuousCollisionRequestd fcl_shaped_ccd_request();
// FCL's InterpMotion takes the relative rotation as an angle in [0, pi]: a
// turn is handed to it in pieces of at most this many radians.
inline constexpr double kFclMaxTurnPerPiece = 1.5707963267948966;  // pi / 2

// z thickness of the obstacle boxes of a world whose largest extent (width or
// height of its bounds) is `map_extent`. Returns a positive finite value for any
// input (1 when map_extent is not finite and > 0).
double fcl_box_thickness(double map_extent);

// The box of `rect` (thickness > 0) and its pose (translation to the centre).
fcl::Boxd fcl_box(const Rect& rect, double thickness);
fcl::Transform3d fcl_box_pose(const Rect& rect);

// The obstacle's shape of the embedding above (thickness > 0) and its pose: a
// box exactly fcl_box and fcl_box_pose; a polygon's prism is built about the
// centre of its bounding box (GJK is better conditioned near the origin).
std::shared_ptr<fcl::CollisionGeometryd> fcl_obstacle(const Obstacle& obstacle, double thickness);
fcl::Transform3d fcl_obstacle_pose(const Obstacle& obstacle);

// A convex polygon (body frame, counter-clockwise) as an fcl::Convex prism
// from z = -thickness/2 to +thickness/2, faces outward; it meets z = 0 in the
// polygon, so its distances to the obstacle boxes are the 2D ones.
std::shared_ptr<fcl::Convexd> fcl_prism(const std::vector<Vec2>& vertices, double thickness);
// The rigid transform of a body frame at (p, theta): rotation about z.
fcl::Transform3d fcl_pose(const Vec2& p, double theta);

// A disk of radius r > 0 swept along [a, b]: the sphere (a == b) or the capsule
// of the embedding above, with its pose. For a == b the segment shape is unused.
struct FclSweptDisk {
  bool is_sphere = true;
  fcl::Sphered sphere{1.0};
  fcl::Capsuled capsule{1.0, 1.0};
  fcl::Transform3d pose = fcl::Transform3d::Identity();

  // The shape to hand to FCL (sphere or capsule, whichever applies).
  const fcl::CollisionGeometryd& geometry() const;
  fcl::CollisionGeometryd& geometry();
};
FclSweptDisk fcl_swept_disk(const Vec2& a, const Vec2& b, double r);

}  // namespace cecbs
