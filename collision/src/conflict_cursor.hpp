#pragma once
// Private to cecbs_collision: walking two trajectories over their merged
// breakpoints. Between two merged breakpoints both motions are linear in time,
// position and heading alike (core/trajectory.hpp), so the relative motion is
// too; conflict.cpp (disks, closed form) and conflict_shaped.cpp (any body)
// solve one such piece at a time.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/collision/relative_motion.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Motion {
  Vec2 p;              // position at the start of the piece
  Vec2 v;              // constant velocity over the piece
  double theta = 0.0;  // heading at the start of the piece
  double w = 0.0;      // constant turn rate over the piece
};

// Where one trajectory is during a merged piece. k_ is the last point with
// t_k <= t (-1 before the first point), so the piece starting at t lies on
// segment [k_, k_+1], or before the start / in the parked tail (both
// stationary, the trajectory rules of core/trajectory.hpp). Zero-duration
// segments are stepped over because k_ always takes the last equal time.
class Cursor {
 public:
  explicit Cursor(const std::vector<TimedPoint>& pts)
      : pts_(pts), n_(static_cast<std::ptrdiff_t>(pts.size())) {}

  void seek(double t) {
    const auto it = std::upper_bound(pts_.begin(), pts_.end(), t,
                                     [](double tt, const TimedPoint& q) { return tt < q.t; });
    k_ = (it - pts_.begin()) - 1;
  }
  // Same result as seek(t) for t not before the current position.
  void advance(double t) {
    while (k_ + 1 < n_ && pts_[static_cast<std::size_t>(k_ + 1)].t <= t) ++k_;
  }
  double break_time() const { return k_ >= 0 ? at(k_).t : -kInf; }
  double next_break() const { return k_ + 1 < n_ ? at(k_ + 1).t : kInf; }

  // Requires t0 in [break_time(), next_break()).
  Motion motion(double t0) const {
    if (k_ < 0) return {pts_.front().p, Vec2::Zero(), pts_.front().theta, 0.0};
    if (k_ + 1 >= n_) return {pts_.back().p, Vec2::Zero(), pts_.back().theta, 0.0};
    const TimedPoint& p = at(k_);
    const TimedPoint& q = at(k_ + 1);
    const double dt = q.t - p.t;  // q.t > t0 >= p.t, so no division by zero
    const Vec2 v = (q.p - p.p) / dt;
    const double w = (q.theta - p.theta) / dt;
    return {p.p + v * (t0 - p.t), v, p.theta + w * (t0 - p.t), w};
  }

 private:
  const TimedPoint& at(std::ptrdiff_t k) const { return pts_[static_cast<std::size_t>(k)]; }
  const std::vector<TimedPoint>& pts_;
  std::ptrdiff_t n_;
  std::ptrdiff_t k_ = -1;
};

// One merged piece [t0, t1]: both motions are linear, so is the relative one.
struct Piece {
  double t0 = 0.0;
  double t1 = 0.0;
  Motion ma;
  Motion mb;
};

inline Piece make_piece(Cursor& ca, Cursor& cb, double t0, double horizon) {
  ca.advance(t0);
  cb.advance(t0);
  Piece piece;
  piece.t0 = t0;
  piece.t1 = std::min({ca.next_break(), cb.next_break(), horizon});
  piece.ma = ca.motion(t0);
  piece.mb = cb.motion(t0);
  return piece;
}

// The centres' overlap |p_a - p_b| < r on the piece, in closed form.
inline std::optional<TimeInterval> piece_overlap(const Piece& piece, double r) {
  return linear_overlap(piece.ma.p - piece.mb.p, piece.ma.v - piece.mb.v, piece.t0, piece.t1, r);
}

// The end of the overlap of radius r found on `piece` as [iv.lo, iv.hi]: when
// it lasts to the end of the piece it continues into the next pieces for as
// long as they start inside. Moves the cursors.
inline double overlap_end(Cursor& ca, Cursor& cb, double r, const Piece& piece, const TimeInterval& iv,
                          double horizon) {
  double hi = iv.hi;
  double t1 = piece.t1;
  while (hi >= t1 && t1 < horizon) {
    const Piece next = make_piece(ca, cb, t1, horizon);
    const auto next_iv = piece_overlap(next, r);
    if (!next_iv || next_iv->lo > next.t0) break;  // the distance reached r exactly at t1
    hi = next_iv->hi;
    t1 = next.t1;
  }
  return hi;
}

}  // namespace cecbs::detail
