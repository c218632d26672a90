#include "cecbs/collision/conflict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "cecbs/collision/relative_motion.hpp"
#include "conflict_cursor.hpp"
#include "conflict_sweep.hpp"

namespace cecbs {

namespace {

using detail::Cursor;
using detail::kInf;
using detail::Piece;

// The overlap found on `piece` is [iv.lo, iv.hi], its end as overlap_end finds it.
Conflict resolve(Cursor& ca, Cursor& cb, double r, const Piece& piece, const TimeInterval& iv,
                 double horizon) {
  Conflict c;
  c.agent_i = 0;
  c.agent_j = 1;
  c.t_enter = iv.lo;
  c.pos_i = piece.ma.p + piece.ma.v * (iv.lo - piece.t0);
  c.pos_j = piece.mb.p + piece.mb.v * (iv.lo - piece.t0);
  c.t_exit = detail::overlap_end(ca, cb, r, piece, iv, horizon);
  return c;
}

void require_radius(double r, const char* name) {
  if (std::isfinite(r) && r >= 0.0) return;
  std::ostringstream msg;
  msg << "first_conflict: radius " << name << " must be finite and >= 0 (got " << r << ")";
  throw std::invalid_argument(msg.str());
}

}  // namespace

namespace detail {

std::optional<Conflict> sweep_first_conflict(const Trajectory& a, const Trajectory& b, double r,
                                             AtGoal at_goal, double t_from, double t_until) {
  const double horizon = at_goal == AtGoal::Park ? kInf : std::min(a.end_time(), b.end_time());
  if (horizon < 0.0) return std::nullopt;  // one agent vanished before time 0
  Cursor ca(a.points());
  Cursor cb(b.points());
  const double t_start = std::max(t_from, 0.0);
  if (horizon == 0.0) {
    // Both exist only at the instant t = 0.
    if (t_start > 0.0) return std::nullopt;
    const Piece at_zero = detail::make_piece(ca, cb, 0.0, 0.0);
    if (!((at_zero.ma.p - at_zero.mb.p).squaredNorm() < r * r)) return std::nullopt;
    return resolve(ca, cb, r, at_zero, TimeInterval{0.0, 0.0}, 0.0);
  }
  if (t_start >= horizon) return std::nullopt;
  ca.seek(t_start);
  cb.seek(t_start);
  // Start of the merged piece containing t_start: the same breakpoint a sweep
  // from 0 reaches, so both compute this piece identically.
  double t0 = std::max({0.0, ca.break_time(), cb.break_time()});
  while (t0 < horizon && t0 < t_until) {
    const Piece piece = detail::make_piece(ca, cb, t0, horizon);
    if (const auto iv = detail::piece_overlap(piece, r)) return resolve(ca, cb, r, piece, *iv, horizon);
    t0 = piece.t1;
  }
  return std::nullopt;
}

}  // namespace detail

std::optional<Conflict> first_conflict(const Trajectory& a, double r_a, const Trajectory& b, double r_b,
                                       AtGoal at_goal) {
  if (a.empty()) throw std::invalid_argument("first_conflict: trajectory a is empty");
  if (b.empty()) throw std::invalid_argument("first_conflict: trajectory b is empty");
  require_radius(r_a, "r_a");
  require_radius(r_b, "r_b");
  return detail::sweep_first_conflict(a, b, r_a + r_b, at_goal, 0.0, kInf);
}

}  // namespace cecbs
