// boxes_within and boxes_around (box_stand_ins.hpp states what each guarantees).

#include "cecbs/free_space/box_stand_ins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cecbs {

namespace {

// Moves the ends of [lo, hi] towards its middle by a relative 1e-12 of the
// larger of its length and its distance from 0, far above the rounding of the
// square's ends, so that the result lies inside the closed shape.
Rect shrunk(const Rect& box) {
  const Vec2 mid = 0.5 * (box.min + box.max);
  const Vec2 half = 0.5 * (box.max - box.min);
  const double s = 1e-12 * std::max({half.x(), half.y(), mid.cwiseAbs().maxCoeff()});
  const Vec2 h(std::max(0.0, half.x() - s), std::max(0.0, half.y() - s));
  return {mid - h, mid + h};
}

// The largest square about m inside the convex counter-clockwise polygon: a
// corner m + h (+-1, +-1) stays on the inner side of edge a -> b, e = b - a,
// iff cross(e, m - a) >= h (|e.x| + |e.y|) (the worst corner's offset along
// the edge's unit normal is h (|n.x| + |n.y|)).
double inscribed_half_side(const std::vector<Vec2>& poly, const Vec2& m) {
  double h = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2& a = poly[k];
    const Vec2 e = poly[(k + 1) % poly.size()] - a;
    h = std::min(h, cross(e, m - a) / (std::abs(e.x()) + std::abs(e.y())));
  }
  return std::max(0.0, h);
}

// The stand-in of one obstacle: a polygon's square, or nothing when rounding
// shrinks it to a point (the tangent graph needs boxes of positive width and
// height to wrap them; dropping an obstacle only enlarges the free space).
// Boxes and circles are kept.
std::vector<Obstacle> within(const Obstacle& o) {
  if (!o.is_polygon()) return {o};
  const std::vector<Vec2>& poly = o.vertices();
  Vec2 m = Vec2::Zero();
  for (const Vec2& p : poly) m += p;
  m /= static_cast<double>(poly.size());
  const double h = inscribed_half_side(poly, m);
  const Rect square = shrunk(Rect{m - Vec2::Constant(h), m + Vec2::Constant(h)});
  if (!(square.min.x() < square.max.x() && square.min.y() < square.max.y())) return {};
  return {Obstacle(square)};
}

}  // namespace

bool has_polygon(const Map& map) {
  return std::any_of(map.obstacles.begin(), map.obstacles.end(),
                     [](const Obstacle& o) { return o.is_polygon(); });
}

Map boxes_within(const Map& map) {
  if (!has_polygon(map)) return map;
  Map out = map;
  out.obstacles.clear();
  for (const Obstacle& o : map.obstacles)
    for (Obstacle& b : within(o)) out.obstacles.push_back(std::move(b));
  return out;
}

Map boxes_around(const Map& map) {
  if (!has_polygon(map)) return map;
  Map out = map;
  for (Obstacle& o : out.obstacles)
    if (o.is_polygon()) o = Obstacle(o.bounding_box());
  return out;
}

}  // namespace cecbs
