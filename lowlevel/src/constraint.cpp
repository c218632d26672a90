#include "cecbs/lowlevel/constraint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace cecbs {

namespace {

// Pieces per block box: about as many as fall in one RRT* step's time span.
constexpr std::size_t kBlock = 16;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
using Box = ConstraintPath::Box;

inline bool finite(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

[[noreturn]] void bad_argument(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

void check_radius(const char* where, double r) {
  if (std::isnan(r) || r < 0.0) {
    std::ostringstream msg;
    msg << "radius must be >= 0 (got " << r << ")";
    bad_argument(where, msg.str());
  }
}

[[noreturn]] [[gnu::noinline]] void bad_motion(const char* where, const Vec2& p0, double t0, const Vec2& p1,
                                               double t1) {
  std::ostringstream msg;
  if (!finite(p0) || !finite(p1)) {
    msg << "positions must be finite (got (" << p0.x() << ", " << p0.y() << ") -> (" << p1.x() << ", "
        << p1.y() << "))";
  } else if (!std::isfinite(t0)) {
    msg << "t0 must be finite (got " << t0 << ")";
  } else if (std::isnan(t1) || t1 < t0) {
    msg << "t1 must be >= t0 (got t0 = " << t0 << ", t1 = " << t1 << ")";
  } else {
    msg << "t1 = +infinity needs p0 == p1 (a parked body)";
  }
  bad_argument(where, msg.str());
}

// The hot path of every check: a few comparisons, the message only on failure.
inline void check_motion(const char* where, const Vec2& p0, double t0, const Vec2& p1, double t1) {
  const bool ok = finite(p0) && finite(p1) && std::isfinite(t0) && t1 >= t0 && (t1 < kInfinity || p0 == p1);
  if (!ok) bad_motion(where, p0, t0, p1, t1);
}

bool apart(const Box& a, const Box& b) {
  return a.max.x() < b.min.x() || b.max.x() < a.min.x() || a.max.y() < b.min.y() || b.max.y() < a.min.y();
}

Box box_of(const Vec2& a, const Vec2& b, double grow = 0.0) {
  const Vec2 g(grow, grow);
  return {a.cwiseMin(b) - g, a.cwiseMax(b) + g};
}

// The candidate centre: p0 + v (t - t0), v = 0 for a parked body.
struct Motion {
  Vec2 p0;
  double t0;
  Vec2 v;
  Vec2 at(double t) const { return p0 + v * (t - t0); }
};

// One query: the candidate over [lo, hi] against a path of >= 1 points.
struct Scan {
  const std::vector<TimedPoint>& pts;
  const std::vector<Box>* blocks;  // null: no block rejects
  Motion m;
  double lo;
  double hi;
  double r;
  bool first_only;
  // Null: the first maximal overlap is returned. Otherwise every maximal
  // overlap over [lo, hi] is appended here, in time order, and none returned.
  std::vector<TimeInterval>* all = nullptr;
};

// Piece k of the path's motion, k in [0, n]: k = 0 is the wait at pts[0]
// before its time, k = n the park at pts[n-1] after its time, otherwise the
// linear motion pts[k-1] -> pts[k]. Seen from time s: where it ends (at most
// hi), the disk's centre at s and its velocity, and whether its box comes
// near the candidate's.
struct Piece {
  double end;
  Vec2 centre;
  Vec2 velocity;
  bool near;
};

Piece piece_at(const Scan& q, std::size_t k, double s, const Box& cand) {
  const std::size_t n = q.pts.size();
  if (k == 0 || k == n) {
    const TimedPoint& still = k == 0 ? q.pts[0] : q.pts[n - 1];
    return {k == 0 ? std::min(q.hi, still.t) : q.hi, still.p, Vec2::Zero(),
            !apart(cand, box_of(still.p, still.p))};
  }
  const TimedPoint& a = q.pts[k - 1];
  const TimedPoint& b = q.pts[k];
  const double dt = b.t - a.t;
  const Vec2 v = dt > 0.0 ? Vec2((b.p - a.p) / dt) : Vec2::Zero();
  return {std::min(q.hi, b.t), a.p + v * (s - a.t), v, !apart(cand, box_of(a.p, b.p))};
}

// Pieces are walked from the one containing `lo` (binary search) to the one
// containing `hi`, skipping whole blocks whose box is apart from the
// candidate's; on each piece the relative motion is linear and linear_overlap
// is exact. Overlaps of consecutive pieces that touch are merged, so the first
// maximal overlap interval is returned (or, with q.all, each one is kept and
// the walk goes on).
std::optional<TimeInterval> scan_pieces(const Scan& q) {
  const std::size_t n = q.pts.size();
  const auto first_after = std::upper_bound(q.pts.begin(), q.pts.end(), q.lo,
                                            [](double t, const TimedPoint& tp) { return t < tp.t; });
  std::size_t k = static_cast<std::size_t>(first_after - q.pts.begin());
  const Box cand = box_of(q.m.at(q.lo), std::isfinite(q.hi) ? q.m.at(q.hi) : q.m.p0, q.r);
  const bool instant = q.lo == q.hi;
  std::optional<TimeInterval> out;
  // A maximal overlap is complete: true if the walk ends with it (the first
  // one is asked for), else it is kept and the walk goes on.
  const auto complete = [&] {
    if (!q.all) return true;
    q.all->push_back(*out);
    out.reset();
    return false;
  };
  std::size_t block_ok = std::numeric_limits<std::size_t>::max();  // last block found near
  double s = q.lo;
  for (;;) {
    const std::size_t j = k == 0 ? 0 : (k - 1) / kBlock;
    if (q.blocks && k > 0 && k < n && j != block_ok) {
      if (apart(cand, (*q.blocks)[j])) {
        // Skip the rest of the block: its last piece ends at point (j + 1) * kBlock.
        const std::size_t last = std::min((j + 1) * kBlock, n - 1);
        if ((out && complete()) || q.pts[last].t >= q.hi) break;
        s = q.pts[last].t;
        k = last + 1;
        continue;
      }
      block_ok = j;
    }
    const Piece pc = piece_at(q, k, s, cand);
    if (pc.near && (pc.end > s || instant)) {
      const std::optional<TimeInterval> ov =
          linear_overlap(q.m.at(s) - pc.centre, q.m.v - pc.velocity, s, pc.end, q.r);
      if (ov && q.first_only) return ov;
      if (ov && !out) {
        out = ov;
      } else if (ov && ov->lo <= out->hi + 1e-12 * std::max(1.0, std::abs(out->hi))) {
        out->hi = ov->hi;  // continues the overlap across the breakpoint
      } else if (out) {
        // A gap: the maximal interval is complete.
        if (complete()) return out;
        out = ov;
      }
    } else if (out && pc.end > s) {
      if (complete()) return out;
    }
    if (pc.end >= q.hi) break;
    s = pc.end;
    ++k;
  }
  if (q.all && out) complete();
  return out;
}

// Runs the scan for a motion; a motion of zero duration is checked at both
// ends (with `all`, a body standing still only: its overlaps are kept there).
std::optional<TimeInterval> scan_motion(const std::vector<TimedPoint>& pts, const std::vector<Box>* blocks,
                                        double t_from, double t_to, double r, const Vec2& p0, double t0,
                                        const Vec2& p1, double t1, bool first_only,
                                        std::vector<TimeInterval>* all = nullptr) {
  const double lo = std::max(t0, t_from);
  const double hi = std::min(t1, t_to);
  if (!(lo <= hi)) return std::nullopt;
  Vec2 v = Vec2::Zero();
  if (t1 > t0 && std::isfinite(t1)) v = (p1 - p0) / (t1 - t0);
  std::optional<TimeInterval> ov = scan_pieces({pts, blocks, {p0, t0, v}, lo, hi, r, first_only, all});
  if (!ov && !all && t1 == t0 && p1 != p0)
    ov = scan_pieces({pts, blocks, {p1, t0, v}, lo, hi, r, first_only});
  return ov;
}

}  // namespace

bool is_shaped(const Constraint& c, const Body& self) {
  return c.body && (!c.body->is_disk() || !self.is_disk());
}

std::optional<TimeInterval> constraint_overlap(const Constraint& c, const Vec2& p0, double t0, const Vec2& p1,
                                               double t1) {
  const char* where = "constraint_overlap";
  if (c.path.empty()) bad_argument(where, "constraint path is empty");
  if (std::isnan(c.t_from) || std::isnan(c.t_to)) bad_argument(where, "constraint window is NaN");
  check_radius(where, c.radius);
  check_motion(where, p0, t0, p1, t1);
  return scan_motion(c.path.points(), nullptr, c.t_from, c.t_to, c.radius, p0, t0, p1, t1, false);
}

bool parked_violates(const Constraint& c, const Vec2& p, double t_arrive) {
  return constraint_overlap(c, p, t_arrive, p, std::numeric_limits<double>::infinity()).has_value();
}

ConstraintPath::ConstraintPath(const Trajectory& path, double t_from, double t_to, const char* where)
    : t_from_(t_from), t_to_(t_to) {
  if (const std::optional<std::string> problem = path.check())
    bad_argument(where, "constraint path: " + *problem);
  if (std::isnan(t_from) || std::isnan(t_to)) bad_argument(where, "constraint window is NaN");
  // Keep only the points whose pieces meet the window: from the last point at or
  // before t_from to the first point at or after t_to. Queries are clipped to
  // the window, so the wait/park rules at the new ends give the same positions.
  const std::vector<TimedPoint>& all = path.points();
  const auto cmp_t = [](const TimedPoint& tp, double t) { return tp.t < t; };
  std::size_t i0 =
      static_cast<std::size_t>(std::upper_bound(all.begin(), all.end(), t_from_,
                                                [](double t, const TimedPoint& tp) { return t < tp.t; }) -
                               all.begin());
  i0 = i0 == 0 ? 0 : i0 - 1;
  std::size_t i1 =
      static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), t_to_, cmp_t) - all.begin());
  i1 = std::min(i1, all.size() - 1);
  i1 = std::max(i1, i0);
  points_.assign(all.begin() + static_cast<std::ptrdiff_t>(i0),
                 all.begin() + static_cast<std::ptrdiff_t>(i1 + 1));

  centre_box_ = box_of(points_.front().p, points_.front().p);
  for (const TimedPoint& tp : points_) {
    centre_box_.min = centre_box_.min.cwiseMin(tp.p);
    centre_box_.max = centre_box_.max.cwiseMax(tp.p);
  }
  for (std::size_t first = 0; first + 1 < points_.size(); first += kBlock) {
    const std::size_t last = std::min(first + kBlock, points_.size() - 1);
    Box b = box_of(points_[first].p, points_[first].p);
    for (std::size_t i = first; i <= last; ++i) {
      b.min = b.min.cwiseMin(points_[i].p);
      b.max = b.max.cwiseMax(points_[i].p);
    }
    blocks_.push_back(b);
    block_t0_.push_back(points_[first].t);
  }
}

bool ConstraintPath::maybe_near(const Vec2& p0, double t0, const Vec2& p1, double t1, double lo, double hi,
                                double r) const {
  Vec2 a = p0;
  Vec2 b = p1;
  if (t1 > t0 && std::isfinite(t1)) {
    const Vec2 v = (p1 - p0) / (t1 - t0);
    a = p0 + v * (lo - t0);
    b = p0 + v * (hi - t0);
  }
  const Box cand = box_of(a, b, r);
  const TimedPoint& first = points_.front();
  const TimedPoint& last = points_.back();
  if (lo <= first.t && !apart(cand, box_of(first.p, first.p))) return true;  // the wait before the path
  if (hi >= last.t && !apart(cand, box_of(last.p, last.p))) return true;     // the park after it
  // The block that contains lo is the last one starting at or before it.
  auto j =
      static_cast<std::size_t>(std::upper_bound(block_t0_.begin(), block_t0_.end(), lo) - block_t0_.begin());
  j = j == 0 ? 0 : j - 1;
  for (; j < blocks_.size() && block_t0_[j] <= hi; ++j)
    if (!apart(cand, blocks_[j])) return true;
  return false;
}

std::optional<TimeInterval> ConstraintPath::scan(const Vec2& p0, double t0, const Vec2& p1, double t1,
                                                 double r, bool first_only,
                                                 std::vector<TimeInterval>* all) const {
  // Cheapest rejects first: disjoint time windows, boxes apart over the whole
  // window, then the boxes of the blocks of pieces that meet the motion's time.
  const double lo = std::max(t0, t_from_);
  const double hi = std::min(t1, t_to_);
  if (!(lo <= hi)) return std::nullopt;
  const Box window{centre_box_.min - Vec2(r, r), centre_box_.max + Vec2(r, r)};
  if (apart(box_of(p0, p1), window)) return std::nullopt;
  if (!maybe_near(p0, t0, p1, t1, lo, hi, r)) return std::nullopt;
  return scan_motion(points_, &blocks_, t_from_, t_to_, r, p0, t0, p1, t1, first_only, all);
}

std::optional<TimeInterval> ConstraintPath::overlap(const Vec2& p0, double t0, const Vec2& p1, double t1,
                                                    double r) const {
  check_motion("ConstraintIndex::overlap", p0, t0, p1, t1);
  return scan(p0, t0, p1, t1, r, false);
}

bool ConstraintPath::violated(const Vec2& p0, double t0, const Vec2& p1, double t1, double r) const {
  check_motion("ConstraintIndex::violated", p0, t0, p1, t1);
  return scan(p0, t0, p1, t1, r, true).has_value();
}

void ConstraintPath::parked_overlaps(const Vec2& p, double t_lo, double r,
                                     std::vector<TimeInterval>& out) const {
  check_motion("ConstraintIndex::parked_overlaps", p, t_lo, p, t_lo);
  // One walk over the pieces from t_lo on gives every maximal overlap in turn.
  scan(p, t_lo, p, kInfinity, r, false, &out);
}

void ConstraintPath::blocked_departures(const Vec2& a, const Vec2& b, double duration, double y_lo,
                                        double y_hi, double r, std::vector<TimeInterval>& out) const {
  if (!finite(a) || !finite(b) || !(duration > 0.0) || !std::isfinite(duration) || !std::isfinite(y_lo) ||
      !(y_lo <= y_hi)) {
    std::ostringstream msg;
    msg << "ConstraintIndex::blocked_departures: needs finite points, a duration > 0 and y_lo <= y_hi (got "
        << duration << ", [" << y_lo << ", " << y_hi << "])";
    throw std::invalid_argument(msg.str());
  }
  // The motion's times, clipped to the window.
  const double lo = std::max(y_lo, t_from_);
  const double hi = std::min(y_hi + duration, t_to_);
  if (!(lo <= hi)) return;
  const Box cand = box_of(a, b, r);
  if (apart(cand, Box{centre_box_.min - Vec2(r, r), centre_box_.max + Vec2(r, r)})) return;
  const Vec2 u = (b - a) / duration;
  const std::size_t n = points_.size();
  // Piece k as in piece_at: 0 waits at the first point, n parks at the last.
  const auto first_after = std::upper_bound(points_.begin(), points_.end(), lo,
                                            [](double t, const TimedPoint& tp) { return t < tp.t; });
  for (auto k = static_cast<std::size_t>(first_after - points_.begin()); k <= n; ++k) {
    const double s0 = std::max(lo, k == 0 ? -kInfinity : points_[k - 1].t);
    if (s0 > hi) break;
    double s1 = std::min(hi, k == n ? kInfinity : points_[k].t);
    if (k > 0 && k < n) {
      const std::size_t j = (k - 1) / kBlock;
      if (apart(cand, blocks_[j])) {
        k = std::min((j + 1) * kBlock, n - 1);  // the block's last piece; the loop moves past it
        continue;
      }
    }
    if (s1 < s0) continue;
    // The piece's own box: most pieces of a block near the motion are not.
    const Vec2& q0 = points_[k == 0 ? 0 : k - 1].p;
    const Vec2& q1 = points_[k < n ? k : n - 1].p;
    if (apart(cand, box_of(q0, q1))) continue;
    Vec2 centre = points_[k == 0 ? 0 : k - 1].p;
    Vec2 w = Vec2::Zero();
    if (k > 0 && k < n) {
      const TimedPoint& p0 = points_[k - 1];
      const TimedPoint& p1 = points_[k];
      if (p1.t > p0.t) w = (p1.p - p0.p) / (p1.t - p0.t);
      centre = p0.p + w * (s0 - p0.t);
    } else if (k == n) {
      centre = points_[n - 1].p;
    }
    if (w == Vec2::Zero()) {
      // A still disk (a wait, or the park) from s0 to the piece's own end
      // (not cut at the query's horizon: a park lasts for ever): the motion
      // comes within r of it over the same stretch [tau_lo, tau_hi] after any
      // departure, so y is blocked exactly when [y + tau_lo, y + tau_hi] meets
      // the piece. Closed form at any length, where the general case below
      // loses its precision once the piece dwarfs the motion.
      const double end = std::min(t_to_, k == n ? kInfinity : points_[k].t);
      const std::optional<TimeInterval> tau = linear_overlap(a - centre, u, 0.0, duration, r);
      if (!tau) continue;
      const TimeInterval abs{s0 - tau->hi, end < kInfinity ? end - tau->lo : kInfinity};
      if (abs.hi >= y_lo && abs.lo <= y_hi) out.push_back(abs);
      continue;
    }
    // A moving piece (finite, within one segment of the path).
    const std::optional<TimeInterval> y = departure_overlap(a - centre, u, w, duration, 0.0, s1 - s0, r);
    if (!y) continue;
    const TimeInterval abs{s0 + y->lo, s0 + y->hi};
    if (abs.hi >= y_lo && abs.lo <= y_hi) out.push_back(abs);
  }
}

ConstraintIndex::ConstraintIndex(const Constraint& c, double radius)
    : ConstraintIndex(std::make_shared<const ConstraintPath>(c.path, c.t_from, c.t_to, "ConstraintIndex"),
                      radius) {}

ConstraintIndex::ConstraintIndex(std::shared_ptr<const ConstraintPath> path, double radius)
    : path_(std::move(path)), radius_(radius) {
  check_radius("ConstraintIndex", radius);
  const Box& c = path_->centre_box();
  window_box_ = {c.min - Vec2(radius_, radius_), c.max + Vec2(radius_, radius_)};
}

std::optional<TimeInterval> ConstraintIndex::overlap(const Vec2& p0, double t0, const Vec2& p1,
                                                     double t1) const {
  return path_->overlap(p0, t0, p1, t1, radius_);
}

bool ConstraintIndex::violated(const Vec2& p0, double t0, const Vec2& p1, double t1) const {
  return path_->violated(p0, t0, p1, t1, radius_);
}

bool ConstraintIndex::parked_violates(const Vec2& p, double t_arrive) const {
  return violated(p, t_arrive, p, std::numeric_limits<double>::infinity());
}

}  // namespace cecbs
