#pragma once
// The CE-CBS paper's fit: the raw path points are the control points of a
// clamped B-spline, and a refinement of that control polygon that makes the
// curve hug the raw polyline within a chosen distance.
//
// Why the refinement bounds the distance (convex-hull property, NURBS Book P3.5):
// each piece of a degree-p curve lies in the hull of p + 1 consecutive control
// points. Insert p - 1 points on each leg of every interior vertex V, within d
// of V. Then every run of p + 1 consecutive control points either lies on one
// raw segment (its hull is part of that segment), or contains V with at most
// p - 1 neighbours on either side, all within d of V (its hull lies in the disk
// of radius d about V). So every curve point is within d of the raw polyline.
//
//   raw:                          refined for p = 3 (A, B within d of V1):
//   V0 ------------------ V1      V0 ------------- A2 - A1 - V1
//                          |                                  B1
//                          |                                  B2
//                          V2                                 V2

#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/smoothing/bspline_curve.hpp"
#include "cecbs/smoothing/smoothing_settings.hpp"

namespace cecbs {

// The control polygon refined for a degree-`degree` curve: each interior vertex
// V_i gets degree - 1 points on each adjacent segment at distances d j / (degree - 1),
// j = 1 .. degree - 1, from V_i, where d = min(hug, |segment| / 3) (a third, so
// the insertions of the two ends of a segment never meet), and d at least 1e-9
// |segment| (closer, an inserted point would round onto V_i). Degree 1 returns
// raw unchanged. Every output point lies on the raw polyline; the first and last
// are raw's. hug = 0 asks for the closest refinement (1e-9 |segment|). Throws
// std::invalid_argument if raw has < 2 points, consecutive points coincide,
// degree < 1, or hug is not finite and >= 0.
std::vector<Vec2> refine_control_polygon(const std::vector<Vec2>& raw, int degree, double hug);

// The clamped B-spline with these control points and degree
// min(degree, control_points.size() - 1), knots uniform or averaged from the
// chord-length parameters of the control polygon (eq. 9.8). Starts at the first
// control point and ends at the last. Throws std::invalid_argument if there are
// < 2 control points, two consecutive ones coincide, or degree < 1.
BSplineCurve control_point_curve(std::vector<Vec2> control_points, int degree, KnotPlacement knots);

}  // namespace cecbs
