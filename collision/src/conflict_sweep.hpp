#pragma once
// Private to cecbs_collision: the merged-breakpoint sweep behind first_conflict
// and ConflictDetector. Both call the same code on the same pieces, so the
// broadphase search reproduces the brute-force t_enter bit for bit.

#include <optional>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs::detail {

// The first overlap |p_a(t) - p_b(t)| < r found on the merged pieces
// [T_m, T_m+1] (breakpoints of a, of b, 0 and the horizon) that meet
// [t_from, t_until): the piece containing t_from and every later piece that
// starts before t_until. Its t_exit is followed past t_until. Pieces before
// t_from are not looked at, so the caller guarantees there is no overlap there
// (first_conflict passes 0, +inf). The horizon is +inf for AtGoal::Park and
// min(end times) for AtGoal::Vanish; with a horizon of exactly 0 the only
// instant t = 0 is checked. agent_i / agent_j are set to 0 / 1.
// Requires non-empty, well-formed trajectories (Trajectory::check()) and r >= 0.
std::optional<Conflict> sweep_first_conflict(const Trajectory& a, const Trajectory& b, double r,
                                             AtGoal at_goal, double t_from, double t_until);

// The bounding-circle distance within which two shaped bodies may be in
// contact: (R_a + R_b) (1 + 2 kShapedClearance).
double shaped_reach(const Body& body_a, const Body& body_b);

// The same sweep for bodies of any shape (first_conflict's shaped overload):
// the same pieces, the bounding circles within shaped_reach as the closed-form
// reject, first_contact inside. Same window rules as sweep_first_conflict.
std::optional<Conflict> sweep_first_contact(const Trajectory& a, const Body& body_a, const Trajectory& b,
                                            const Body& body_b, AtGoal at_goal, double t_from,
                                            double t_until);

}  // namespace cecbs::detail
