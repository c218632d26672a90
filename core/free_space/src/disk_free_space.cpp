// The free space of a disk centre among obstacles: the permissive point,
// segment and corner-arc tests of disk_shortest_path.hpp for every shape, over
// a uniform grid.

#include "disk_free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace cecbs::disk_path {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = std::numbers::pi / 2.0;
// Leeway at each end of a blocked angle range: float error of asin/acos is far
// below it, and it only ever makes the arcs freer.
constexpr double kAngleLeeway = 1e-12;

double point_rect_distance2(const Vec2& p, const Rect& rc) {
  return (p - rc.clamp(p)).squaredNorm();
}

double point_segment_distance2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).squaredNorm();
}

// dist(segment, rectangle) < r: for disjoint convex sets the distance is taken
// at a vertex of one of them, so the ends against the box and the box corners
// against the segment decide.
bool segment_near_rect(const Vec2& a, const Vec2& b, const Rect& rc, double r) {
  const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  if (lo.x() >= rc.max.x() + r || hi.x() <= rc.min.x() - r || lo.y() >= rc.max.y() + r ||
      hi.y() <= rc.min.y() - r)
    return false;
  if (segment_intersects_rect(a, b, rc)) return true;
  const double r2 = r * r;
  if (point_rect_distance2(a, rc) < r2 || point_rect_distance2(b, rc) < r2) return true;
  for (int q = 0; q < 4; ++q)
    if (point_segment_distance2(rect_corner(rc, q), a, b) < r2) return true;
  return false;
}

// One coordinate along the quarter arc of corner quadrant q: c0 + r * s * h(a)
// with h = cos or sin of the local angle a in [0, pi/2] (so it is monotone).
struct Coordinate {
  double c0;
  double s;
  bool cosine;
};

Coordinate arc_x(int q, const Vec2& c) {
  const bool cosine = q % 2 == 0;
  return {c.x(), q == 0 || q == 3 ? 1.0 : -1.0, cosine};
}
Coordinate arc_y(int q, const Vec2& c) {
  const bool cosine = q % 2 == 1;
  return {c.y(), q == 0 || q == 1 ? 1.0 : -1.0, cosine};
}

// The open range of local angles where lo < coordinate < hi (empty: lo >= hi).
// -inf / +inf ends stand for "from 0" / "to pi/2 inclusive".
Interval preimage(const Coordinate& k, double r, double lo, double hi) {
  double t_lo = (lo - k.c0) / r, t_hi = (hi - k.c0) / r;
  if (k.s < 0.0) {
    const double flipped_lo = -t_hi;
    t_hi = -t_lo;
    t_lo = flipped_lo;
  }
  // h ranges over [0, 1] on the quarter.
  if (t_lo >= 1.0 || t_hi <= 0.0 || t_lo >= t_hi) return {0.0, 0.0};
  if (k.cosine)  // decreasing: h > t_lo <=> a < acos(t_lo); h < t_hi <=> a > acos(t_hi)
    return {t_hi > 1.0 ? -kInf : std::acos(t_hi), t_lo < 0.0 ? kInf : std::acos(t_lo)};
  return {t_lo < 0.0 ? -kInf : std::asin(t_lo), t_hi > 1.0 ? kInf : std::asin(t_hi)};
}

Interval intersect(const Interval& u, const Interval& v) {
  return {std::max(u.lo, v.lo), std::min(u.hi, v.hi)};
}

// Angles where the arc point is inside the open box (x_lo, x_hi) x (y_lo, y_hi).
Interval box_range(int q, const Vec2& c, double r, double x_lo, double x_hi, double y_lo, double y_hi) {
  return intersect(preimage(arc_x(q, c), r, x_lo, x_hi), preimage(arc_y(q, c), r, y_lo, y_hi));
}

// Angles where the arc point c + r u(phi0 + a) is closer than r_in to p:
// |r u - d|^2 < r_in^2 <=> cos(phi - theta) > (r^2 + D^2 - r_in^2) / (2 r D), d = p - c.
// As r_in < r the bound is positive, the range is narrower than pi and meets the
// quarter in one piece once centred next to it.
Interval disk_range(int q, const Vec2& c, double r, double r_in, const Vec2& p) {
  const Vec2 d = p - c;
  const double dist = d.norm();
  if (dist <= 0.0) return {0.0, 0.0};
  const double k = (r * r + dist * dist - r_in * r_in) / (2.0 * r * dist);
  if (k >= 1.0) return {0.0, 0.0};
  const double beta = std::acos(std::max(k, -1.0));
  double m = std::atan2(d.y(), d.x()) - q * kHalfPi;
  while (m - kHalfPi / 2.0 > std::numbers::pi) m -= 2.0 * std::numbers::pi;
  while (m - kHalfPi / 2.0 < -std::numbers::pi) m += 2.0 * std::numbers::pi;
  return {m - beta, m + beta};
}

// Is every direction of the open quarter q outside the normal cone of b at c
// (c in b)? Then every point of the arc is closer than r to b (|P - c| = r and
// c is not P's nearest point of b), so the arc is blocked but for single points.
bool quarter_misses_normal_cone(const Rect& b, const Vec2& c, int q) {
  auto axis_admits = [](double v, double lo, double hi, bool positive) {
    if (lo == hi) return true;      // both signs are normal directions
    if (v == lo) return !positive;  // normals point to -axis
    if (v == hi) return positive;   // normals point to +axis
    return false;                   // inside the slab: only 0 is normal
  };
  return !axis_admits(c.x(), b.min.x(), b.max.x(), q == 0 || q == 3) ||
         !axis_admits(c.y(), b.min.y(), b.max.y(), q == 0 || q == 1);
}

// [0, span] minus the union of the open ranges: the closed pieces of positive length.
std::vector<Interval> complement(std::vector<Interval> blocked, double span) {
  std::sort(blocked.begin(), blocked.end(), [](const Interval& u, const Interval& v) { return u.lo < v.lo; });
  std::vector<Interval> free;
  double cur = 0.0;
  for (const Interval& b : blocked) {
    if (b.lo >= b.hi) continue;
    if (b.lo > cur && cur < span) free.push_back({cur, std::min(b.lo, span)});
    cur = std::max(cur, b.hi);
  }
  if (cur < span) free.push_back({cur, span});
  return free;
}

}  // namespace

RectGrid::RectGrid(const std::vector<Rect>& rects, const Rect& bounds, double margin) : origin_(bounds.min) {
  // About four cells per rectangle, so that a cell lists a handful of them.
  const double area = std::max(bounds.area(), 1e-300);
  const double target = std::clamp(4.0 * static_cast<double>(rects.size()), 1.0, 4e6);
  h_ = std::sqrt(area / target);
  nx_ = std::clamp(static_cast<int>(std::ceil(bounds.width() / h_)), 1, 1 << 12);
  ny_ = std::clamp(static_cast<int>(std::ceil(bounds.height() / h_)), 1, 1 << 12);
  h_ = std::max(bounds.width() / nx_, bounds.height() / ny_);
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  start_.assign(cells + 1, 0);
  auto for_cells = [&](const Rect& rc, auto&& f) {
    const int x0 = index(rc.min.x() - margin, origin_.x(), nx_),
              x1 = index(rc.max.x() + margin, origin_.x(), nx_);
    const int y0 = index(rc.min.y() - margin, origin_.y(), ny_),
              y1 = index(rc.max.y() + margin, origin_.y(), ny_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + x);
  };
  for (const Rect& rc : rects) for_cells(rc, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  items_.resize(static_cast<std::size_t>(start_[cells]));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < rects.size(); ++i)
    for_cells(rects[i],
              [&](std::size_t c) { items_[static_cast<std::size_t>(fill[c]++)] = static_cast<int>(i); });
}

int RectGrid::index(double v, double origin, int n) const {
  const double f = std::floor((v - origin) / h_);
  return f <= 0.0 ? 0 : (f >= n - 1 ? n - 1 : static_cast<int>(f));
}

FreeSpace::FreeSpace(const Map& map, double radius)
    : map_(&map),
      r_(radius),
      // Relative to the map, and never more than a millionth of the radius.
      slack_(std::min(1e-9 * std::max({1.0, map.bounds.width(), map.bounds.height()}), 1e-6 * radius)),
      r_in_(radius - slack_),
      grid_(bounding_boxes(map.obstacles), map.bounds, radius) {}

bool FreeSpace::in_bounds(const Vec2& p) const {
  return in_shrunk_bounds(map_->bounds, r_in_, p);
}

bool FreeSpace::point_free(const Vec2& p) const {
  if (!in_bounds(p)) return false;
  const double r2 = r_in_ * r_in_;
  return !grid_.any_in_box(p, p, [&](int i) {
    const Obstacle& o = map_->obstacles[static_cast<std::size_t>(i)];
    return o.is_box() ? point_rect_distance2(p, o.box()) < r2 : o.distance(p) < r_in_;
  });
}

bool FreeSpace::segment_free(const Vec2& a, const Vec2& b, Scratch& scratch) const {
  if (!in_bounds(a) || !in_bounds(b)) return false;
  scratch.next_test();
  // Pieces no longer than a cell: the boxes of the pieces cover the segment and
  // each meets at most 2 x 2 cells.
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / grid_.cell())));
  auto blocks = [&](int i) {
    if (!scratch.first_visit(i)) return false;
    const Obstacle& o = map_->obstacles[static_cast<std::size_t>(i)];
    return o.is_box() ? segment_near_rect(a, b, o.box(), r_in_) : o.segment_distance(a, b) < r_in_;
  };
  for (int k = 0; k < pieces; ++k) {
    const Vec2 p0 = a + (b - a) * (static_cast<double>(k) / pieces);
    const Vec2 p1 = k + 1 == pieces ? b : Vec2(a + (b - a) * (static_cast<double>(k + 1) / pieces));
    if (grid_.any_in_box(p0.cwiseMin(p1), p0.cwiseMax(p1), blocks)) return false;
  }
  return true;
}

std::vector<Interval> FreeSpace::corner_arc(int own_index, const CornerArc& arc, Scratch& scratch) const {
  const Obstacle& own = map_->obstacles[static_cast<std::size_t>(own_index)];
  const Vec2& c = arc.c;
  const double r = arc.rho;
  const int q = arc.quadrant;
  const bool quarter = q >= 0;  // the closed forms below need a quarter arc
  std::vector<Interval> blocked;
  scratch.next_test();
  const bool dropped = grid_.any_in_box(c - Vec2(r, r), c + Vec2(r, r), [&](int i) {
    if (i == own_index || !scratch.first_visit(i)) return false;
    const Obstacle& o = map_->obstacles[static_cast<std::size_t>(i)];
    if (o.is_circle()) {
      if (o.distance(c) >= r + r_in_) return false;  // the arc stays within r of c
      wide_disk_range(arc, o.radius() + r_in_, o.center(), blocked);
      return false;
    }
    if (o.is_polygon() || !quarter) {
      if (o.distance(c) >= r + r_in_) return false;
      outline_ranges(arc, o, r_in_, blocked);
      return false;
    }
    const Rect& b = o.box();
    if (own.is_box() && b.contains(c) && quarter_misses_normal_cone(b, c, q)) return true;
    if (b.distance(c) >= r + r_in_) return false;  // the arc stays within r of c
    // The open rounded rectangle: two crossing boxes and four corner disks.
    blocked.push_back(box_range(q, c, r, b.min.x() - r_in_, b.max.x() + r_in_, b.min.y(), b.max.y()));
    blocked.push_back(box_range(q, c, r, b.min.x(), b.max.x(), b.min.y() - r_in_, b.max.y() + r_in_));
    for (int k = 0; k < 4; ++k) blocked.push_back(disk_range(q, c, r, r_in_, rect_corner(b, k)));
    return false;
  });
  if (dropped) return {};
  // Out of the bounds shrunk by r_in: four open half-planes.
  const Rect& bd = map_->bounds;
  if (quarter) {
    blocked.push_back(box_range(q, c, r, -kInf, bd.min.x() + r_in_, -kInf, kInf));
    blocked.push_back(box_range(q, c, r, bd.max.x() - r_in_, kInf, -kInf, kInf));
    blocked.push_back(box_range(q, c, r, -kInf, kInf, -kInf, bd.min.y() + r_in_));
    blocked.push_back(box_range(q, c, r, -kInf, kInf, bd.max.y() - r_in_, kInf));
  } else {
    bounds_ranges(arc, bd, r_in_, blocked);
  }
  for (Interval& b : blocked) b = {b.lo + kAngleLeeway, b.hi - kAngleLeeway};
  return complement(std::move(blocked), arc.span);
}

}  // namespace cecbs::disk_path
