#include "shaped_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "cecbs/collision/relative_motion.hpp"

namespace cecbs {

namespace {

const Body& checked_body(const Constraint& c) {
  if (!c.body) throw std::invalid_argument("ShapedConstraintIndex: the constraint has no body");
  return *c.body;
}

double reject_radius(const Body& self, const Body& other) {
  const double r = self.bounding_radius() + other.bounding_radius();
  return r + ShapedConstraintIndex::kBoundingSlack * std::max(1.0, r);
}

// The pose at time s of a linear motion from a (t_a) to b (t_b); a before and
// during a motion of zero duration, b after a finite one.
Pose pose_between(const Pose& a, double t_a, const Pose& b, double t_b, double s) {
  if (!(t_b > t_a) || !std::isfinite(t_b)) return a;
  const double w = std::clamp((s - t_a) / (t_b - t_a), 0.0, 1.0);
  return {a.p + w * (b.p - a.p), a.theta + w * (b.theta - a.theta)};
}

}  // namespace

ShapedConstraintIndex::ShapedConstraintIndex(const Constraint& c, const Body& self)
    : bounding_(c, reject_radius(self, checked_body(c))),
      self_(self),
      other_(*c.body),
      r_reject_(reject_radius(self, *c.body)) {}

ShapedConstraintIndex::ShapedConstraintIndex(std::shared_ptr<const ConstraintPath> path, const Body& other,
                                             const Body& self)
    : bounding_(std::move(path), reject_radius(self, other)),
      self_(self),
      other_(other),
      r_reject_(reject_radius(self, other)) {}

// The path's points that meet the window (ConstraintPath::points) give the
// other body's poses over the window exactly as the whole path does.
Pose ShapedConstraintIndex::other_at(double t) const {
  const std::vector<TimedPoint>& pts = bounding_.path().points();
  if (t <= pts.front().t) return {pts.front().p, pts.front().theta};
  if (t >= pts.back().t) return {pts.back().p, pts.back().theta};
  const auto after =
      std::upper_bound(pts.begin(), pts.end(), t, [](double s, const TimedPoint& tp) { return s < tp.t; });
  const TimedPoint& b = *after;
  const TimedPoint& a = *(after - 1);
  return pose_between({a.p, a.theta}, a.t, {b.p, b.theta}, b.t, t);
}

bool ShapedConstraintIndex::piece_touches(const Pose& i0, const Pose& i1, double s0, double s1) const {
  const Pose j0 = other_at(s0);
  if (s1 == s0) {
    // A static check: both bodies held still over a unit of time.
    return first_contact(self_, i0, i0, other_, j0, j0, s0, s0 + 1.0).has_value();
  }
  const Pose j1 = other_at(s1);
  const Vec2 d0 = i0.p - j0.p;
  const Vec2 v = ((i1.p - j1.p) - d0) / (s1 - s0);
  if (!linear_overlap(d0, v, s0, s1, r_reject_)) return false;
  return first_contact(self_, i0, i1, other_, j0, j1, s0, s1).has_value();
}

bool ShapedConstraintIndex::violated(const Pose& a, double t_a, const Pose& b, double t_b) const {
  if (!bounding_.violated(a.p, t_a, b.p, t_b)) return false;
  const double lo = std::max(t_a, t_from());
  const double hi = std::min(t_b, t_to());
  if (t_b == t_a) return piece_touches(a, a, lo, lo) || piece_touches(b, b, lo, lo);
  // Breakpoints: the window's ends and the path's times strictly inside it.
  // After the path's last time (and for a parked agent after its arrival)
  // nothing moves any more, so an infinite end is one static check there.
  const std::vector<TimedPoint>& pts = bounding_.path().points();
  std::vector<double> times{lo};
  const auto first =
      std::upper_bound(pts.begin(), pts.end(), lo, [](double s, const TimedPoint& tp) { return s < tp.t; });
  for (auto it = first; it != pts.end() && it->t < hi; ++it)
    if (it->t > times.back()) times.push_back(it->t);
  if (std::isfinite(hi) && hi > times.back()) times.push_back(hi);
  if (times.size() == 1) times.push_back(times.back());
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const Pose i0 = pose_between(a, t_a, b, t_b, times[k]);
    const Pose i1 = pose_between(a, t_a, b, t_b, times[k + 1]);
    if (piece_touches(i0, i1, times[k], times[k + 1])) return true;
  }
  if (!std::isfinite(hi)) {
    const Pose still = pose_between(a, t_a, b, t_b, times.back());
    if (piece_touches(still, still, times.back(), times.back())) return true;
  }
  return false;
}

}  // namespace cecbs
