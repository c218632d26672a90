#pragma once
// Private to cecbs_lowlevel: a car's path through the obstacles, RRT* in
// (x, y, heading) with the shortest car curves (core/free_space/car_curve.hpp:
// Dubins forward only, Reeds-Shepp with reverse) as steering and their length
// as cost. Every arc of a curve is checked by the caller's MotionCheck (the
// obstacles and bounds, and what else is static). Time is not considered
// here: the path is timed against moving bodies afterwards.
//
// One search:
//   - the tree starts with the start pose and, where clear, the poses 1, 2, 4
//     and 8 body radii straight ahead of it and (with reverse) behind it: a car
//     parked against a wall or the bounds, or in a bay, leaves it straight;
//   - the goal is reached by a shortest curve, or by one to the pose 1, 2, 4
//     or 8 body radii before the goal followed by the straight drive in
//     (forward, or with reverse backwards): a goal against a wall or in a bay
//     is entered straight;
//     with a free goal heading (Agent::goal_theta unset) at any heading, the
//     candidates being kGoalHeadings headings around the circle and the
//     direction from the node to the goal;
//   - first the goal is tried from the first nodes (unless told not to); the
//     cheapest clear way is the path (the direct curve is the shortest there
//     is) and no tree is grown;
//   - otherwise each iteration draws the goal pose with probability
//     goal_bias, else a pose uniform in the bounds and headings; steers from
//     the node nearest by curve length among the few nearest by distance,
//     cutting the curve at `step`; chooses the parent among the neighbours
//     within the RRT* radius by cost plus curve length; rewires those
//     neighbours through the new node when that is shorter; and tries the
//     goal from the new node;
//   - the search stops at `nodes` nodes (or 4 samples per node of the budget),
//     when `stop` fires, or once a path has
//     been found and the tree has grown by half its size since without a
//     better one (an anytime search that stops improving stops).
// The path is then shortcut: each stretch that one shortest curve joins clear
// is replaced by it, from the start on.
// The same rng state gives the same path.

#include <cstddef>
#include <functional>
#include <vector>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/free_space/car_curve.hpp"

namespace cecbs::car_detail {

// Headings tried at a goal whose heading is free (plus the direction of approach).
inline constexpr int kGoalHeadings = 8;

struct CarSearchSettings {
  std::size_t nodes = 5000;  // the tree's budget
  double step = 1.0;         // the longest curve added at once [length units]
  double radius_cap = 1.0;   // the RRT* neighbourhood's radius cap [length units]
  double goal_bias = 0.05;
  bool direct = true;  // try the goal from the first nodes before growing a tree
};

struct CarSearchResult {
  std::vector<CarCurve> curves;  // start to goal, each starting where the last ends; empty: no path
  std::size_t nodes = 0;         // tree nodes added
};

// True if the car's arc motion from pose a to pose b (a == b: standing) is clear.
using MotionCheck = std::function<bool(const Pose& a, const Pose& b)>;

// The curve's schedule pieces (car_trajectory's points at speed 1) all pass `clear`.
bool curve_clear(const MotionCheck& clear, const CarCurve& curve);

// See the header comment; poses are sampled in `region`.
CarSearchResult car_search(const Agent& agent, const Rect& region, const CarSearchSettings& settings,
                           const MotionCheck& clear, Rng& rng, const TerminationCondition& stop);

// The path with each stretch that one shortest curve joins clear replaced by it.
std::vector<CarCurve> shortcut_curves(const Agent& agent, std::vector<CarCurve> curves,
                                      const MotionCheck& clear, const TerminationCondition& stop);

}  // namespace cecbs::car_detail
