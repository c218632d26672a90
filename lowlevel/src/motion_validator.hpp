#pragma once
// Validity of one agent's motion in space and time, as the low level sees it:
// static obstacles and bounds (CollisionWorld) and the agent's constraints
// (constraint.hpp), with time = arc length / speed (the agent never waits).
// All checks are exact. The body used is the agent's body inflated by the
// planner's safety margin, so plans keep a strictly positive clearance.
//
// Every constraint given applies to this agent: the caller passes the agent's
// own constraints (c.agent is not consulted; the validator has no agent index).
// Constraint disks are grown by the margin too (radius c.radius + margin) and
// prepared once (ConstraintIndex, sorted by t_from), so a check costs a few
// comparisons per constraint whose window or box is far from the motion.
// "Is the goal" (polyline and trajectory tails) means within 1e-9 * max(1, |goal|)
// of the agent's goal.
//
// A constraint whose path is a car's (arcs) is checked on chords of it within
// MovingBodies::kCarChordRadii of the other body's covering radius, with that
// body (or the disk's radius) grown by as much: the same way the moving bodies
// hold cars (moving_bodies.hpp), conservative by that tolerance.
//
// Other agents' plans (MovingBodies) are checked as the constraints
// trajectory_constraint would make of them, through their shared space-time
// index: exactly the same answers as those constraints given in the list,
// without preparing them per call. A validator prepares the checks of the
// bodies it meets as it meets them, so one validator is for one thread at a
// time (several validators may share one MovingBodies across threads).
//
// Shapes. A disk agent is checked exactly as above, with the disk
// formulas. An agent with a heading (Agent::has_heading()) has poses (p, theta):
//  - a raw segment [a, b] (segment_* and polyline_valid) translates with the
//    heading edge_heading(a, b): the direction of b - a for HeadingMode::Tangent
//    (0 when a == b), Agent::theta for HeadingMode::Fixed;
//  - at a raw vertex a Tangent agent turns in place from the incoming to the
//    outgoing heading, the short way (turn_clear, corner_clear: obstacles only,
//    since the turn takes no time). A raw path is therefore a guide, never a
//    timed plan: only trajectories with headings (trajectory_valid) are plans;
//  - point_clear(p) of a Tangent agent is a necessary condition only (the disk
//    of the body's inscribed radius at p is clear): the heading at p is not
//    known there; the segments through p check the body at its real poses;
//  - constraints with a body (is_shaped) are checked with this agent's body
//    (inflated by the margin) against the other's (shaped_constraint.hpp);
//    the others as disks, as above, on the reference point.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/conflict.hpp"
#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"

#include "shaped_constraint.hpp"

namespace cecbs {

class SpaceTimeIndex;

// How a check finds the agent's own constraints near a motion. Results are the
// same either way; only the cost differs. (Moving bodies are always found
// through their index.)
enum class ConstraintLookup {
  Auto,    // Grid from kGridMinConstraints constraints on, else Linear
  Linear,  // every constraint whose window meets the motion's time is tested
  Grid     // a space-time index over the constraints (space_time_index.hpp) picks the ones near it
};

class MotionValidator {
 public:
  // From this many constraints on, ConstraintLookup::Auto builds the index:
  // below it, building it costs more than the linear scans it saves.
  static constexpr std::size_t kGridMinConstraints = 16;

  // `constraints` are those of `agent` only (others are ignored). `margin` >= 0
  // inflates the body against obstacles and constraint disks. `others`, when
  // not null, adds every agent with a trajectory there except `self` (the
  // agent's own index, -1 for none) as a moving obstacle (see the header
  // comment); it must outlive the validator and not change while it is used.
  // Throws std::invalid_argument on a negative or non-finite margin, a speed that
  // is not finite and > 0, or a malformed constraint (see ConstraintIndex).
  MotionValidator(const CollisionWorld& world, const Agent& agent, std::vector<Constraint> constraints,
                  double margin, AtGoal at_goal = AtGoal::Park,
                  ConstraintLookup lookup = ConstraintLookup::Auto, const MovingBodies* others = nullptr,
                  int self = -1);
  ~MotionValidator();
  MotionValidator(MotionValidator&&) noexcept;

  const Agent& agent() const { return agent_; }
  const CollisionWorld& world() const { return *world_; }
  const Body& body() const { return body_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  double speed() const { return agent_.speed; }
  double margin() const { return margin_; }
  AtGoal at_goal() const { return at_goal_; }
  bool has_constraints() const { return !index_.empty() || !shaped_index_.empty() || others_count_ > 0; }
  const MovingBodies* others() const { return others_; }
  // True for an agent with a heading that follows its path (HeadingMode::Tangent,
  // not a disk): its raw vertices are turns in place.
  bool turns() const { return turns_; }
  // True for an agent with a heading (the pose checks below use it).
  bool has_heading() const { return has_heading_; }
  // The heading of a raw segment [a, b] (see the header comment) [rad].
  double edge_heading(const Vec2& a, const Vec2& b) const;
  // The heading of the last segment of non-zero length (edge_heading; 0 if none).
  double final_heading(const std::vector<Vec2>& polyline) const;

  // The body at pose q is in bounds and clear of obstacles (a disk: at q.p).
  bool pose_clear(const Pose& q) const;
  // The body moving linearly in position and heading from a to b is clear of
  // obstacles and in bounds (static check only).
  bool motion_obstacle_free(const Pose& a, const Pose& b) const;
  // The turn in place at p from heading `from` to heading `to` (the short way,
  // at most pi) is clear of obstacles; true when the agent does not turn().
  bool turn_clear(const Vec2& p, double from, double to) const;
  // The turn at vertex `at` of the raw path prev -> at -> next (turn_clear
  // from edge_heading(prev, at) to edge_heading(at, next)).
  bool corner_clear(const Vec2& prev, const Vec2& at, const Vec2& next) const;
  // The body moving linearly in position and heading from a (at t_a) to b (at
  // t_b >= t_a; +infinity only with a.p == b.p) violates no constraint.
  bool motion_constraint_free(const Pose& a, double t_a, const Pose& b, double t_b) const;

  // The body at p is in bounds and clear of obstacles.
  bool point_clear(const Vec2& p) const;
  // Segment [a, b] is obstacle-free (static check only).
  bool segment_obstacle_free(const Vec2& a, const Vec2& b) const;
  // The agent leaving a at time t_a and moving straight to b at its speed
  // violates no constraint over [t_a, t_a + |b - a| / speed].
  bool segment_constraint_free(const Vec2& a, const Vec2& b, double t_a) const;
  // The agent moving linearly from a (at t_a) to b (at t_b >= t_a; +infinity only
  // with a == b) violates no constraint (with heading edge_heading(a, b)).
  bool motion_constraint_free(const Vec2& a, double t_a, const Vec2& b, double t_b) const;
  // Both of the above.
  bool segment_valid(const Vec2& a, const Vec2& b, double t_a) const;
  // Parking at the goal from t_arrive for ever, with heading `heading` [rad]
  // (ignored for disks), violates no constraint (always true with AtGoal::Vanish).
  bool arrival_valid(double t_arrive, double heading = 0.0) const;
  // Every segment of the polyline traversed from t0 at constant speed, every
  // corner (corner_clear), and the parked tail at its last point (if it is the
  // goal; heading final_heading). A polyline of one point is checked as that
  // point. Throws std::invalid_argument on an empty polyline.
  bool polyline_valid(const std::vector<Vec2>& polyline, double t0 = 0.0) const;
  // The same for a timed trajectory (its own time stamps, and for an agent with
  // a heading its points' headings, interpolated linearly between points), including
  // the wait at its first point from t = 0 to its start time when that is later.
  // Throws std::invalid_argument on an empty or malformed trajectory.
  bool trajectory_valid(const Trajectory& trajectory) const;
  // True if p is the agent's goal (within the tolerance above).
  bool is_goal(const Vec2& p) const;
  // Every constraint and moving body as a moving disk on the reference point:
  // the disk ones exactly (radius + margin), the shaped ones by their bounding
  // circles (a region that contains every pose at which the bodies could
  // touch). For the timing of waits (wait_timing.hpp), whose choices are then
  // checked with the exact checks above. Replaces `out` with those that may
  // overlap a centre staying in the box [lo, hi] during [t_lo, t_hi] (t_hi
  // may be +infinity), each once, in no set order; the others certainly do not.
  void disks_near(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi,
                  std::vector<const ConstraintIndex*>& out) const;
  // True if the agent's own constraints are found through an index.
  bool uses_grid() const { return grid_ != nullptr; }

 private:
  // The agent's own constraints checked as disks (index_) only.
  bool disk_constraints_free(const Vec2& a, double t_a, const Vec2& b, double t_b) const;
  // The moving bodies (others_) only; `poses` false: a disk agent among disks.
  bool others_free(const Pose& a, double t_a, const Pose& b, double t_b) const;
  // Moving body j's check, prepared when first needed: the disk of both
  // radii (a pair of disks) or, for a pair with a shaped body, the shaped
  // check, whose bounding() is its disk.
  const ConstraintIndex& other_disk(std::uint32_t j) const;
  const ShapedConstraintIndex& other_shaped(std::uint32_t j) const;
  // The own constraints' disks near a box (disks_near without the others).
  void own_disks_near(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi,
                      std::vector<const ConstraintIndex*>& out) const;

  const CollisionWorld* world_;
  Agent agent_;
  Body body_;
  std::vector<Constraint> constraints_;
  std::vector<ConstraintIndex> index_;               // disk constraints, sorted by t_from
  std::vector<ShapedConstraintIndex> shaped_index_;  // is_shaped constraints, sorted by t_from
  // Over index_ then shaped_index_'s bounding disks (owner = position in
  // that order); null: linear scans.
  std::shared_ptr<const SpaceTimeIndex> grid_;
  const MovingBodies* others_ = nullptr;
  int self_ = -1;
  std::size_t others_count_ = 0;  // bodies in others_ other than self_
  bool others_shaped_ = false;    // this agent or some body of others_ is not a disk
  double others_grow_ = 0.0;      // query growth that covers this body's reach to any other
  // Prepared checks of the moving bodies met so far (by agent index).
  mutable std::vector<std::unique_ptr<ConstraintIndex>> other_disks_;
  mutable std::vector<std::unique_ptr<ShapedConstraintIndex>> other_shaped_;
  std::optional<Body> inscribed_;  // Tangent agents: the point_clear disk
  bool has_heading_ = false;
  bool turns_ = false;
  double t_min_ = 0.0;  // smallest t_from over index_
  double t_max_ = 0.0;  // largest t_to over index_
  double margin_;
  AtGoal at_goal_;
};

}  // namespace cecbs
