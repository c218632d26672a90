#pragma once
// Private to free_space/src: the corner circles of the obstacles grown by a
// disk's radius (a box's corner quarters, a circle's quarters, a polygon's
// vertex arcs) and the ranges of a corner arc that an obstacle or the bounds
// block, for arcs of any span (disk_free_space.hpp has the closed forms for
// quarter arcs among boxes).

#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/obstacle.hpp"

namespace cecbs::disk_path {

// A closed range of angles [lo, hi] [rad].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// The free directions of one corner circle: the points c + rho (cos, sin)(phi0 + a)
// for local angles a in [0, span], span in (0, pi). A box corner or a circle's
// quarter has quadrant q in 0..3 (phi0 = q pi / 2, span = pi / 2; numbering of
// rect_corner); a polygon vertex has quadrant -1 and runs from the outward
// normal of the edge into the vertex to that of the edge out of it (span: pi
// minus the interior angle). first and last are the unit directions at 0 and span.
struct CornerArc {
  Vec2 c;
  double rho = 0.0;
  int quadrant = -1;
  double phi0 = 0.0;
  double span = 0.0;
  Vec2 first;
  Vec2 last;
};

// The number of corner circles of an obstacle: 4 for a box (its corners) or a
// circle (its quarters), one per vertex for a polygon.
int corner_count(const Obstacle& o);
// Corner k of obstacle o for a disk of radius r: a box corner's quarter of
// radius r, a circle's quarter of radius R + r, a polygon vertex's arc of radius r.
CornerArc corner_arc_of(const Obstacle& o, int k, double r);

// Corner `quadrant` of a rectangle: 0 the max corner (arc angles [0, pi/2]),
// 1 (min.x, max.y) ([pi/2, pi]), 2 the min corner, 3 (max.x, min.y).
Vec2 rect_corner(const Rect& rc, int quadrant);

// Adds the open range of local angles where the arc point is closer than
// `reach` to p (with its copies a turn either way).
void wide_disk_range(const CornerArc& arc, double reach, const Vec2& p, std::vector<Interval>& out);

// Adds the open ranges of local angles where the arc point is closer than
// r_in to the box or polygon o: the arc is cut at every angle where it may
// cross the boundary of that set (the edge lines pushed out by r_in, the
// circles of radius r_in about the vertices) and each piece is judged by
// Obstacle::distance at its middle. A range from 0 (to span) starts at -inf
// (ends at +inf).
void outline_ranges(const CornerArc& arc, const Obstacle& o, double r_in, std::vector<Interval>& out);

// Whether p keeps r_in from the outside of the bounds (touching counts).
bool in_shrunk_bounds(const Rect& bounds, double r_in, const Vec2& p);
// Adds the open ranges of local angles where the arc point is not in the
// shrunk bounds, cut where it crosses their sides, as outline_ranges does.
void bounds_ranges(const CornerArc& arc, const Rect& bounds, double r_in, std::vector<Interval>& out);

}  // namespace cecbs::disk_path
