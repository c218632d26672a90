#pragma once
// Bodies of any shape (core/body.hpp) at a pose and moving between two poses,
// the motion model of every shaped check: over s in [0, 1] the reference point
// moves linearly, p(s) = p_a + s (p_b - p_a), and so does the heading,
// theta(s) = theta_a + s (theta_b - theta_a) (theta_b - theta_a may be any
// value: a turn of 3 pi turns one and a half times; p_a == p_b is a turn in
// place). Disks ignore theta.
//
// Where a closed form exists it is used: two disks (relative_motion.hpp); a
// polygon that only translates sweeps the convex hull of its two end outlines,
// exactly; a polygon that turns in place against a fixed one (an obstacle)
// first touches it where a vertex on its arc meets an edge (collision/src/
// shaped_world.hpp). Everything else (a polygon that turns while it moves, two
// bodies of which one is a polygon) runs conservative advancement written here with a motion bound that
// holds by construction (shaped_advance.hpp): no point of a body at pose s
// moves more than (|p_b - p_a| + |theta_b - theta_a| bounding_radius) |s' - s|
// by s', so a distance d at s cannot fall below d - L |s' - s| (L the sum of
// both bodies' bounds). Each step goes to where that bound reaches the
// clearance below, so no contact is ever stepped over.
//
// Tolerance: a motion is called in contact where the exact 2D distance
// (core/convex_polygon.hpp) is <= 2 eps, and a motion reported clear keeps a
// distance >= eps throughout, with eps = kShapedClearance * (the bounding
// radius of the body, or the sum of both bodies' bounding radii for a pair).
// Between the two thresholds either answer may come back. Advancement gives up
// after kShapedMaxSteps steps (a body sliding along an obstacle just beyond
// 2 eps for a long way) and then answers "contact" at the current time: the
// safe side, never "clear".
//
// FCL's own conservative advancement (Narrowphase::Fcl, collision/src/fcl_settings.hpp)
// serves as a cross-check of this one (test_shaped_motion.cpp compares both with dense
// sampling); why it is not the default is written in fcl_settings.cpp.

#include <optional>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs {

// eps of the contract above, relative to the bounding radius.
inline constexpr double kShapedClearance = 1e-7;
// Advancement steps before giving up (answering contact).
inline constexpr int kShapedMaxSteps = 100000;

// The pose at s in [0, 1] of the linear motion from a to b.
Pose interpolate(const Pose& a, const Pose& b, double s);

// Two bodies moving linearly (position and heading) over [t0, t1] from their
// 0-poses to their 1-poses: the first time of contact, or nullopt. Disks with
// disks: exact, the first time the distance of the centres is < r_i + r_j
// (touching is no contact, as in first_conflict). Otherwise: the first time
// found with distance <= 2 eps (eps = kShapedClearance (R_i + R_j)), and
// before it the distance stays >= eps; nullopt means >= eps throughout.
// t0 == t1 checks the instant t0. Throws std::invalid_argument for t0 > t1 or
// non-finite times or poses.
std::optional<double> first_contact(const Body& body_i, const Pose& i0, const Pose& i1, const Body& body_j,
                                    const Pose& j0, const Pose& j1, double t0, double t1);

// Two bodies on their schedules, either kind (straight segments or a car's
// arcs, trajectory.hpp), from t = 0: the first time of contact, or nullopt.
// Between the merged breakpoints of both schedules each body is on one
// segment (or parked at its last point; with AtGoal::Vanish gone after it),
// where conservative advancement in time runs with the bound (segment length
// + |turn| bounding radius) / duration per body; contact and clearance as in
// first_contact (eps = kShapedClearance (R_i + R_j)), for disks too. The
// schedules must be well formed (Trajectory::check()) and start at the same
// time or later than 0.
std::optional<double> first_schedule_contact(const Body& body_i, const Trajectory& ti, const Body& body_j,
                                             const Trajectory& tj, AtGoal at_goal = AtGoal::Park);

}  // namespace cecbs
