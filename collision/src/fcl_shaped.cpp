#include "fcl_shaped.hpp"

#include <fcl/math/motion/interp_motion.h>
#include <fcl/narrowphase/continuous_collision.h>

#include <algorithm>
#include <cmath>

#include "fcl_settings.hpp"
#include "shaped_world.hpp"

namespace cecbs::detail {

namespace {

using InterpMotion = fcl::InterpMotion<double>;

// InterpMotion with its reference point given (the two-transform constructor
// leaves it uninitialized, and the one with transforms and a point skips the
// velocities): the body frame's origin, so the reference point moves
// linearly and the body turns about it, as cecbs's poses do.
InterpMotion motion(const fcl::Transform3d& from, const fcl::Transform3d& to) {
  return InterpMotion(from.linear(), from.translation(), to.linear(), to.translation(),
                      fcl::Vector3d::Zero());
}

bool piece_hits(const fcl::Convexd& prism, const Pose& a, const Pose& b,
                const fcl::CollisionGeometryd& obstacle, const fcl::Transform3d& obstacle_pose,
                const fcl::ContinuousCollisionRequestd& request) {
  const InterpMotion body_motion = motion(fcl_pose(a.p, a.theta), fcl_pose(b.p, b.theta));
  const InterpMotion obstacle_motion = motion(obstacle_pose, obstacle_pose);
  fcl::ContinuousCollisionResultd result;
  fcl::continuousCollide(&prism, &body_motion, &obstacle, &obstacle_motion, request, result);
  return result.is_collide;
}

}  // namespace

bool fcl_polygon_motion_clear(const Map& map, const std::vector<int>& candidates, const Body& body,
                              const Pose& a, const Pose& b, double thickness) {
  // The exact end checks and the slabs come from the default method: with no
  // candidates it checks only what FCL is not asked here.
  if (!polygon_motion_clear(map, {}, body, a, b, true)) return false;
  const std::shared_ptr<fcl::Convexd> prism = fcl_prism(body.vertices(), thickness);
  const fcl::ContinuousCollisionRequestd request = fcl_shaped_ccd_request();
  const int pieces =
      std::max(1, static_cast<int>(std::ceil(std::abs(b.theta - a.theta) / kFclMaxTurnPerPiece)));
  for (int i : candidates) {
    const Obstacle& o = map.obstacles[static_cast<std::size_t>(i)];
    const std::shared_ptr<fcl::CollisionGeometryd> shape = fcl_obstacle(o, thickness);
    const fcl::Transform3d pose = fcl_obstacle_pose(o);
    for (int k = 0; k < pieces; ++k) {
      const Pose from = interpolate(a, b, static_cast<double>(k) / pieces);
      const Pose to = interpolate(a, b, static_cast<double>(k + 1) / pieces);
      if (piece_hits(*prism, from, to, *shape, pose, request)) return false;
    }
  }
  return true;
}

}  // namespace cecbs::detail
