#pragma once
// Other agents' timed trajectories as moving obstacles, shared by many
// low-level calls: prioritized planning, LNS and the polish plan each agent
// against every agent that has a plan, and the constraint tree's conflict
// avoidance against the node's other agents. Each body is kept in a
// space-time index (its trajectory's pieces in the bins of space x time they
// pass; a body parked at its goal for ever in 2D bins of its own from its
// arrival on), so a check visits only the bodies near the motion in space and
// time, and setting or erasing one agent's trajectory costs that
// trajectory's pieces, not a rebuild.
//
// For the agent being planned, agent j is the constraint that prioritized
// planning puts on it (trajectory_constraint, highlevel/src/conflict_constraint.hpp): j's
// body moving along its trajectory from its first time on, before which it
// stands at its first point, and parked at its last point for ever after
// (AtGoal::Park) or gone on arrival (AtGoal::Vanish). The checks
// (MotionValidator, WaitTiming) are those of that constraint, exactly.
//
// Not thread-safe for mutation; const use (the checks) may run on several
// threads at once.

#include <cstdint>
#include <memory>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs {

class SpaceTimeIndex;

class MovingBodies {
 public:
  // The chords' tolerance against a car's arcs, in covering radii (set):
  // small against any clearance the planners keep, and few chords per arc
  // (about 20 per quarter turn at a turning radius of 1.3 covering radii).
  static constexpr double kCarChordRadii = 1e-3;

  // No agent has a trajectory yet. The index's cells are about four of the
  // largest covering radii wide over `region` (the map's bounds) and its time
  // slabs the time that agent needs to cross one at the fastest speed. Throws
  // std::invalid_argument on an agent without a finite speed > 0 or an empty
  // or non-finite region.
  MovingBodies(const std::vector<Agent>& agents, const Rect& region, AtGoal at_goal);
  ~MovingBodies();
  MovingBodies(const MovingBodies&) = delete;
  MovingBodies& operator=(const MovingBodies&) = delete;

  std::size_t size() const { return bodies_.size(); }
  AtGoal at_goal() const { return at_goal_; }
  const Body& body(int agent) const { return bodies_.at(static_cast<std::size_t>(agent)); }
  // The body that the straight-segment checks take with path(agent): body(agent),
  // grown by kCarChordRadii of its covering radius while a car's trajectory is set
  // (see set).
  const Body& check_body(int agent) const { return check_bodies_.at(static_cast<std::size_t>(agent)); }

  // Agent `agent` moves along `trajectory` (not null, well formed), replacing
  // any it had. Costs the old and the new trajectory's pieces. A car's
  // trajectory (arcs) is kept as it is (trajectory()), and for the checks that
  // follow straight segments (path(), check_body(): a holonomic agent's) cut
  // into chords within kCarChordRadii of the body's covering radius of its
  // arcs (trajectory.hpp chorded), the body grown by as much: a body on the
  // arcs lies inside the grown one on the chords. The index holds the chords
  // with the grown radius, so near() finds the arcs too. Throws
  // std::out_of_range for an unknown agent and std::invalid_argument on a
  // null or ill-formed trajectory.
  void set(int agent, std::shared_ptr<const Trajectory> trajectory);
  // Agent `agent` is no obstacle any more (nothing if it was none).
  void erase(int agent);
  // The trajectory `set` gave agent `agent`, null if none.
  const std::shared_ptr<const Trajectory>& trajectory(int agent) const {
    return entries_.at(static_cast<std::size_t>(agent)).trajectory;
  }
  // Its path over its window, prepared for checks (null if none).
  const std::shared_ptr<const ConstraintPath>& path(int agent) const {
    return entries_.at(static_cast<std::size_t>(agent)).path;
  }
  // Agents with a trajectory.
  std::size_t count() const { return count_; }

  // Appends to `out`, each once in no set order, the agents other than
  // `except` (-1: none) whose bounding circles may come within `grow` of a
  // point of the box [lo, hi] during a time in [t_lo, t_hi] (t_hi may be
  // +infinity); the others certainly do not.
  void near(const Vec2& lo, const Vec2& hi, double grow, double t_lo, double t_hi, int except,
            std::vector<std::uint32_t>& out) const;

 private:
  struct Entry {
    std::shared_ptr<const Trajectory> trajectory;
    std::shared_ptr<const ConstraintPath> path;
  };
  std::vector<Body> bodies_;
  std::vector<Body> check_bodies_;
  std::vector<Entry> entries_;
  std::unique_ptr<SpaceTimeIndex> index_;
  AtGoal at_goal_;
  std::size_t count_ = 0;
};

}  // namespace cecbs
