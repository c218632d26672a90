#include "cecbs/core/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "cecbs/core/kinematics.hpp"

namespace cecbs {

Trajectory::Trajectory(std::vector<TimedPoint> points, Segments segments)
    : points_(std::move(points)), segments_(segments) {}

Trajectory Trajectory::from_polyline(const std::vector<Vec2>& polyline, double speed, double t0) {
  if (polyline.empty()) throw std::invalid_argument("Trajectory::from_polyline: empty polyline");
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    std::ostringstream msg;
    msg << "Trajectory::from_polyline: speed must be finite and > 0 (got " << speed << ")";
    throw std::invalid_argument(msg.str());
  }
  std::vector<TimedPoint> pts;
  pts.reserve(polyline.size());
  double s = 0.0;
  pts.push_back({polyline.front(), t0});
  for (std::size_t k = 1; k < polyline.size(); ++k) {
    s += (polyline[k] - polyline[k - 1]).norm();
    pts.push_back({polyline[k], t0 + s / speed});
  }
  return Trajectory(std::move(pts));
}

std::size_t Trajectory::segment_at(double t) const {
  if (points_.size() < 2) return 0;
  // First point with time > t; the segment ends there.
  auto it = std::upper_bound(points_.begin(), points_.end(), t,
                             [](double tt, const TimedPoint& q) { return tt < q.t; });
  std::size_t hi = static_cast<std::size_t>(it - points_.begin());
  if (hi == 0) return 0;
  if (hi >= points_.size()) return points_.size() - 2;
  return hi - 1;
}

namespace {

// One field of the trajectory at time t: the first point's value up to its
// time, the last point's from its time on, linear on segment k in between (the
// later point's value on a zero-duration segment).
template <class T>
T value_at(const std::vector<TimedPoint>& pts, std::size_t k, double t, T TimedPoint::*field) {
  if (t <= pts.front().t) return pts.front().*field;
  if (t >= pts.back().t) return pts.back().*field;
  const TimedPoint& a = pts[k];
  const TimedPoint& b = pts[k + 1];
  const double dt = b.t - a.t;
  if (dt <= 0.0) return b.*field;
  const double u = std::clamp((t - a.t) / dt, 0.0, 1.0);
  return T(a.*field + u * (b.*field - a.*field));
}

}  // namespace

Vec2 Trajectory::position_at(double t) const {
  if (points_.empty()) throw std::logic_error("Trajectory::position_at: empty trajectory");
  const std::size_t k = segment_at(t);
  if (!follows_arcs() || t <= points_.front().t || t >= points_.back().t)
    return value_at(points_, k, t, &TimedPoint::p);
  const TimedPoint& a = points_[k];
  const TimedPoint& b = points_[k + 1];
  const double dt = b.t - a.t;
  if (dt <= 0.0) return b.p;
  const double u = std::clamp((t - a.t) / dt, 0.0, 1.0);
  return arc_pose({a.p, a.theta}, {b.p, b.theta}, u).p;
}

double Trajectory::heading_at(double t) const {
  if (points_.empty()) throw std::logic_error("Trajectory::heading_at: empty trajectory");
  return value_at(points_, segment_at(t), t, &TimedPoint::theta);
}

double Trajectory::segment_length(std::size_t k) const {
  const TimedPoint& a = points_[k];
  const TimedPoint& b = points_[k + 1];
  if (follows_arcs()) return arc_length(a.p, b.p, b.theta - a.theta);
  return (b.p - a.p).norm();
}

double Trajectory::length() const {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < points_.size(); ++k) s += segment_length(k);
  return s;
}

double Trajectory::length_until(double t) const {
  if (points_.size() < 2 || t <= points_.front().t) return 0.0;
  if (t >= points_.back().t) return length();
  const std::size_t k = segment_at(t);
  double s = 0.0;
  for (std::size_t i = 0; i < k; ++i) s += segment_length(i);
  const TimedPoint& a = points_[k];
  const TimedPoint& b = points_[k + 1];
  if (!follows_arcs()) return s + (position_at(t) - a.p).norm();
  // Constant speed along the arc: the fraction of its time is the fraction of its length.
  const double dt = b.t - a.t;
  return s + (dt > 0.0 ? std::clamp((t - a.t) / dt, 0.0, 1.0) : 1.0) * segment_length(k);
}

std::optional<std::string> Trajectory::check() const {
  if (points_.empty()) return std::string("trajectory has no points");
  // Messages are built only on failure: this runs on every trajectory the
  // planner and the validator see.
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const TimedPoint& q = points_[k];
    if (!std::isfinite(q.p.x()) || !std::isfinite(q.p.y()) || !std::isfinite(q.t) ||
        !std::isfinite(q.theta)) {
      std::ostringstream msg;
      msg << "point " << k << " is not finite";
      return msg.str();
    }
    if (k == 0) continue;
    const TimedPoint& prev = points_[k - 1];
    if (q.t < prev.t) {
      std::ostringstream msg;
      msg << "time decreases at point " << k << " (" << prev.t << " -> " << q.t << ")";
      return msg.str();
    }
    if (q.t == prev.t && q.p != prev.p) {
      std::ostringstream msg;
      msg << "point " << k << " jumps " << (q.p - prev.p).norm() << " in zero time at t=" << q.t;
      return msg.str();
    }
    if (!(std::abs(q.theta - prev.theta) < std::numbers::pi)) {
      std::ostringstream msg;
      msg << "heading turns by " << q.theta - prev.theta << " rad (not less than pi) at point " << k
          << " (theta must be unwrapped)";
      return msg.str();
    }
  }
  return std::nullopt;
}

namespace {

// Whether the chord from a to b points within max_turn of every heading of pts[i..j].
bool chord_follows_headings(const std::vector<TimedPoint>& pts, std::size_t i, std::size_t j,
                            double max_turn) {
  if (!std::isfinite(max_turn)) return true;
  const Vec2 d = pts[j].p - pts[i].p;
  const double direction = std::atan2(d.y(), d.x());
  for (std::size_t m = i; m <= j; ++m) {
    const double off = std::remainder(pts[m].theta - direction, 2.0 * std::numbers::pi);
    if (!(std::abs(off) <= max_turn)) return false;
  }
  return true;
}

// Marks in `keep` the points of pts[first..last] (one run of motion) that the
// chords between kept points need (Douglas-Peucker, without recursion).
void mark_needed(const std::vector<TimedPoint>& pts, std::size_t first, std::size_t last, double tolerance,
                 double max_turn, const std::function<bool(const TimedPoint&, const TimedPoint&)>& keep_chord,
                 std::vector<char>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> spans{{first, last}};
  while (!spans.empty()) {
    const auto [i, j] = spans.back();
    spans.pop_back();
    if (j - i < 2) continue;
    std::size_t worst = i + 1;
    double worst_d = -1.0;
    for (std::size_t m = i + 1; m < j; ++m) {
      const double d = point_segment_distance(pts[m].p, pts[i].p, pts[j].p);
      if (d > worst_d) {
        worst_d = d;
        worst = m;
      }
    }
    if (worst_d <= tolerance && chord_follows_headings(pts, i, j, max_turn) &&
        (!keep_chord || keep_chord(pts[i], pts[j])))
      continue;
    keep[worst] = 1;
    spans.emplace_back(i, worst);
    spans.emplace_back(worst, j);
  }
}

}  // namespace

Trajectory thinned(const Trajectory& tr, double tolerance, double max_turn,
                   const std::function<bool(const TimedPoint&, const TimedPoint&)>& keep_chord) {
  const std::vector<TimedPoint>& pts = tr.points();
  if (pts.size() < 3 || tr.follows_arcs()) return tr;
  // Runs of motion end at waits; their ends are kept.
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k)
    if (pts[k].p == pts[k + 1].p) keep[k] = keep[k + 1] = 1;
  for (std::size_t first = 0; first + 1 < pts.size();) {
    std::size_t last = first + 1;
    while (!keep[last]) ++last;
    mark_needed(pts, first, last, tolerance, max_turn, keep_chord, keep);
    first = last;
  }
  std::vector<TimedPoint> out;
  out.reserve(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (keep[k]) out.push_back(pts[k]);
  return Trajectory(std::move(out));
}

Trajectory between(const Trajectory& tr, double t0, double t1) {
  if (tr.empty()) throw std::invalid_argument("between: empty trajectory");
  if (std::isnan(t0) || std::isnan(t1) || t0 > t1) {
    std::ostringstream msg;
    msg << "between: bad window [" << t0 << ", " << t1 << "]";
    throw std::invalid_argument(msg.str());
  }
  std::vector<TimedPoint> pts{{tr.position_at(t0), t0, tr.heading_at(t0)}};
  for (const TimedPoint& q : tr.points())
    if (q.t > t0 && q.t < t1) pts.push_back(q);
  pts.push_back({tr.position_at(t1), t1, tr.heading_at(t1)});
  return Trajectory(std::move(pts), tr.segments());
}

namespace {

// The arcs of a car's schedule cut into parts(a, b) equal chords each, the
// extra points on the arcs at their times, as straight segments.
template <class Parts>
Trajectory cut_arcs(const Trajectory& tr, const Parts& parts) {
  if (!tr.follows_arcs() || tr.empty()) return Trajectory(tr.points());
  const std::vector<TimedPoint>& pts = tr.points();
  std::vector<TimedPoint> out{pts.front()};
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const TimedPoint& a = pts[k];
    const TimedPoint& b = pts[k + 1];
    const int n = a.p == b.p || a.theta == b.theta ? 1 : std::max(1, parts(a, b));
    for (int m = 1; m < n; ++m) {
      const double u = static_cast<double>(m) / n;
      const Pose q = arc_pose({a.p, a.theta}, {b.p, b.theta}, u);
      out.push_back({q.p, a.t + u * (b.t - a.t), q.theta});
    }
    out.push_back(b);
  }
  return Trajectory(std::move(out));
}

}  // namespace

Trajectory drawn_path(const Trajectory& tr, double max_turn) {
  return cut_arcs(tr, [max_turn](const TimedPoint& a, const TimedPoint& b) {
    return static_cast<int>(std::ceil(std::abs(b.theta - a.theta) / max_turn));
  });
}

Trajectory chorded(const Trajectory& tr, double tolerance) {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    std::ostringstream msg;
    msg << "chorded: tolerance must be finite and > 0 (got " << tolerance << ")";
    throw std::invalid_argument(msg.str());
  }
  return cut_arcs(tr, [tolerance](const TimedPoint& a, const TimedPoint& b) {
    // An arc strays from its chord at most by its bulge (at its middle, in
    // time too): rho (1 - cos(phi / 2)) at radius rho and turn phi.
    if (arc_bulge({a.p, a.theta}, {b.p, b.theta}) <= tolerance) return 1;
    const double turn = std::abs(b.theta - a.theta);
    const double rho = (b.p - a.p).norm() / (2.0 * std::sin(0.5 * turn));
    const double part = 2.0 * std::acos(std::max(-1.0, 1.0 - tolerance / rho));
    return static_cast<int>(std::ceil(turn / part));
  });
}

}  // namespace cecbs
