#pragma once
// Random scenarios from a seed (`cecbs generate`): a rectangular map with random
// obstacles (boxes, circles, convex polygons or a mix), and agents whose starts and goals clear the obstacles
// and each other and whose goals are reachable.
//
// Reachability is the caller's test, a callback, so that the caller picks an
// exact or a one-sided one (the tools pass make_reachability_check() of
// lower_bound.hpp).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs {

// True when `agent`'s goal is reachable from its start in `map` (other agents
// ignored). Called with maps and agents that already pass the scenario checks.
using ReachabilityCheck = std::function<bool(const Map& map, const Agent& agent)>;

// What a `false` from the check means, for the message of an agent that cannot
// be placed: the goal is unreachable (an exact check), or the check could not
// confirm that it is reachable (a one-sided check that may refuse reachable goals).
enum class ReachabilityRefusal { Unreachable, NotConfirmed };

// The obstacles' shapes: every one a box, a circle or a convex polygon, or
// each one of the three drawn at random.
enum class ObstacleShape { Box, Circle, Polygon, Mixed };
// "box", "circle", "polygon", "mixed".
const char* obstacle_shape_name(ObstacleShape shape);
// Those names, in the order of ObstacleShape (for a message or a list of choices).
const std::vector<std::string>& obstacle_shape_names();
// The shape whose obstacle_shape_name is `name` (case-sensitive); empty for
// any other text, which the caller reports with obstacle_shape_names().
std::optional<ObstacleShape> parse_obstacle_shape(std::string_view name);

// The generator's parameters. Lengths in map units, speed in length units per time unit.
struct GeneratorSettings {
  double width = 540.0;  // bounds are [0, width] x [0, height]
  double height = 540.0;
  int obstacles = 0;           // number of obstacles (they may overlap one another)
  double obstacle_min = 10.0;  // sizes are drawn uniform in [obstacle_min, obstacle_max]: a box's
  double obstacle_max = 60.0;  // sides (each on its own), a circle's diameter, a polygon's box
  ObstacleShape obstacle_shape = ObstacleShape::Box;
  int agents = 3;           // agents named a0, a1, ...
  double radius_min = 5.0;  // radii are drawn uniform in [radius_min, radius_max];
  double radius_max = 5.0;  // equal values give every agent that radius
  double speed = 1.0;
  int max_attempts = 1000;  // draws of (start, goal) per agent before giving up

  // Throws std::invalid_argument naming the bad value ("generate: radius_min must be
  // in [1e-12, 1e12] (got -1)") on: width, height, obstacle_min, radius_min or
  // speed outside [limits::kMinPositive, limits::kMaxMagnitude] (core/input_limits.hpp,
  // what the scenario reader accepts back); obstacles outside [0, limits::kMaxObstacles];
  // obstacle_max not finite, below obstacle_min or larger than the map; agents
  // outside [1, limits::kMaxAgents]; radius_max not finite, below radius_min, or
  // 2 * radius_max >= the map's shorter side; max_attempts < 1.
  void validate() const;
};

// The obstacle sides drawn when none are asked for: GeneratorSettings' [10, 60],
// each capped at the map's shorter side, so that a map smaller than 60 gets
// rectangles that fit in it instead of an error about a size nobody gave.
std::pair<double, double> default_obstacle_size(double width, double height);

// A random scenario. Draws, in this order and only through `rng` (core/random.hpp):
// per obstacle, with Mixed its shape (one draw), then for a box its two sides
// and its lower-left corner (uniform, so that it lies inside the bounds); for a
// circle its diameter and the corner of its bounding square; for a polygon the
// two sides and corner of a box, its vertex count n in [3, 8] and n angles, one
// in each n-th of the turn (away from its ends), whose points on the ellipse
// inscribed in that box are its vertices (so it is convex); then per agent its radius (no draw when
// radius_min == radius_max) and (start, goal) pairs. A start (or goal) is drawn until its body is inside the
// bounds and clear of every obstacle (distance > r, as find_scenario_problems demands) and of the earlier
// agents' starts (goals) (distance >= r_i + r_j); the pair is kept if `reachable(map, agent)`, else both are
// drawn again. max_attempts bounds the draws of one point and the pairs tried. The same settings and seed
// give the same scenario, bit for bit (and so the same scenario_to_yaml text). Guaranteed:
// find_scenario_problems(result) is empty and every agent passed `reachable`. Throws std::invalid_argument as
// validate() (and for an empty `reachable`), and std::runtime_error when an agent cannot be placed
// ("generate: agent a4 (radius 5): no start and goal found in 1000 attempts (every goal drawn was unreachable
// from its start); use fewer or smaller obstacles or agents, or a larger map"; with
// ReachabilityRefusal::NotConfirmed the reason reads "no goal drawn could be confirmed reachable from its
// start"). Each draw's clearance test looks only at the obstacles near it (a uniform grid of them).
Scenario generate_scenario(const GeneratorSettings& settings, Rng& rng, const ReachabilityCheck& reachable,
                           ReachabilityRefusal refusal = ReachabilityRefusal::Unreachable);

}  // namespace cecbs
