#include "cecbs/collision/shaped_motion.hpp"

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

}  // namespace cecbs
