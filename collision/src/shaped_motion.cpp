#include "cecbs/collision/shaped_motion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cecbs/collision/relative_motion.hpp"
#include "cecbs/core/convex_polygon.hpp"
#include "shaped_advance.hpp"

namespace cecbs {

namespace {

void require_finite(const Pose& q, const char* name) {
  if (q.p.allFinite() && std::isfinite(q.theta)) return;
  std::ostringstream msg;
  msg << "first_contact: pose " << name << " = (" << q.p.x() << ", " << q.p.y() << ", " << q.theta
      << ") is not finite";
  throw std::invalid_argument(msg.str());
}

// Exact distance of two bodies at their poses (0 when touching or overlapping).
double body_distance(const Body& bi, const Pose& qi, const Body& bj, const Pose& qj) {
  if (bi.is_disk() && bj.is_disk()) return std::max(0.0, (qi.p - qj.p).norm() - bi.radius() - bj.radius());
  if (bi.is_disk())
    return std::max(0.0, convex_point_distance(bj.outline(qj.p, qj.theta), qi.p) - bi.radius());
  if (bj.is_disk())
    return std::max(0.0, convex_point_distance(bi.outline(qi.p, qi.theta), qj.p) - bj.radius());
  return convex_distance(bi.outline(qi.p, qi.theta), bj.outline(qj.p, qj.theta));
}

}  // namespace

Pose interpolate(const Pose& a, const Pose& b, double s) {
  return Pose{a.p + s * (b.p - a.p), a.theta + s * (b.theta - a.theta)};
}

std::optional<double> first_contact(const Body& body_i, const Pose& i0, const Pose& i1, const Body& body_j,
                                    const Pose& j0, const Pose& j1, double t0, double t1) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || t0 > t1) {
    std::ostringstream msg;
    msg << "first_contact: need finite t0 <= t1 (got " << t0 << ", " << t1 << ")";
    throw std::invalid_argument(msg.str());
  }
  require_finite(i0, "i0");
  require_finite(i1, "i1");
  require_finite(j0, "j0");
  require_finite(j1, "j1");
  if (body_i.is_disk() && body_j.is_disk()) {
    // Relative motion d(t) = d0 + v (t - t0): the closed form of first_conflict.
    const double dt = t1 - t0;
    const Vec2 d0 = i0.p - j0.p;
    const Vec2 v = dt > 0.0 ? Vec2(((i1.p - i0.p) - (j1.p - j0.p)) / dt) : Vec2::Zero();
    const auto iv = linear_overlap(d0, v, t0, t1, body_i.radius() + body_j.radius());
    if (!iv) return std::nullopt;
    return iv->lo;
  }
  const double eps = kShapedClearance * (body_i.bounding_radius() + body_j.bounding_radius());
  const double lipschitz = detail::motion_bound(body_i, i0, i1) + detail::motion_bound(body_j, j0, j1);
  const auto distance = [&](double s) {
    return body_distance(body_i, interpolate(i0, i1, s), body_j, interpolate(j0, j1, s));
  };
  const auto s = detail::advance(distance, t1 > t0 ? lipschitz : 0.0, eps, 2.0 * eps);
  if (!s) return std::nullopt;
  return t0 + *s * (t1 - t0);
}

namespace {

// Where a schedule's body is over the piece of time that starts at t (one
// segment, or parked): its pose at any time of that piece, how fast any of its
// points can move there, and the box that holds the body throughout.
struct SchedulePiece {
  double speed_bound = 0.0;  // [length per time unit]
  Vec2 lo;
  Vec2 hi;
};

SchedulePiece schedule_piece(const Body& body, const Trajectory& tr, double t_mid) {
  const double r = body.bounding_radius();
  SchedulePiece out;
  if (tr.size() < 2 || t_mid <= tr.front().t || t_mid >= tr.back().t) {
    const Vec2 p = tr.position_at(t_mid);
    out.lo = p.array() - r;
    out.hi = p.array() + r;
    return out;
  }
  const std::size_t k = tr.segment_at(t_mid);
  const TimedPoint& a = tr[k];
  const TimedPoint& b = tr[k + 1];
  const double dt = b.t - a.t;
  const Pose pa{a.p, a.theta};
  const Pose pb{b.p, b.theta};
  const double bound =
      tr.follows_arcs() ? detail::arc_motion_bound(body, pa, pb) : detail::motion_bound(body, pa, pb);
  out.speed_bound = dt > 0.0 ? bound / dt : 0.0;
  const double bulge = tr.follows_arcs() ? arc_bulge(pa, pb) : 0.0;
  out.lo = a.p.cwiseMin(b.p).array() - (r + bulge);
  out.hi = a.p.cwiseMax(b.p).array() + (r + bulge);
  return out;
}

Pose schedule_pose(const Trajectory& tr, double t) {
  return Pose{tr.position_at(t), tr.heading_at(t)};
}

}  // namespace

std::optional<double> first_schedule_contact(const Body& body_i, const Trajectory& ti, const Body& body_j,
                                             const Trajectory& tj, AtGoal at_goal) {
  if (ti.empty() || tj.empty()) throw std::invalid_argument("first_schedule_contact: empty schedule");
  double end = std::max(ti.end_time(), tj.end_time());
  if (at_goal == AtGoal::Vanish) end = std::min(ti.end_time(), tj.end_time());
  if (end < 0.0) return std::nullopt;
  std::vector<double> times{0.0, end};
  for (const Trajectory* tr : {&ti, &tj})
    for (const TimedPoint& q : tr->points())
      if (q.t > 0.0 && q.t < end) times.push_back(q.t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const double eps = kShapedClearance * (body_i.bounding_radius() + body_j.bounding_radius());
  const auto distance_at = [&](double t) {
    return body_distance(body_i, schedule_pose(ti, t), body_j, schedule_pose(tj, t));
  };
  if (!(distance_at(0.0) > 2.0 * eps)) return 0.0;
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const double t0 = times[k];
    const double t1 = times[k + 1];
    const double mid = 0.5 * (t0 + t1);
    const SchedulePiece pi = schedule_piece(body_i, ti, mid);
    const SchedulePiece pj = schedule_piece(body_j, tj, mid);
    if ((pi.lo.array() > pj.hi.array()).any() || (pj.lo.array() > pi.hi.array()).any()) continue;
    const double lipschitz = (pi.speed_bound + pj.speed_bound) * (t1 - t0);
    const auto distance = [&](double s) { return distance_at(t0 + s * (t1 - t0)); };
    if (const auto s = detail::advance(distance, lipschitz, eps, 2.0 * eps)) return t0 + *s * (t1 - t0);
  }
  return std::nullopt;
}

}  // namespace cecbs
