#pragma once
// The language between the levels of CE-CBS. A constraint forbids one agent's
// body from overlapping a moving disk during a time window: the other agent's
// centre moving along `path` over [t_from, t_to] (before the path's first time
// the disk is at its first point, after its last time at its last point), with
// radius `radius` = r_i + r_j (+ the planner's safety margin). The paper's
// constraint (agent, p, unsafe_from, unsafe_to) is the special case of a path of
// one point p. t_to may be +infinity (the other agent parks at its goal).
// Checks are exact (collision/relative_motion.hpp): no sampling.
//
// Shapes: `body` is the other agent's body. When it is set and the
// constrained agent or the other is not a disk, the forbidden region is that
// body itself, moving along `path` with the headings of its points
// (TimedPoint::theta), and the constrained agent's own body must not touch it
// (lowlevel/src/shaped_constraint.hpp; `radius` is then unused). Otherwise (two disks, or
// no body: a relaxed constraint on the agent's own reference point) the disk
// of `radius` above is the region, checked in closed form as below.
//
// "Overlap" is strict, as everywhere in cecbs: centres closer than the radius.
// Touching (distance == radius) is allowed. A window with t_from > t_to is empty
// (it forbids nothing). Between the merged breakpoints of the candidate motion
// and the constraint path both centres move linearly, so each piece is one
// closed-form linear_overlap call.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "cecbs/collision/relative_motion.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs {

struct Constraint {
  int agent = -1;  // the constrained agent
  int other = -1;  // the agent whose body the disk is (for reports), -1 if none
  Trajectory path;
  double t_from = 0.0;
  double t_to = 0.0;
  double radius = 0.0;
  std::optional<Body> body;  // the other agent's body (see the header comment)
};

// True if c is checked with the bodies themselves ("Shapes" above) for
// an agent of body `self`, false if with the disk of c.radius.
bool is_shaped(const Constraint& c, const Body& self);

// The time interval within [t0, t1] during which a disk centre moving linearly
// from p0 (at t0) to p1 (at t1) is closer than c.radius to the constraint's
// centre, restricted to [c.t_from, c.t_to]; nullopt if never. t1 may be
// +infinity only with p0 == p1 (a parked body). When the overlap has several
// disjoint parts, the first (earliest, maximal) one is returned. An instant
// (t0 == t1, or a window of one instant) counts if the centres are strictly
// closer than the radius then (the interval is then {t, t}).
// Throws std::invalid_argument on an empty path, a NaN time or radius, a
// negative radius, t1 < t0, or t1 = +infinity with p0 != p1.
std::optional<TimeInterval> constraint_overlap(const Constraint& c, const Vec2& p0, double t0, const Vec2& p1,
                                               double t1);

// True if a body parked at `p` from time `t_arrive` for ever violates c.
bool parked_violates(const Constraint& c, const Vec2& p, double t_arrive);

// A constraint's path over its window, prepared for many checks with any
// radius (the low level asks thousands, and the other agents' plans are
// shared by every agent's checks, each with its own radius): the path
// restricted to the window is copied, bounded by a box, and cut into blocks of
// consecutive pieces with their own boxes. A check rejects cheaply when the
// time windows are disjoint or the boxes (inflated by the radius) are apart,
// finds the first piece by binary search on time, and runs the exact check
// only on the pieces whose box is near the candidate's. Results equal
// constraint_overlap with the same radius. Immutable once built.
class ConstraintPath {
 public:
  // Axis-aligned box with min <= max componentwise.
  struct Box {
    Vec2 min{0.0, 0.0};
    Vec2 max{0.0, 0.0};
  };

  // The disk's centre moves along `path` during [t_from, t_to] (t_to may be
  // +infinity), waiting at its first point before the path's first time and
  // at its last point after its last time. Throws std::invalid_argument
  // (prefixed with `where`) on an empty or malformed path (Trajectory::check)
  // or a NaN window.
  ConstraintPath(const Trajectory& path, double t_from, double t_to, const char* where = "ConstraintPath");

  double t_from() const { return t_from_; }
  double t_to() const { return t_to_; }
  // The points whose pieces meet the window, in time order (at least one).
  const std::vector<TimedPoint>& points() const { return points_; }
  // Bounds the disk's centre over the window (not grown by any radius).
  const Box& centre_box() const { return centre_box_; }

  // As constraint_overlap for a disk of radius r (r >= 0, not checked here:
  // the callers' constructors check it).
  std::optional<TimeInterval> overlap(const Vec2& p0, double t0, const Vec2& p1, double t1, double r) const;
  // overlap(...).has_value(), stopping at the first overlapping piece.
  bool violated(const Vec2& p0, double t0, const Vec2& p1, double t1, double r) const;
  // Appends to `out`, in time order, every maximal interval from t_lo on during
  // which a body parked at p comes closer than r (an interval may end at
  // +infinity). Throws std::invalid_argument on a non-finite p or t_lo.
  void parked_overlaps(const Vec2& p, double t_lo, double r, std::vector<TimeInterval>& out) const;
  // Appends to `out` closed intervals covering every departure time y in
  // [y_lo, y_hi] (y_hi may be +infinity) at which the straight motion from a
  // (left at y) to b, taking `duration` > 0, comes closer than r to the disk's
  // centre: one interval per piece of the path that can meet the motion, exact
  // up to its touching ends (collision/relative_motion.hpp departure_overlap),
  // each whole (not clipped to [y_lo, y_hi]: an interval that starts before
  // y_lo keeps its start). They may overlap one another and are not sorted.
  // Throws std::invalid_argument on non-finite points, a non-positive duration
  // or y_lo > y_hi.
  void blocked_departures(const Vec2& a, const Vec2& b, double duration, double y_lo, double y_hi, double r,
                          std::vector<TimeInterval>& out) const;

 private:
  // The first maximal overlap of the motion (the first overlapping piece's
  // with first_only), after the cheap rejects; with `all` every maximal
  // overlap is appended there instead and nullopt returned.
  std::optional<TimeInterval> scan(const Vec2& p0, double t0, const Vec2& p1, double t1, double r,
                                   bool first_only, std::vector<TimeInterval>* all = nullptr) const;
  // False if no block of pieces meeting [lo, hi] comes within r of the
  // candidate's box over [lo, hi] (then there is no overlap).
  bool maybe_near(const Vec2& p0, double t0, const Vec2& p1, double t1, double lo, double hi, double r) const;

  std::vector<TimedPoint> points_;
  std::vector<Box> blocks_;       // blocks_[j] bounds points_[j*kBlock .. (j+1)*kBlock]
  std::vector<double> block_t0_;  // block_t0_[j] = points_[j*kBlock].t: blocks found by time
  Box centre_box_;                // the disk centre's positions over the window
  double t_from_ = 0.0;
  double t_to_ = 0.0;
};

// A constraint prepared for many checks: its ConstraintPath (which several
// indices may share) with one radius.
class ConstraintIndex {
 public:
  using Box = ConstraintPath::Box;

  // `radius` replaces c.radius (the motion validator adds its margin).
  // Throws std::invalid_argument on an empty or malformed path (Trajectory::check),
  // a NaN window, or a NaN or negative radius.
  ConstraintIndex(const Constraint& c, double radius);
  explicit ConstraintIndex(const Constraint& c) : ConstraintIndex(c, c.radius) {}
  // The disk of `radius` moving along a prepared path (not null).
  ConstraintIndex(std::shared_ptr<const ConstraintPath> path, double radius);

  double t_from() const { return path_->t_from(); }
  double t_to() const { return path_->t_to(); }
  double radius() const { return radius_; }
  const ConstraintPath& path() const { return *path_; }
  const std::shared_ptr<const ConstraintPath>& shared_path() const { return path_; }
  // Bounds the disk's centre over the window, grown by the radius: a motion
  // whose box misses it cannot overlap (callers may test this first).
  const Box& window_box() const { return window_box_; }

  // As constraint_overlap (same arguments and exceptions).
  std::optional<TimeInterval> overlap(const Vec2& p0, double t0, const Vec2& p1, double t1) const;
  // overlap(...).has_value(), stopping at the first overlapping piece.
  bool violated(const Vec2& p0, double t0, const Vec2& p1, double t1) const;
  // True if a body parked at p from t_arrive for ever violates the constraint.
  bool parked_violates(const Vec2& p, double t_arrive) const;
  // ConstraintPath::parked_overlaps and blocked_departures with this radius.
  void parked_overlaps(const Vec2& p, double t_lo, std::vector<TimeInterval>& out) const {
    path_->parked_overlaps(p, t_lo, radius_, out);
  }
  void blocked_departures(const Vec2& a, const Vec2& b, double duration, double y_lo, double y_hi,
                          std::vector<TimeInterval>& out) const {
    path_->blocked_departures(a, b, duration, y_lo, y_hi, radius_, out);
  }

 private:
  std::shared_ptr<const ConstraintPath> path_;
  Box window_box_;  // the disk centre's positions over the window, inflated by radius_
  double radius_ = 0.0;
};

}  // namespace cecbs
