#pragma once
// Private to cecbs_collision: CollisionWorld::motion_clear for polygons with
// FCL's own conservative advancement (Narrowphase::Fcl, the cross-check
// variant; fcl_settings.cpp says what FCL does and why it is not the default).

#include <vector>

#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs::detail {

// As polygon_motion_clear (shaped_world.hpp) for the bounds (end outlines
// exactly, the slabs around them while turning); the obstacles by
// fcl::continuousCollide (fcl_shaped_ccd_request) of the body's prism against
// each candidate's FCL shape (fcl_obstacle: box, cylinder or prism), the
// motion cut into pieces that turn by at most kFclMaxTurnPerPiece.
// `thickness`: the z extent of the prism and the obstacles (fcl_box_thickness).
bool fcl_polygon_motion_clear(const Map& map, const std::vector<int>& candidates, const Body& body,
                              const Pose& a, const Pose& b, double thickness);

}  // namespace cecbs::detail
