#pragma once
// Shortcutting of a raw RRT* path under the agent's obstacles and constraints
// (after the search, shortcut the path), and the timed-path checks it
// shares with the minimum-angle repair (angle_repair.hpp).
//
// A path is a polyline traversed from its first point at t = 0 at the agent's
// constant speed (the agent never waits), so time = arc length / speed and
// making an early part shorter makes everything after it arrive earlier. Every
// change below is therefore validated exactly: the new segments with their own
// times, then the unchanged rest of the path (constraints only: its obstacle
// freeness does not depend on time) with its new, earlier times, including the
// parked tail at the goal (MotionValidator::arrival_valid).
//
// Guarantee of every function here: given a valid path (MotionValidator::
// polyline_valid), the returned path is valid, has the same first and last
// point, and is no longer than the input. Given `min_angle_deg`, no change
// creates an interior angle below it, and no angle that was already below it
// gets smaller (so shortcutting never undoes the minimum-angle rule).
// For an agent that turns at its vertices (MotionValidator::turns()), every
// corner a change creates or alters is checked too (corner_clear), so the
// guarantee includes the turns of polyline_valid.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"

#include "motion_validator.hpp"

namespace cecbs {

// Cumulative arc length at each vertex: s[0] = 0, s[k] = s[k-1] + |p_k - p_{k-1}|.
std::vector<double> arc_lengths(const std::vector<Vec2>& path);

// Polyline length.
double path_length(const std::vector<Vec2>& path);

// The path with consecutive duplicate points removed (a zero-length segment has
// no direction, so it would hide the angle at its vertex).
std::vector<Vec2> without_duplicates(const std::vector<Vec2>& path);

// Interior angle at vertex k (1 <= k <= size-2) in degrees, core's
// interior_angle_deg; 180 at the end points.
double angle_at(const std::vector<Vec2>& path, std::size_t k);

// Smallest interior angle of the path (180 for paths of fewer than 3 points).
double min_interior_angle(const std::vector<Vec2>& path);

// The part of `path` from vertex `from` to the end, entered at time `t_from`
// instead of its old time, still violates no constraint (segment by segment)
// and its parked tail neither. Obstacles are not re-checked: the segments are
// unchanged. Always true without constraints. `entered_from` is the new point
// before path[from]: when from is the last vertex, the parked heading of an
// agent with a heading is that of the segment entered_from -> path[from]
// (otherwise the path's own last segment's).
bool retimed_tail_valid(const MotionValidator& validator, const std::vector<Vec2>& path, std::size_t from,
                        double t_from, const std::optional<Vec2>& entered_from = std::nullopt);

// Greedy vertex elimination (the CE-CBS paper's elimination, repeated until no
// vertex can go): vertex k is removed when its predecessor sees its successor,
// i.e. the segment between them is valid with its time and the rest of the path
// stays valid with its earlier times, and no angle rule above is broken.
// Checks `stop` between passes and returns what it has when it fires.
std::vector<Vec2> eliminate_vertices(const std::vector<Vec2>& path, const MotionValidator& validator,
                                     double min_angle_deg, const TerminationCondition& stop);

// Random shortcuts between points anywhere on the path (not only vertices):
// `tries` times, two arc-length positions are drawn uniformly (two uniform01
// draws from `rng`); when they lie on different segments and the straight
// segment between them is valid with its time, the rest stays valid with its
// new times and both new corners satisfy the angle rule, the part between them
// is replaced. Checks `stop` every try.
std::vector<Vec2> random_shortcuts(const std::vector<Vec2>& path, const MotionValidator& validator,
                                   double min_angle_deg, std::size_t tries, Rng& rng,
                                   const TerminationCondition& stop);

// Bisection steps of a corner cut's fraction f (here and in timed_shortcut.hpp):
// f to within 2^-12 of the largest the search finds.
constexpr int kCornerCutBisectionSteps = 12;

// The two points that replace corner b between a and c in a cut of fraction f.
inline std::pair<Vec2, Vec2> corner_cut(const Vec2& a, const Vec2& b, const Vec2& c, double f) {
  return {b + f * (a - b), b + f * (c - b)};
}

// The fraction of the cut at corner b between a and c, as both corner cutters
// choose it: the largest f in (0, 1) that kCornerCutBisectionSteps of bisection
// find with valid(f) true (valid is called on each midpoint, in order), or 0
// when the cut would gain no more than min_gain in length (f x the full cut's
// gain, which grows with f by the triangle inequality; hopeless corners are
// not searched).
template <class Valid>
double corner_cut_fraction(const Vec2& a, const Vec2& b, const Vec2& c, double min_gain, Valid&& valid) {
  const double full_gain = (a - b).norm() + (c - b).norm() - (c - a).norm();
  if (!(full_gain > min_gain)) return 0.0;
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < kCornerCutBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    (valid(mid) ? lo : hi) = mid;
  }
  return lo * full_gain > min_gain ? lo : 0.0;
}

// Corner cutting, `passes` times over the path: each vertex b between a and c
// is replaced by the two points p1 = b + f (a - b), p2 = b + f (c - b) for the
// largest f in (0, 1) found by bisection (kCornerCutBisectionSteps) whose chord p1-p2 is valid
// with its time and leaves the rest valid with its new times. The chord is
// parallel to a-c, so the angles at p1 and p2 are the triangle's exterior
// angles at a and c: both larger than the angle at b (the angle rule holds by
// construction). Cuts that gain less than 1e-9 of the path length are skipped,
// so vertices do not pile up where nothing is won. Stops early after a pass
// without a cut, or when `stop` fires.
std::vector<Vec2> cut_corners(const std::vector<Vec2>& path, const MotionValidator& validator,
                              std::size_t passes, const TerminationCondition& stop);

// The whole post-search shortcutting, with settings.min_angle_deg,
// shortcut_tries and corner_cut_passes: duplicates removed, vertex
// elimination, random shortcuts, vertex elimination, then corner cutting with
// vertex elimination after each pass (cuts and shortcuts leave points that can
// go).
std::vector<Vec2> shortcut_path(const std::vector<Vec2>& path, const MotionValidator& validator,
                                const LowLevelSettings& settings, Rng& rng, const TerminationCondition& stop);

}  // namespace cecbs
