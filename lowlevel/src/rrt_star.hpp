#pragma once
// RRT* (Karaman & Frazzoli 2011) in the plane under CE-CBS constraints.
// With LowLevelSettings::waiting = Allowed and constraints to keep, the search
// is over safe intervals (src/si_rrt_star_search.hpp: a vertex per safe
// interval of its position, edges that leave at the earliest clear time, cost =
// arrival time; RrtResult::arrival). Otherwise, as described here, time is arc
// length / speed: a node's arrival time is its cost / speed, and the agent never
// waits. Every edge put in the tree (new node or rewire) is
// obstacle-free and constraint-free over its own time interval; a rewire is
// accepted only if the whole subtree under it stays constraint-free with its new
// arrival times. A goal connection is accepted only if the parked body violates
// no constraint from its arrival time on (MotionValidator::arrival_valid).
//
// How the rewire guarantee is kept: a rewire of node x through the new node
// lowers the cost of x and of every node below it by the same delta, so all
// their arrival times move earlier by delta / speed. Before it is accepted, the
// new edge (new -> x) is checked against obstacles and constraints, and then
// (only when the validator has constraints) every edge of x's subtree is
// re-checked against the constraints at its shifted times
// (MotionValidator::motion_constraint_free); obstacles need no re-check since
// the geometry of those edges does not change. Goal connections are not edges
// of the tree: when the budget is spent, the goal-connected nodes are tried in
// order of total cost and the first whose edge to the goal is valid at its
// current times and whose arrival is valid gives the path.
//
// One iteration: sample (goal with probability goal_bias, otherwise uniform in
// the bounds shrunk by the inflated body's radius), nearest node, steer (at
// most `step`), choose-parent among the nodes within
// r_n = min(radius_cap, gamma sqrt(log n / n)) (plus the nearest, whatever its
// distance): the cheapest valid edge by cost through the neighbour (ties by
// node id) wins; then rewire those neighbours. gamma = settings.gamma, or when 0 the bound of
// Karaman & Frazzoli (2011, Thm. 38) for d = 2 on the free area:
// gamma* = (2 (1 + 1/d))^(1/d) (mu(X_free) / zeta_d)^(1/d) = sqrt(3 mu / pi),
// taken 1% above the bound (the theorem needs gamma > gamma*). A new node
// within r_n of the goal is recorded as goal-connected when its segment to the
// goal is obstacle-free. The search ends when the tree holds eta_max nodes, or
// after 20 * eta_max iterations, or before the goal is reached when
// max(2000, 2 n) iterations in a row added no node (a start boxed in ends with
// Infeasible at once), or when `stop` fires (checked every 64 iterations).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/lowlevel/guide.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"

#include "motion_validator.hpp"
#include "nearest_neighbors.hpp"

namespace cecbs {

struct RrtTimings {
  double nearest_s = 0.0;    // nearest / near-neighbour queries
  double collision_s = 0.0;  // obstacle and constraint checks
  double rewire_s = 0.0;     // choose-parent and rewiring bookkeeping
  double total_s = 0.0;
};

struct RrtResult {
  // Solved: `path` runs from the agent's start to its goal (a single point when
  // start == goal and staying there is valid).
  // Infeasible: the budget was spent with no goal connection (or the start or
  // goal is not clear, or the bounds are too small for the body).
  // Timeout / Cancelled (whatever `stop` reports): `stop` fired first; `path`
  // is then the best path found so far, or empty.
  Status status = Status::Infeasible;
  std::vector<Vec2> path;
  double cost = 0.0;      // path length
  double arrival = 0.0;   // arrival time at the goal (cost / speed when the agent never waits)
  std::size_t nodes = 0;  // nodes in the tree when the search ended
  std::uint64_t iterations = 0;
  RrtTimings timings;
  std::vector<std::pair<Vec2, Vec2>> tree_edges;  // filled when settings.keep_tree
};

// Half-width of the guide's sampling tube, in covering radii of the body
// (times the plan call's `tube`).
constexpr double kTubeRadii = 4.0;

// Knobs that are not (yet) low-level settings: the benchmark swaps them.
struct RrtOptions {
  NeighborsKind neighbors = NeighborsKind::BucketGrid;
  double grid_cell = 0.0;       // bucket side [length units]; 0 = half the radius cap
  bool measure_timings = true;  // fill RrtTimings (a few clock reads per iteration)
};

// Area of the free configuration space of a disk centre of radius `radius`:
// the bounds shrunk by the radius minus the union of the obstacles' bounding
// boxes grown by the radius (as boxes, so the rounded corners, and a circle's or
// polygon's box beyond its outline, count as obstacle: an under-estimate of the
// free area). Exact union by coordinate compression.
double free_space_area(const Map& map, double radius);
// Karaman & Frazzoli's gamma for d = 2, 1% above the bound sqrt(3 area / pi).
double rrt_star_gamma(double free_area);
// The near-neighbour radius min(cap, gamma sqrt(log n / n)) for n >= 2 nodes.
double rrt_star_radius(double gamma, std::size_t n, double cap);

class RrtStar {
 public:
  // Uses settings.step, goal_bias, guide_bias, gamma, radius_cap and keep_tree.
  // `guide` (may be null: none) is the agent's guide for this validator
  // (guide.hpp): each search first puts its points into the tree, in order,
  // each joined to the cheapest valid parent among its neighbours and the
  // previous guide point (and rewired, as a sample is), and then draws a sample
  // with probability guide_bias from a tube about it.
  // Throws std::invalid_argument if the settings do not validate.
  RrtStar(const MotionValidator& validator, const LowLevelSettings& settings, RrtOptions options = {},
          std::shared_ptr<const Guide> guide = nullptr);

  // Grows a tree of at most `eta_max` nodes (the paper's node budget) from the
  // agent's start and returns the best goal-connected path once the budget is
  // spent. Deterministic for a given rng state and options (the neighbour
  // structures list neighbours in different orders, and rewiring follows that
  // order, so two structures may grow different trees from one seed).
  // `tube` scales the half-width of the guide's sampling tube (the body's
  // covering radius x kTubeRadii x tube); the planner widens it on replans.
  // Throws std::invalid_argument if eta_max < 2 or tube is not finite and > 0.
  RrtResult plan(std::size_t eta_max, Rng& rng, const TerminationCondition& stop, double tube = 1.0) const;

  const RrtOptions& options() const { return options_; }
  // The gamma used (settings.gamma or the one derived from the free area).
  double gamma() const { return gamma_; }

 private:
  const MotionValidator* validator_;
  LowLevelSettings settings_;
  RrtOptions options_;
  std::shared_ptr<const Guide> guide_;
  double gamma_ = 0.0;
};

}  // namespace cecbs
