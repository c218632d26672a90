#pragma once
// Timing with waits (LowLevelSettings::waiting = Allowed): an agent moves at its
// speed or stands still. Where it may stand, and when it may set off, follow
// from its constraints (Phillips & Likhachev's safe intervals, in continuous
// time and space as in SI-RRT*, Sim, Kim & Nam 2024):
//  - a safe interval of a point p is a maximal closed time window during which
//    the body parked at p violates no constraint; a point may have several;
//  - a motion a -> b leaves a at a departure time y; the departures whose
//    straight motion at the agent's speed overlaps a constraint are computed
//    per constraint piece in closed form (ConstraintIndex::blocked_departures);
//  - the earliest clear departure is then checked with the validator's exact
//    checks (the wait at a up to y, and the motion), so nothing here relies on
//    the interval arithmetic for correctness, only for finding the times;
//  - the intervals and departures are those of the disks grown by a
//    millionth of their radius, so a chosen wait or departure never ends
//    exactly where a body touches (rounding would then decide its validity).
// Intervals and departures treat every constraint as a moving disk
// (MotionValidator::disks_near): exact for disks, the bounding circles
// for shaped bodies (a superset of the forbidden region, so shaped robots may
// wait a little longer than they must; their times are still checked with
// their real shapes).

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "cecbs/collision/relative_motion.hpp"
#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/trajectory.hpp"

#include "motion_validator.hpp"

namespace cecbs {

class WaitTiming {
 public:
  // Keeps a reference to `validator` (which must outlive this object). Not
  // for several threads at once (it reuses scratch space).
  explicit WaitTiming(const MotionValidator& validator);

  const MotionValidator& validator() const { return *validator_; }
  bool has_constraints() const { return validator_->has_constraints(); }

  // The safe intervals of p from t = 0 on, in time order; the last one ends at
  // +infinity unless a constraint blocks p for ever. Empty only if p is
  // blocked for ever from t = 0. A window of a single instant between two
  // overlaps is no interval (nothing can wait there). Computed once per point:
  // the timings of a path and of its shortcuts ask again for the same
  // vertices, and get the same intervals back.
  const std::vector<TimeInterval>& safe_intervals(const Vec2& p) const;

  // The earliest departure y from pose a (reached at t_ready, standing there
  // until y) to pose b, with y <= y_latest and arrival y + |b - a| / speed in
  // [arrive_lo, arrive_hi], for which the wait at a over [t_ready, y] and the
  // straight motion a -> b over [y, y + duration] violate no constraint
  // (MotionValidator::motion_constraint_free on the poses). nullopt if none
  // was found. Obstacles are not checked here. a.p == b.p is a wait only
  // (y = max(t_ready, arrive_lo)).
  std::optional<double> earliest_departure(const Pose& a, const Pose& b, double t_ready, double y_latest,
                                           double arrive_lo, double arrive_hi) const;

  // earliest_departure, remembered: the timings of a path's shortcuts
  // (fastest_timing) ask again for the motions their paths share, with the
  // same ready times but other arrival caps. The earliest clear departure does
  // not depend on the cap (a cap only ends the search sooner), so a departure
  // found under one cap answers every cap, and "none" every cap up to the one
  // it was searched under. A search under another cap gathers the blocked
  // departures up to another horizon, so the two may differ by rounding; the
  // answer is checked exactly either way (earliest_departure).
  std::optional<double> remembered_departure(const Pose& a, const Pose& b, double t_ready, double y_latest,
                                             double arrive_lo, double arrive_hi) const;

 private:
  struct PointHash {
    std::size_t operator()(const Vec2& p) const;
  };
  struct PointEqual {
    bool operator()(const Vec2& a, const Vec2& b) const { return a.x() == b.x() && a.y() == b.y(); }
  };
  // A departure query without its arrival cap, compared bit for bit.
  struct DepartureKey {
    std::array<double, 9> v;
    bool operator==(const DepartureKey& o) const { return v == o.v; }
  };
  struct DepartureHash {
    std::size_t operator()(const DepartureKey& k) const;
  };
  struct DepartureAnswer {
    std::optional<double> y;
    double arrive_hi;  // the cap it was searched under
  };

  const MotionValidator* validator_;
  // The safe intervals of every point asked so far.
  mutable std::unordered_map<Vec2, std::vector<TimeInterval>, PointHash, PointEqual> intervals_;
  // The remembered departures (cleared when they grow past a bound).
  mutable std::unordered_map<DepartureKey, DepartureAnswer, DepartureHash> departures_;
  // Scratch space of the queries (so one WaitTiming is for one thread).
  mutable std::vector<TimeInterval> blocked_;
  mutable std::vector<const ConstraintIndex*> near_;  // the disks near a point or motion (disks_near)
};

// Safe intervals (in time order) cut to at most `max` (>= 1): the earliest
// ones and the last, which stays open (a goal is parked in it, and a point
// crossed by many trajectories is free again there).
void keep_earliest_and_last(std::vector<TimeInterval>& intervals, std::size_t max);

// The fastest timing of a fixed path with waits allowed at its vertices: the
// poses (positions, and headings for an agent with one) are visited in order at
// the agent's speed, standing still at a vertex when that lets a later motion
// pass. A best-first search over (vertex, safe interval) states, ordered by
// arrival plus the rest of the path at full speed, optimal for the path: every
// state keeps its earliest arrival, which dominates later ones in the same
// interval, and no state arriving after the answer is expanded. A vertex's
// safe intervals are computed when the search first reaches it. The first pose
// is left at t >= 0; the last is reached in a safe interval that stays open
// (AtGoal::Park at the goal), or in any safe interval otherwise. The
// trajectory repeats a point with a later time where the agent waits. Every
// wait and motion is checked exactly (constraints only: the caller has checked
// the path against obstacles). nullopt if no timing exists (or the intervals
// exceed max_intervals at a vertex: the earliest ones and the last, open one
// are used), and if two vertices are too close for their time stamps to
// separate them (a jump in zero time, Trajectory::check). A caller that only
// wants a timing arriving by `deadline` passes it: nothing that cannot reach
// the last pose by then is searched, and nullopt is returned when the fastest
// timing arrives later. Departures are asked with remembered_departure, so
// the timings of paths that share motions (a path and its shortcuts) share
// that work.
//
// kTimingIntervals, the default cap, is high: a point of a dense path in a
// crowd is crossed by tens of trajectories over a long plan, and a cap that
// drops the interval the timing needs loses the plan.
constexpr std::size_t kTimingIntervals = 256;
std::optional<Trajectory> fastest_timing(const std::vector<Pose>& path, const WaitTiming& timing,
                                         std::size_t max_intervals = kTimingIntervals,
                                         double deadline = std::numeric_limits<double>::infinity());

}  // namespace cecbs
