#pragma once
// Exact agent-agent conflicts between timed trajectories (core/trajectory.hpp).
// Between the merged breakpoints of two trajectories the relative motion is
// linear, so each piece is solved in closed form (relative_motion.hpp). The
// parked-at-goal rule (or, with AtGoal::Vanish, leaving the map on arrival) and
// the before-start rule are included. Time runs over [0, +infinity).

#include <optional>
#include <vector>

#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs {

enum class AtGoal { Park, Vanish };

struct Conflict {
  int agent_i = -1;
  int agent_j = -1;
  double t_enter = 0.0;  // first time |p_i - p_j| < r_i + r_j
  double t_exit = 0.0;   // end of that overlap (may be +infinity when both park)
  Vec2 pos_i{0.0, 0.0};  // positions at t_enter
  Vec2 pos_j{0.0, 0.0};
};

// First conflict of two agents (agent_i/agent_j set to 0 and 1), or nullopt.
//  - Overlap is strict: |p_a(t) - p_b(t)| < r_a + r_b; touching is no conflict.
//  - t_enter is the start of the earliest overlap in [0, +inf): the distance
//    equals r_a + r_b there, unless the bodies already overlap at t = 0
//    (t_enter = 0). t_exit is where that overlap ends; it may span several
//    breakpoints, is +inf when both end parked overlapping (AtGoal::Park) and
//    at most min(end times) with AtGoal::Vanish, where an agent is gone after
//    its last time (if one's last time is < 0 there is no conflict; if it is
//    0, only the instant t = 0 is checked and t_enter = t_exit = 0).
//  - pos_i / pos_j are a's / b's positions at t_enter.
//  - Exact: linear_overlap on each piece between merged breakpoints, no sampling.
// Trajectories must be well formed (Trajectory::check()); zero-duration
// segments and waits are fine. Throws std::invalid_argument for an empty
// trajectory or a radius that is negative or not finite.
std::optional<Conflict> first_conflict(const Trajectory& a, double r_a, const Trajectory& b, double r_b,
                                       AtGoal at_goal = AtGoal::Park);

// First conflict of two agents with bodies of any shape, their headings from
// TimedPoint::theta (ignored for disks), under the same rules (before start,
// parked or vanished at the goal). Two disks: exactly the overload above with
// their radii. Otherwise, on each merged piece (both poses linear in time)
// whose bounding circles come within reach of each other, first_contact
// (shaped_motion.hpp) gives t_enter: the first time found with body distance
// <= 2 eps (eps = kShapedClearance (R_a + R_b), R the bounding radii), the
// distance staying >= eps before it. t_exit is conservative: the end of the
// overlap of the two bounding circles (radii grown by 2 eps) that contains
// t_enter, not the end of the bodies' contact. pos_i / pos_j as above.
// A car's schedule (either trajectory follows arcs, trajectory.hpp): t_enter
// from first_schedule_contact (shaped_motion.hpp) along the arcs, and t_exit
// the most conservative, +infinity (AtGoal::Park) or the earlier end time.
// Throws std::invalid_argument for an empty trajectory.
std::optional<Conflict> first_conflict(const Trajectory& a, const Body& body_a, const Trajectory& b,
                                       const Body& body_b, AtGoal at_goal = AtGoal::Park);

}  // namespace cecbs
