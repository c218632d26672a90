#pragma once
// How CE-CBS turns a conflict into the two constraints of its children: in one
// child agent i must keep clear of agent j's body, in the other j of i's.
//
// For a conflict over [t_enter, t_exit] and an unsafe margin m >= 0 [time
// units], the constraint on agent `agent` against `other` is:
//   t_from = max(0, t_enter - m),  t_to = t_exit + m,  radius = r_agent + r_other,
//   path   = other's trajectory over [t_from, min(t_to, other's arrival)]
// with AtGoal::Park: if t_to reaches the other's arrival, the other stands at
// its goal from then on for ever, so t_to = +infinity (the constraint path ends
// at the goal and holds it); with AtGoal::Vanish the window ends at the other's
// arrival, when it leaves the map. The margin widens the window on both sides so
// that the replanned agent is not met again just before or after it (see
// HighLevelSettings::unsafe_margin).

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs {

// The part of `trajectory` over [t_from, t_to]: the points strictly inside plus
// the interpolated end points (position and heading) (t_to = +infinity or beyond the end: up to the last
// point). A window outside the trajectory's times gives the single point it is
// at then (position_at). Throws std::invalid_argument on an empty trajectory, a
// NaN bound or t_from > t_to.
Trajectory trajectory_piece(const Trajectory& trajectory, double t_from, double t_to);

// The constraint on `agent` (radius r_agent) to keep clear of `other` (radius
// r_other, trajectory other_traj) around the conflict interval [t_enter, t_exit],
// as in the header comment. Throws std::invalid_argument on a negative or NaN
// margin, t_exit < t_enter, or an empty trajectory.
Constraint constraint_for(int agent, double r_agent, int other, double r_other, const Trajectory& other_traj,
                          double t_enter, double t_exit, double unsafe_margin, AtGoal at_goal);

// The same with the agents' bodies: radius = the sum of their bounding
// radii, and Constraint::body = body_other, so that the constraint forbids the
// other's moving body itself whenever either body is not a disk (two disks are
// checked with the radius, exactly as above). For shaped agents t_exit is the
// conflict's conservative end (the end of the bounding circles' overlap).
Constraint constraint_for(int agent, const Body& body_agent, int other, const Body& body_other,
                          const Trajectory& other_traj, double t_enter, double t_exit, double unsafe_margin,
                          AtGoal at_goal);

// The constraint on `agent` to keep clear of `other`'s body along the whole of
// other_traj: constraint_for over [start, arrival] with no margin, so with
// AtGoal::Park the window is [start, +infinity) (the other stays parked at its
// goal), with AtGoal::Vanish it ends at the arrival: one other agent's plan as
// a constraint (the solvers plan against many through MovingBodies). Throws
// std::invalid_argument on an empty trajectory.
Constraint trajectory_constraint(int agent, const Body& body_agent, int other, const Body& body_other,
                                 const Trajectory& other_traj, AtGoal at_goal);

// Minimum distance between the centres of two trajectories over [t0, t1]
// (exact: closed form between merged breakpoints; t1 may be +infinity). Throws
// std::invalid_argument on an empty trajectory or a bad window.
double min_distance(const Trajectory& a, const Trajectory& b, double t0, double t1);

// The relaxed constraint that replaces constraint_for's when the agent cannot
// keep clear of the other's body (HighLevelSettings::relax_on_failure): agent
// `agent` must move away from its OWN trajectory of the parent node, by
//   radius = (r_agent + r_other - d_min) / 2 + kRelaxSlack * (r_agent + r_other),
// over the same widened window [t_enter - m, t_exit + m] (ended at the agent's
// own arrival: its goal is never forbidden for ever), where d_min is the
// closest approach of the two trajectories during the conflict.
// Why: at the moment of closest approach, any conflict-free pair of positions
// is r_agent + r_other apart, so (triangle inequality) at least one of the two
// agents is at least (r_agent + r_other - d_min) / 2 away from where it was.
// Two agents meeting head-on in a corridor that fits them side by side only
// when both step aside satisfy this, while neither can keep a whole
// r_agent + r_other from the other's centred path. The slack keeps successive
// relaxed steps from shrinking geometrically.
// Throws std::invalid_argument on a negative or NaN margin, t_exit < t_enter,
// or an empty trajectory. The relaxed constraint has no body: for shaped
// agents too it keeps the reference point away from its old path, with r_agent
// and r_other their bounding radii.
inline constexpr double kRelaxSlack = 0.05;
Constraint relaxed_constraint_for(int agent, double r_agent, const Trajectory& own_traj, int other,
                                  double r_other, const Trajectory& other_traj, double t_enter, double t_exit,
                                  double unsafe_margin);

}  // namespace cecbs
