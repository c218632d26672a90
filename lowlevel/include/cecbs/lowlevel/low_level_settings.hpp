#pragma once
// Settings of the low level (RRT* and its repair loop). One plain struct with
// the defaults; the YAML loader and the CLI fill it; validate() throws
// std::invalid_argument naming the bad field (by its YAML key) and value.
// Each field's YAML key (in the scenario's `planner:` block) is in backquotes.

#include <cstddef>
#include <limits>
#include <optional>

#include "cecbs/core/solution.hpp"

namespace cecbs {

// Whether an agent may stand still on its way.
enum class Waiting {
  Allowed,  // it moves at its speed or stands still; a plan's cost is its arrival time
  Never     // it always moves at its speed (the CE-CBS paper's model); the cost is its length
};

// The objective each model minimises: arrival times with waits, lengths without.
inline Objective objective_of(Waiting waiting) {
  return waiting == Waiting::Allowed ? Objective::Flowtime : Objective::SumOfLengths;
}

// The multiples of the covering radius that the `auto` lengths below take.
inline constexpr double kAutoStepRadii = 4.0;
inline constexpr double kAutoRadiusCapRadii = 6.0;
inline constexpr double kAutoSafetyMarginRadii = 2e-7;
inline constexpr double kAutoSmoothingClearanceRadii = 0.02;

struct LowLevelSettings {
  // `waiting`: `allowed` (default: every robot can stop, and a one-lane
  // corridor needs it) or `never` (the CE-CBS paper's model). With waits an
  // agent that has constraints is planned over safe intervals (lowlevel/src/wait_timing.hpp);
  // one without constraints never gains by waiting and is planned as with
  // `never`.
  Waiting waiting = Waiting::Allowed;
  // `eta_max`: RRT* node budget (the paper's eta_max), >= 2.
  std::size_t eta_max = 5000;
  // `eta_min`: the floor the budget steps down to, in [2, eta_max].
  std::size_t eta_min = 500;
  // `eta_step`: on replan eta <- max(eta_min, eta * eta_step), in (0, 1).
  double eta_step = 0.5;
  // `max_replans`: replans at eta_min before the call fails (Status::Infeasible).
  std::size_t max_replans = 20;
  // `eta_cap`: the largest budget [nodes]. When RRT* finds no path at all, the
  // next budget is twice the last (and never again below it), up to this cap;
  // the eta_max -> eta_min steps are for paths that fail the angle repair or
  // smoothing. 0 (default) = 16 x eta_max; else >= eta_max. An agent with
  // constraints grows to min(eta_cap, 2 eta_max) at most (low_level_planner.hpp).
  std::size_t eta_cap = 0;
  // Length settings: nullopt (YAML `auto`, the default) is a multiple of the
  // agent's covering radius R (Body::bounding_radius), so a scene scaled by any
  // factor is planned alike; a number is an absolute length. The multiples were
  // chosen on the paper's scenes, where R = 5.
  // `step`: maximum steering length [length units], > 0; auto = 4 R.
  std::optional<double> step;
  // `goal_bias`: probability of sampling the goal, in [0, 1).
  double goal_bias = 0.05;
  // `guide`: seed RRT*'s tree with the agent's guide, the exact shortest path
  // of a disk covering its body (guide.hpp), and sample around it.
  bool guide = true;
  // `guide_bias`: probability of sampling near the guide (within a tube of a
  // few body radii that widens on each replan) rather than the whole bounds,
  // in [0, 1) with goal_bias + guide_bias < 1.
  double guide_bias = 0.1;
  // `gamma`: RRT* neighbourhood constant, >= 0; 0 = derived from the free area.
  double gamma = 0.0;
  // `radius_cap`: cap of the near-neighbour radius [length units], > 0; may
  // exceed step; auto = 6 R.
  std::optional<double> radius_cap;
  // `min_angle`: minimum interior angle between raw path segments [degrees], in [0, 180).
  double min_angle_deg = 90.0;
  // `shortcut_tries`: random shortcut attempts after the search (0 = vertex elimination only).
  std::size_t shortcut_tries = 200;
  // `corner_cut_passes`: passes of corner cutting after the random shortcuts (0 = none).
  std::size_t corner_cut_passes = 4;
  // `safety_margin`: body inflation against obstacles and constraints [length
  // units], >= 0; auto = 2e-7 R.
  std::optional<double> safety_margin;
  // `smoothing_clearance`: further inflation [length units], >= 0, of the body
  // for the raw path (RRT*, shortcutting and angle repair), so that a smoothed
  // curve may stray this far from the raw path towards an obstacle and still be
  // valid; the smoothed trajectory itself is validated with safety_margin only.
  // Without it the shortcut path touches the obstacles, every curve that cuts a
  // corner collides, and each call replans down to the raw fallback. The
  // smoothing's closest attempt strays at most sqrt(min s_schedule) + 1 / (20
  // samples_per_unit) (path_smoother.hpp, 0.37 at R = 5 with the defaults), but
  // that bound is the control hull's; the curve cuts corners far less, so a small
  // fraction of R lets every curve pass. A passage narrower than the body plus
  // twice this is closed to the raw path, so a larger value lengthens paths
  // through gaps, and when RRT* finds no path with it the call goes on without
  // it. auto = 0.02 R (0.1 at R = 5).
  std::optional<double> smoothing_clearance;
  // `keep_tree`: keep the sampled tree's edges in the result (for pictures).
  bool keep_tree = false;
  // `accept_raw_fallback`: when no smoothing attempt of any raw path passes
  // validation before the replans run out, return the best (shortest) valid raw
  // path instead of failing: time-stamped at the agent's speed and resampled at
  // the smoothing's samples_per_unit, with LowLevelResult::spline = nullopt. It
  // satisfies the minimum angle and every constraint; it is only not smooth.
  // Default true: a valid piecewise-linear plan is better than a failure. With
  // false such a call ends Infeasible, as in the paper. Not for agents that
  // turn at their raw vertices (shaped, HeadingMode::Tangent): their raw path
  // turns in zero time and is never a timed plan.
  bool accept_raw_fallback = true;

  void validate() const;
  // A copy with every `auto` length replaced by its multiple of `radius` (> 0,
  // finite), the agent's covering radius; set lengths are kept.
  LowLevelSettings resolved(double radius) const;
  // The lengths of settings resolved() for some radius (throw std::logic_error
  // on an unresolved one).
  double step_length() const;
  double neighbour_cap() const;
  double margin() const;
  double clearance() const;
  // eta_cap, or 16 x eta_max when it is 0.
  std::size_t budget_cap() const {
    if (eta_cap > 0) return eta_cap;
    return eta_max > std::numeric_limits<std::size_t>::max() / 16 ? std::numeric_limits<std::size_t>::max()
                                                                  : 16 * eta_max;
  }
};

}  // namespace cecbs
