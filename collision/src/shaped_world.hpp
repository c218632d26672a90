#pragma once
// Private to cecbs_collision: the polygon-body checks of CollisionWorld
// (pose_clear, motion_clear) against the obstacles the broadphase passed on.
// Contract in collision_world.hpp, method in shaped_motion.hpp.

#include <vector>

#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs::detail {

// The box that holds the body wherever it is on the motion a -> b (the
// segment's box grown by the bounding radius), as [lo, hi].
void swept_box(const Body& body, const Pose& a, const Pose& b, Vec2& lo, Vec2& hi);

// The polygon `body` at pose q: inside map.bounds (touching allowed) and
// touching none of map.obstacles[i], i in `candidates` (any shape).
bool polygon_pose_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& q);

// The least distance from the arc of the circle about c of radius rho that
// starts at angle phi0 and turns by dphi (either way; |dphi| >= 2 pi is the
// whole circle) to the segment [s0, s1]. Exact up to rounding.
double arc_segment_distance(const Vec2& c, double rho, double phi0, double dphi, const Vec2& s0,
                            const Vec2& s1);

// The least distance between the convex polygon `outline`, turning by dtheta
// about `pivot`, and the convex polygon `other` (one vertex: a point, as for
// a circle's centre) over the turn (0 if they overlap at some angle). Exact
// up to rounding.
double turn_distance(const std::vector<Vec2>& outline, const Vec2& pivot, double dtheta,
                     const std::vector<Vec2>& other);

// The polygon `body` moving a -> b: see CollisionWorld::motion_clear. Without
// `with_bounds` only the candidates are checked (the validator uses this to
// name the obstacle of a contact).
bool polygon_motion_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& a,
                          const Pose& b, bool with_bounds = true);

// The box that holds the body wherever it is on the car's arc a -> b
// (kinematics.hpp): the chord's box grown by the arc's sagitta and the
// bounding radius.
void arc_swept_box(const Body& body, const Pose& a, const Pose& b, Vec2& lo, Vec2& hi);

// Any `body` (disk or polygon) driven along the car's arc a -> b (heading
// turning, a.theta != b.theta): see CollisionWorld::arc_motion_clear.
bool arc_motion_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& a,
                      const Pose& b, bool with_bounds = true);

}  // namespace cecbs::detail
