#pragma once
// Private to cecbs_lowlevel: the low level for a car (Agent::is_car(),
// core/kinematics.hpp), which LowLevelPlanner::plan hands every car to.
//
// One call:
//   1. a path through the obstacles (car_search.hpp: the direct curve, else
//      RRT* in (x, y, heading) with Dubins / Reeds-Shepp steering, budget
//      eta_max nodes), shortcut by single shortest curves;
//   2. its schedule at the agent's speed, the curves' pieces as arcs
//      (Trajectory::Segments::Arcs), starting exactly at the start pose and
//      ending exactly at the goal (and at its heading when one is given);
//   3. timed against the constraints and the moving bodies (car_timing.hpp):
//      with waits (Waiting::Allowed) by the earliest clear departures, else
//      checked as it is;
//   4. when 1 finds no path the budget doubles (up to min(eta_cap, 2 eta_max));
//      when 3 fails the search runs again with fresh samples, every second
//      time with the bodies parked for ever as static obstacles (a path
//      through a parked body can never be timed), up to
//      min(max_replans, kCarSearches) searches in all.
// The minimum-angle rule, the guide and the B-spline smoothing do not apply:
// car curves are tangent-continuous with bounded curvature already.
//
// Guarantee: a Solved result's trajectory starts at the start pose at t = 0,
// ends at the goal, follows the car's rules (curvature at most 1 /
// turning_radius, the heading the tangent or, with reverse, its opposite,
// direction changes only at stops, the speed at most the agent's along each
// arc) and keeps the body clear of the obstacles, the bounds, the constraints,
// the moving bodies and, parked at its goal, of them for ever. The body is
// inflated by max(safety margin, 4 kShapedClearance (R + R_max)), R_max the
// largest covering radius among the bodies it is checked against, so that the
// validator's contact threshold (2 kShapedClearance of both radii) is never
// reached. The same settings, inputs and rng state give the same result.

#include <vector>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/lowlevel/constraint.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"

namespace cecbs::car_detail {

// A map split for a car's static checks: its obstacles, checked with the body
// inflated by the margin, and its bounds, checked with the body itself on a
// straight drive (exact: a car parked against the bounds touches them, which
// the validator allows, and an inflated body there would stick out) and
// inflated while it turns (checked to a tolerance).
class CarWorlds {
 public:
  explicit CarWorlds(const CollisionWorld& world);
  // The map's bounds.
  const Rect& region() const { return bounds_.map().bounds; }
  // The arc motion from a to b (CollisionWorld::arc_motion_clear) is clear.
  bool clear(const Body& inflated, const Body& body, const Pose& a, const Pose& b) const {
    return obstacles_.arc_motion_clear(inflated, a, b) &&
           bounds_.arc_motion_clear(a.theta == b.theta ? body : inflated, a, b);
  }

 private:
  CollisionWorld obstacles_;  // the obstacles, in bounds far beyond any body's reach
  CollisionWorld bounds_;     // the bounds alone
};

// The most searches of one call: a search costs up to a second on a large map,
// and a path that fails its timing this often mostly has no timing at all.
inline constexpr std::size_t kCarSearches = 6;
// Piece checks the timing of one path may spend.
inline constexpr std::size_t kTimingChecks = 20000;

// `settings` resolved for the agent (LowLevelSettings::resolved). Throws
// std::invalid_argument for an agent that is not a car.
LowLevelResult plan_car(const CarWorlds& worlds, const LowLevelSettings& settings, AtGoal at_goal,
                        const Agent& agent, const std::vector<Constraint>& constraints,
                        const MovingBodies* others, int self, Rng& rng, const TerminationCondition& stop);

}  // namespace cecbs::car_detail
