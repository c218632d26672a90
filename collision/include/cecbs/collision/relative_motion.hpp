#pragma once
// The exact kernel of every moving-body check: two disk centres moving linearly
// over a time window, relative position d(t) = d0 + v (t - t0). Their bodies
// overlap while |d(t)| < r (r = r_i + r_j); this is a quadratic in t solved in
// closed form (a disk swept against a disk). No sampling anywhere.

#include <optional>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

struct TimeInterval {
  double lo = 0.0;
  double hi = 0.0;
};

// The sub-interval of [t0, t1] on which |d0 + v (t - t0)| < r, or nullopt if the
// distance stays >= r. t1 may be +infinity (then v must be zero or the interval
// is bounded by the motion). Requires t0 <= t1 and r >= 0. An overlap already
// under way at t0 has lo == t0 exactly, one lasting to the end has hi == t1
// exactly, so overlaps can be followed across consecutive windows.
std::optional<TimeInterval> linear_overlap(const Vec2& d0, const Vec2& v, double t0, double t1, double r);

// Minimum of |d0 + v (t - t0)| over [t0, t1] (t1 finite).
double linear_min_distance(const Vec2& d0, const Vec2& v, double t0, double t1);

// The departure times that make a delayed straight motion meet a moving disk.
// A centre leaves its start at an unknown time y and moves with velocity u for
// `duration` T >= 0, so at time t in [y, y + T] it is at e + u (t - y) relative
// to the other centre's position at time 0, which moves as w t over [a, b]
// (a <= b, both finite). Returns the closure of the set of y for which the two
// are strictly closer than r at some t in [y, y + T] ∩ [a, b], or nullopt if no
// y does. That set is one interval: the points (t, y) where the distance is
// below r form a convex set (|e + (u - w) t - u y| is convex in (t, y)), cut by
// the convex polygon of the two time ranges, and its projection on y is an
// interval. Its ends are found exactly among the polygon's corners, the
// crossings of the distance r with the polygon's edges, and the points of the
// circle |D| = r where D is orthogonal to u - w (no sampling). The closure
// may add the touching ends; callers verify the times they pick.
std::optional<TimeInterval> departure_overlap(const Vec2& e, const Vec2& u, const Vec2& w, double duration,
                                              double a, double b, double r);

}  // namespace cecbs
