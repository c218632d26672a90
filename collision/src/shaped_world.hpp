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
// touching none of map.obstacles[i], i in `candidates`.
bool polygon_pose_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& q);

// The polygon `body` moving a -> b: see CollisionWorld::motion_clear. Without
// `with_bounds` only the candidates are checked (the validator uses this to
// name the obstacle of a contact).
bool polygon_motion_clear(const Map& map, const std::vector<int>& candidates, const Body& body, const Pose& a,
                          const Pose& b, bool with_bounds = true);

}  // namespace cecbs::detail
