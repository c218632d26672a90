// first_conflict for bodies of any shape: the merged-breakpoint sweep of
// conflict.cpp with the bounding circles as the closed-form broadphase of each
// piece and first_contact (shaped_motion.hpp) as its narrowphase.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/collision/shaped_motion.hpp"
#include "conflict_cursor.hpp"
#include "conflict_sweep.hpp"

namespace cecbs {

namespace {

using detail::Cursor;
using detail::kInf;
using detail::Piece;

Pose pose_at(const detail::Motion& m, double t0, double t) {
  return Pose{m.p + m.v * (t - t0), m.theta + m.w * (t - t0)};
}

// The first contact on one piece inside the bounding circles' overlap iv, if
// any. A piece without end (both parked) is checked at iv.lo: nothing moves.
std::optional<double> piece_contact(const Body& body_a, const Body& body_b, const Piece& piece,
                                    const TimeInterval& iv) {
  const double hi = std::isfinite(iv.hi) ? iv.hi : iv.lo;
  return first_contact(body_a, pose_at(piece.ma, piece.t0, iv.lo), pose_at(piece.ma, piece.t0, hi), body_b,
                       pose_at(piece.mb, piece.t0, iv.lo), pose_at(piece.mb, piece.t0, hi), iv.lo, hi);
}

}  // namespace

namespace detail {

double shaped_reach(const Body& body_a, const Body& body_b) {
  const double r = body_a.bounding_radius() + body_b.bounding_radius();
  return r * (1.0 + 2.0 * kShapedClearance);
}

std::optional<Conflict> sweep_first_contact(const Trajectory& a, const Body& body_a, const Trajectory& b,
                                            const Body& body_b, AtGoal at_goal, double t_from,
                                            double t_until) {
  const double horizon = at_goal == AtGoal::Park ? kInf : std::min(a.end_time(), b.end_time());
  if (horizon < 0.0) return std::nullopt;  // one agent vanished before time 0
  const double reach = shaped_reach(body_a, body_b);
  Cursor ca(a.points());
  Cursor cb(b.points());
  const double t_start = std::max(t_from, 0.0);
  if (horizon > 0.0 && t_start >= horizon) return std::nullopt;
  if (horizon == 0.0 && t_start > 0.0) return std::nullopt;
  ca.seek(t_start);
  cb.seek(t_start);
  // The same piece starts as sweep_first_conflict's, so that a sweep from any
  // window start computes every piece as the sweep from 0 does.
  double t0 = horizon == 0.0 ? 0.0 : std::max({0.0, ca.break_time(), cb.break_time()});
  do {
    const Piece piece = make_piece(ca, cb, t0, horizon);
    if (const auto iv = piece_overlap(piece, reach)) {
      if (const auto t_enter = piece_contact(body_a, body_b, piece, *iv)) {
        Conflict c;
        c.agent_i = 0;
        c.agent_j = 1;
        c.t_enter = *t_enter;
        c.pos_i = pose_at(piece.ma, piece.t0, *t_enter).p;
        c.pos_j = pose_at(piece.mb, piece.t0, *t_enter).p;
        c.t_exit = horizon == 0.0 ? 0.0 : overlap_end(ca, cb, reach, piece, *iv, horizon);
        return c;
      }
    }
    t0 = piece.t1;
  } while (t0 < horizon && t0 < t_until);
  return std::nullopt;
}

}  // namespace detail

std::optional<Conflict> first_conflict(const Trajectory& a, const Body& body_a, const Trajectory& b,
                                       const Body& body_b, AtGoal at_goal) {
  if (a.empty()) throw std::invalid_argument("first_conflict: trajectory a is empty");
  if (b.empty()) throw std::invalid_argument("first_conflict: trajectory b is empty");
  if (a.follows_arcs() || b.follows_arcs()) {
    const std::optional<double> t = first_schedule_contact(body_a, a, body_b, b, at_goal);
    if (!t) return std::nullopt;
    const double t_exit = at_goal == AtGoal::Park ? kInf : std::min(a.end_time(), b.end_time());
    return Conflict{0, 1, *t, std::max(*t, t_exit), a.position_at(*t), b.position_at(*t)};
  }
  if (body_a.is_disk() && body_b.is_disk())
    return first_conflict(a, body_a.radius(), b, body_b.radius(), at_goal);
  return detail::sweep_first_contact(a, body_a, b, body_b, at_goal, 0.0, kInf);
}

}  // namespace cecbs
