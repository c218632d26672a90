// Corner arcs of every shape and the blocked ranges on a general arc
// (corner_arc.hpp).

#include "corner_arc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cecbs/core/convex_polygon.hpp"

namespace cecbs::disk_path {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = std::numbers::pi / 2.0;

// Local angle on the arc of the absolute direction x, in (-pi, pi].
double local_of(const CornerArc& arc, double x) {
  double a = x - arc.phi0;
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

void add_cut(const CornerArc& arc, double x, std::vector<double>& cuts) {
  const double a = local_of(arc, x);
  if (a > 0.0 && a < arc.span) cuts.push_back(a);
}

// The angles where the arc's circle meets the line n . p = d (n a unit vector).
void line_cuts(const CornerArc& arc, const Vec2& n, double d, std::vector<double>& cuts) {
  const double t = (d - n.dot(arc.c)) / arc.rho;
  if (!(std::abs(t) <= 1.0)) return;
  const double theta = std::atan2(n.y(), n.x()), beta = std::acos(t);
  add_cut(arc, theta - beta, cuts);
  add_cut(arc, theta + beta, cuts);
}

// The angles where the arc's circle meets the circle of radius `reach` about v.
void circle_cuts(const CornerArc& arc, const Vec2& v, double reach, std::vector<double>& cuts) {
  const Vec2 d = v - arc.c;
  const double dist = d.norm();
  if (dist <= 0.0) return;
  const double k = (arc.rho * arc.rho + dist * dist - reach * reach) / (2.0 * arc.rho * dist);
  if (!(std::abs(k) <= 1.0)) return;
  const double theta = std::atan2(d.y(), d.x()), beta = std::acos(k);
  add_cut(arc, theta - beta, cuts);
  add_cut(arc, theta + beta, cuts);
}

Vec2 arc_point(const CornerArc& arc, double a) {
  return arc.c + arc.rho * Vec2(std::cos(arc.phi0 + a), std::sin(arc.phi0 + a));
}

// The open ranges of local angles where blocked(point) holds, given every angle
// in (0, span) where it may change: between two consecutive cuts it is constant,
// so its value at the middle decides. A range from 0 (to span) starts at -inf
// (ends at +inf), as for the closed forms.
template <class Blocked>
void cut_ranges(const CornerArc& arc, std::vector<double> cuts, Blocked&& blocked,
                std::vector<Interval>& out) {
  cuts.push_back(0.0);
  cuts.push_back(arc.span);
  std::sort(cuts.begin(), cuts.end());
  bool open = false;
  double lo = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double x0 = cuts[i], x1 = cuts[i + 1];
    if (!(x1 > x0)) continue;
    const bool b = blocked(arc_point(arc, 0.5 * (x0 + x1)));
    if (b && !open) lo = x0;
    if (!b && open) out.push_back({lo <= 0.0 ? -kInf : lo, x0});
    open = b;
  }
  if (open) out.push_back({lo <= 0.0 ? -kInf : lo, kInf});
}

// The outline of a box or polygon, counter-clockwise.
std::vector<Vec2> outline(const Obstacle& o) {
  return o.is_box() ? rect_polygon(o.box()) : o.vertices();
}

}  // namespace

Vec2 rect_corner(const Rect& rc, int quadrant) {
  switch (quadrant) {
    case 0:
      return rc.max;
    case 1:
      return {rc.min.x(), rc.max.y()};
    case 2:
      return rc.min;
    default:
      return {rc.max.x(), rc.min.y()};
  }
}

int corner_count(const Obstacle& o) {
  return o.is_polygon() ? static_cast<int>(o.vertices().size()) : 4;
}

CornerArc corner_arc_of(const Obstacle& o, int k, double r) {
  CornerArc arc;
  if (!o.is_polygon()) {
    static const Vec2 axes[4] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};
    arc.c = o.is_box() ? rect_corner(o.box(), k) : o.center();
    arc.rho = o.is_box() ? r : o.radius() + r;
    arc.quadrant = k;
    arc.phi0 = k * kHalfPi;
    arc.span = kHalfPi;
    arc.first = axes[k];
    arc.last = axes[(k + 1) % 4];
    return arc;
  }
  const std::vector<Vec2>& v = o.vertices();
  const std::size_t n = v.size(), i = static_cast<std::size_t>(k);
  const Vec2 e_in = v[i] - v[(i + n - 1) % n], e_out = v[(i + 1) % n] - v[i];
  arc.c = v[i];
  arc.rho = r;
  arc.first = Vec2(e_in.y(), -e_in.x()).normalized();
  arc.last = Vec2(e_out.y(), -e_out.x()).normalized();
  arc.phi0 = std::atan2(arc.first.y(), arc.first.x());
  arc.span = std::atan2(cross(e_in, e_out), e_in.dot(e_out));  // the turn at a convex vertex, in (0, pi)
  return arc;
}

// Angles where the arc point c + rho u(phi0 + a) is closer than `reach` to p, for
// any reach (a circle obstacle of radius R blocks within R + r_in of its centre):
// the range about the direction of p, with its copies a turn either way, since
// it may be wider than pi and meet the arc from both sides.
void wide_disk_range(const CornerArc& arc, double reach, const Vec2& p, std::vector<Interval>& out) {
  const Vec2 d = p - arc.c;
  const double dist = d.norm();
  if (dist <= 0.0) {
    if (arc.rho < reach) out.push_back({-kInf, kInf});
    return;
  }
  const double k = (arc.rho * arc.rho + dist * dist - reach * reach) / (2.0 * arc.rho * dist);
  if (k >= 1.0) return;
  if (k <= -1.0) {
    out.push_back({-kInf, kInf});
    return;
  }
  const double beta = std::acos(k);
  const double m = std::atan2(d.y(), d.x()) - arc.phi0;
  for (double turn : {-2.0, 0.0, 2.0})
    out.push_back({m + turn * std::numbers::pi - beta, m + turn * std::numbers::pi + beta});
}

// Angles where the arc point is closer than r_in to the box or polygon o: the
// boundary of that open set lies on the edge lines pushed out by r_in and the
// circles of radius r_in about the vertices.
void outline_ranges(const CornerArc& arc, const Obstacle& o, double r_in, std::vector<Interval>& out) {
  const std::vector<Vec2> v = outline(o);
  std::vector<double> cuts;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 e = v[(k + 1) % v.size()] - v[k];
    const double len = e.norm();
    if (len > 0.0) {
      const Vec2 n(e.y() / len, -e.x() / len);  // outward: the outline is counter-clockwise
      line_cuts(arc, n, n.dot(v[k]) + r_in, cuts);
    }
    circle_cuts(arc, v[k], r_in, cuts);
  }
  cut_ranges(
      arc, std::move(cuts), [&](const Vec2& p) { return o.distance(p) < r_in; }, out);
}

bool in_shrunk_bounds(const Rect& b, double r_in, const Vec2& p) {
  return p.x() - b.min.x() >= r_in && b.max.x() - p.x() >= r_in && p.y() - b.min.y() >= r_in &&
         b.max.y() - p.y() >= r_in;
}

void bounds_ranges(const CornerArc& arc, const Rect& bounds, double r_in, std::vector<Interval>& out) {
  std::vector<double> cuts;
  line_cuts(arc, Vec2(1.0, 0.0), bounds.min.x() + r_in, cuts);
  line_cuts(arc, Vec2(1.0, 0.0), bounds.max.x() - r_in, cuts);
  line_cuts(arc, Vec2(0.0, 1.0), bounds.min.y() + r_in, cuts);
  line_cuts(arc, Vec2(0.0, 1.0), bounds.max.y() - r_in, cuts);
  cut_ranges(
      arc, std::move(cuts), [&](const Vec2& p) { return !in_shrunk_bounds(bounds, r_in, p); }, out);
}

}  // namespace cecbs::disk_path
