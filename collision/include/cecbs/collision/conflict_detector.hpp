#pragma once
// All-pairs earliest-conflict search for N agents without N^2 full trajectory
// checks: a broadphase over timed segments ((x, y, t) boxes inflated by the
// radius), exact checks (conflict.hpp) only on candidate pairs. Each pair's first
// conflict is cached, so replacing one agent's trajectory recomputes only that
// agent's row. Results equal the brute-force all-pairs search.
//
// Broadphase: time is cut into slabs of one width; per agent and slab one (x, y)
// box of its body over that slab (the parked tail is one box from the last slab
// to +infinity, the wait before the start one box from 0). A pair is checked
// exactly (first_conflict's own sweep) only inside runs of slabs where its boxes
// overlap, so the reported t_enter is bit-identical to first_conflict's.
//
// A pair in which either trajectory is a car's schedule (arcs, trajectory.hpp)
// skips the broadphase: first_conflict's shaped overload on the whole
// schedules, which follows the arcs.
//
// Copies are cheap: trajectories, boxes and rows are immutable and shared
// (shared_ptr); a copy costs O(N) pointer copies, and set_trajectory on a copy
// never affects the original. Not thread-safe for concurrent mutation; const
// queries may run concurrently.

#include <memory>
#include <optional>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs {

struct ConflictDetectorSettings {
  // Width of one broadphase time slab [time units]. 0 = automatic: chosen at the
  // first trajectory that moves, so that an agent at its mean speed covers
  // about 2 mean radii per slab. Only speed depends on it, never the results.
  // The width is doubled (and all boxes rebuilt) when a trajectory would need
  // more than max(4096, 4 * points) slabs.
  double slab_width = 0.0;
  // Throws std::invalid_argument naming the value unless slab_width is finite and >= 0.
  void validate() const;
};

class ConflictDetector {
 public:
  // radii[k] is agent k's bounding radius (finite, >= 0; otherwise
  // std::invalid_argument naming the agent). Every agent starts without a
  // trajectory; pairs with such an agent never conflict.
  explicit ConflictDetector(std::vector<double> radii, AtGoal at_goal = AtGoal::Park);
  ConflictDetector(std::vector<double> radii, AtGoal at_goal, const ConflictDetectorSettings& settings);
  // Agents with bodies of any shape (headings from TimedPoint::theta): the
  // broadphase uses each body's bounding circle (grown by the contact
  // tolerance, see shaped_reach), the narrowphase first_conflict's shaped
  // overload, whose results these equal; pairs of disks are exactly as above.
  explicit ConflictDetector(std::vector<Body> bodies, AtGoal at_goal = AtGoal::Park,
                            const ConflictDetectorSettings& settings = {});
  ~ConflictDetector();
  ConflictDetector(const ConflictDetector&);
  ConflictDetector& operator=(const ConflictDetector&);

  std::size_t size() const;
  // Sets (or replaces) agent k's trajectory and recomputes its row of conflicts.
  // Throws std::out_of_range for an agent outside [0, size()), and
  // std::invalid_argument for a null, empty or ill-formed trajectory
  // (Trajectory::check()'s text, prefixed with the agent).
  void set_trajectory(int agent, std::shared_ptr<const Trajectory> trajectory);
  // Sets every agent's trajectory at once (trajectories[k] for agent k), with
  // one sort-and-sweep on x per slab instead of N rows: the way to start a
  // search. Same results as calling set_trajectory for k = 0, 1, ...; throws
  // std::invalid_argument (before changing anything) unless there is one
  // non-null, non-empty, well-formed trajectory per agent.
  void set_trajectories(std::vector<std::shared_ptr<const Trajectory>> trajectories);
  // The conflict with the lowest t_enter over all pairs (ties: lowest (i, j)), or nullopt.
  // agent_i < agent_j; pos_i is agent_i's position.
  std::optional<Conflict> earliest_conflict() const;
  // Each conflicting pair's first conflict, sorted by t_enter (ties: (i, j)).
  std::vector<Conflict> all_conflicts() const;
  // Number of conflicting pairs.
  std::size_t conflict_count() const;
  // The slab width in use [time units]; in automatic mode a provisional 1 until
  // the first moving trajectory fixes it.
  double slab_width() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cecbs
