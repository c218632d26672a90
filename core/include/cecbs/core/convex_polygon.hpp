#pragma once
// Exact plane geometry of convex polygons (vertex lists, counter-clockwise,
// at least one vertex; a single vertex is a point, two a segment): containment,
// distance, the convex hull. Closed sets throughout: touching is distance 0.
// Cost O(n m) for polygons of n and m vertices, which is what cecbs's bodies
// (at most a few dozen vertices) against rectangles (4) need.

#include <string>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

// Checks that the vertices are a convex outline, counter-clockwise. Throws
// std::invalid_argument with "<who>: " and the problem, naming the vertex
// (0-based), for: fewer than 3 vertices; a non-finite vertex; two consecutive
// vertices that coincide; three consecutive vertices that are collinear;
// clockwise order; a non-convex vertex; a self-intersecting (winding more than
// once) outline. Collinear means |cross| <= 1e-12 |e_prev| |e_next| (relative,
// so any length unit works).
void check_convex_outline(const std::vector<Vec2>& vertices, const std::string& who);

// The rectangle's four corners, counter-clockwise from min.
std::vector<Vec2> rect_polygon(const Rect& rect);

// Whether p lies in the closed convex polygon (on an edge counts).
bool convex_contains(const std::vector<Vec2>& polygon, const Vec2& p);

// Distance between p and the closed convex polygon (0 inside or on it).
double convex_point_distance(const std::vector<Vec2>& polygon, const Vec2& p);

// Distance between two closed convex polygons: 0 when they touch or overlap,
// else the least distance between their edges (for disjoint convex sets the
// nearest points lie on the boundaries, and a vertex of one or the other is
// one of them).
double convex_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// Whether the interiors of two convex polygons of at least 3 vertices
// (counter-clockwise, not degenerate) overlap: no edge line of either
// separates them, touching along an edge or at a corner being separation.
bool convex_interiors_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// The convex hull of the points, counter-clockwise, without collinear points
// (Andrew's monotone chain). Empty input gives an empty hull.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

}  // namespace cecbs
