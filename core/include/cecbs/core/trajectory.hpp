#pragma once
// A timed trajectory: a piecewise-linear polyline of (x, y, t, theta) points with
// non-decreasing t. Semantics at any time t (for the position and the heading):
//   t <= t_first            -> the first point (the agent waits at its start before it sets off)
//   t_first < t < t_last    -> linear interpolation on the segment containing t
//   t >= t_last             -> the last point (the agent parks there for ever)
// Consecutive points with equal time are allowed only at equal positions
// (a teleport is not a motion); `check()` reports the first problem.
//
// theta [rad] is the body's heading (its x axis, counter-clockwise from the world
// x axis), meaningful only for agents with a heading (Agent::has_heading; disks
// ignore it and leave it 0). It is unwrapped: consecutive thetas differ by less
// than pi, and between two points the heading is the linear interpolation of
// theirs, as the position is (so a segment turns the body by theta_b - theta_a,
// the short way round).
//
// A car's trajectory (Segments::Arcs, kinematics.hpp) keeps the same points and
// times and the same heading rule, but between two points the position follows
// the circular arc from one to the other along which the direction of travel
// turns as the heading does (arc_pose): position_at, length and length_until
// measure along those arcs.

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

struct TimedPoint {
  Vec2 p{0.0, 0.0};
  double t = 0.0;
  double theta = 0.0;  // [rad], see above
};

class Trajectory {
 public:
  // How the position moves between two points: along the chord, or along the
  // arc a car drives (see above).
  enum class Segments { Straight, Arcs };

  Trajectory() = default;
  explicit Trajectory(std::vector<TimedPoint> points, Segments segments = Segments::Straight);

  // A polyline traversed at constant `speed` from time `t0`: point k gets time
  // t0 + (arc length to k) / speed. Throws std::invalid_argument on speed <= 0
  // or an empty polyline.
  static Trajectory from_polyline(const std::vector<Vec2>& polyline, double speed, double t0 = 0.0);

  bool empty() const { return points_.empty(); }
  std::size_t size() const { return points_.size(); }
  const std::vector<TimedPoint>& points() const { return points_; }
  const TimedPoint& operator[](std::size_t i) const { return points_[i]; }
  const TimedPoint& front() const { return points_.front(); }
  const TimedPoint& back() const { return points_.back(); }
  Segments segments() const { return segments_; }
  bool follows_arcs() const { return segments_ == Segments::Arcs; }

  double start_time() const { return points_.front().t; }
  double end_time() const { return points_.back().t; }
  // Position at time t under the rules above. Requires a non-empty trajectory.
  Vec2 position_at(double t) const;
  // Heading at time t, the same rules (clamped at both ends, linear between).
  double heading_at(double t) const;
  // Index k of the segment [k, k+1] that contains t (clamped to [0, size-2]);
  // 0 for trajectories of one point.
  std::size_t segment_at(double t) const;
  // Total length: of the polyline, or of the arcs.
  double length() const;
  // Length of segment k (from point k to k + 1): the chord, or the arc.
  double segment_length(std::size_t k) const;
  // Arc length from the first point up to time t.
  double length_until(double t) const;

  // Empty optional if the points are well formed (finite, t non-decreasing, no
  // jump in zero time, consecutive thetas less than pi apart); otherwise a
  // description of the first offending point. A turn in zero time (equal t,
  // different theta) is allowed here: whether the body may turn in place is
  // the validator's rule, not the format's.
  std::optional<std::string> check() const;

 private:
  std::vector<TimedPoint> points_;
  Segments segments_ = Segments::Straight;
};

// The motion of `tr` over [t0, t1] (t0 <= t1) as a trajectory of the same
// kind: its pose at t0, its points strictly between, its pose at t1 (the poses
// of position_at and heading_at: its first point before its start, its last
// after its end). Throws std::invalid_argument on an empty trajectory, a NaN
// bound or t0 > t1.
Trajectory between(const Trajectory& tr, double t0, double t1);

// The same plan with fewer points: straight stretches become one segment and
// curves keep the points where they turn. Within each run of motion between
// two waits (consecutive points at one position), interior points are dropped
// while every dropped point is within `tolerance` of the chord that replaces it
// (Douglas-Peucker), and, with a finite `max_turn` [rad] (a heading that
// follows the direction of motion), the chord points within max_turn of the
// heading at every point it spans, and `keep_chord(a, b)` (when given) accepts
// the straight motion from a to b; a span that fails is split at its point
// farthest from the chord. The kept points keep their times, so a chord takes
// the time of the points it replaces: on a plan at speed v it moves at most at
// v (exactly on a straight stretch, slower by the chord's shortfall on an arc).
// Waits, the first and the last point are kept. A car's trajectory (arcs)
// comes back unchanged: its points are the ends of its curve's pieces.
Trajectory thinned(const Trajectory& tr, double tolerance,
                   double max_turn = std::numeric_limits<double>::infinity(),
                   const std::function<bool(const TimedPoint&, const TimedPoint&)>& keep_chord = {});

// For drawing, and for players that interpolate linearly: a car's arcs
// (Segments::Arcs) cut into chords that turn by at most `max_turn` [rad] each,
// the extra points on the arcs at their times, as straight segments; a
// trajectory of straight segments comes back unchanged.
Trajectory drawn_path(const Trajectory& tr, double max_turn = 0.05);

// For the checks that follow straight segments only (a holonomic agent's,
// against a car): a car's arcs cut into chords the same way, so many that each
// stays within `tolerance` of its arc at every time, so that a body on the
// arcs is always inside the same body on the chords grown by `tolerance`. A
// trajectory of straight segments comes back unchanged. Throws
// std::invalid_argument unless tolerance is finite and > 0.
Trajectory chorded(const Trajectory& tr, double tolerance);

}  // namespace cecbs
