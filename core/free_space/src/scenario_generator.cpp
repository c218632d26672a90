// generate_scenario: random obstacles, then agents placed one by one by
// rejection sampling (scenario_generator.hpp states the order of the draws,
// which is what makes a seed reproduce the file).

#include "cecbs/free_space/scenario_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/core/number_text.hpp"
#include "disk_free_space.hpp"

namespace cecbs {

namespace {

[[noreturn]] void bad(const std::string& what, const std::string& rule, double got) {
  throw std::invalid_argument("generate: " + what + " must be " + rule + " (got " + format_number(got) + ")");
}

// Within what the scenario reader accepts back (core/input_limits.hpp).
bool finite_positive(double v) {
  return std::isfinite(v) && v >= limits::kMinPositive && v <= limits::kMaxMagnitude;
}

// The same test as find_scenario_problems (scenario_io.cpp): inside the bounds
// with contact allowed, and strictly farther than r from every closed obstacle.
// `index` lists each obstacle in the cells it meets: one within r of p has its
// nearest point in the box p +- r, and half a cell more covers the rounding of
// that box's corners.
bool body_clear(const Map& map, const disk_path::RectGrid& index, const Vec2& p, double r) {
  const Rect& b = map.bounds;
  if (p.x() - b.min.x() < r || b.max.x() - p.x() < r || p.y() - b.min.y() < r || b.max.y() - p.y() < r)
    return false;
  const Vec2 reach = Vec2::Constant(r + 0.5 * index.cell());
  return !index.any_in_box(p - reach, p + reach, [&](int i) {
    return map.obstacles[static_cast<std::size_t>(i)].distance(p) <= r;
  });
}

// Clear of the same end (start or goal) of every earlier agent: not closer than r_i + r_j.
bool apart(const std::vector<Agent>& placed, Vec2 Agent::*end, const Vec2& p, double r) {
  return std::none_of(placed.begin(), placed.end(),
                      [&](const Agent& a) { return (a.*end - p).norm() < a.radius() + r; });
}

Rect random_box(const GeneratorSettings& s, Rng& rng) {
  const double w = uniform(rng, s.obstacle_min, s.obstacle_max);
  const double h = uniform(rng, s.obstacle_min, s.obstacle_max);
  const auto [x, y] = uniform_xy(rng, 0.0, s.width - w, 0.0, s.height - h);
  const Vec2 lo(x, y);
  return {lo, lo + Vec2(w, h)};
}

Obstacle random_circle(const GeneratorSettings& s, Rng& rng) {
  const double d = uniform(rng, s.obstacle_min, s.obstacle_max);
  const auto [x, y] = uniform_xy(rng, 0.0, s.width - d, 0.0, s.height - d);
  return Obstacle::circle(Vec2(x + d / 2, y + d / 2), d / 2);
}

// Points on the ellipse inscribed in a random box at increasing angles, one in
// each n-th of the turn and at least a tenth of it from that part's ends: a
// convex polygon whose consecutive vertices are apart and never collinear.
Obstacle random_polygon(const GeneratorSettings& s, Rng& rng) {
  const Rect box = random_box(s, rng);
  const int n = 3 + static_cast<int>(std::min(5.0, std::floor(uniform(rng, 0.0, 6.0))));
  const Vec2 c = 0.5 * (box.min + box.max);
  const Vec2 half = 0.5 * (box.max - box.min);
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + uniform(rng, 0.1, 0.9)) / n;
    v.emplace_back(c.x() + half.x() * std::cos(a), c.y() + half.y() * std::sin(a));
  }
  return Obstacle::polygon(std::move(v));
}

Obstacle random_obstacle(const GeneratorSettings& s, Rng& rng) {
  ObstacleShape shape = s.obstacle_shape;
  if (shape == ObstacleShape::Mixed)
    shape = static_cast<ObstacleShape>(std::min(2.0, std::floor(uniform(rng, 0.0, 3.0))));
  switch (shape) {
    case ObstacleShape::Circle:
      return random_circle(s, rng);
    case ObstacleShape::Polygon:
      return random_polygon(s, rng);
    default:
      return random_box(s, rng);
  }
}

// A centre whose body is clear of the map and of the earlier agents' `end`
// points, in at most `attempts` draws.
std::optional<Vec2> draw_point(const Map& map, const disk_path::RectGrid& index,
                               const std::vector<Agent>& placed, Vec2 Agent::*end, double r, int attempts,
                               Rng& rng) {
  for (int k = 0; k < attempts; ++k) {
    const auto [x, y] = uniform_xy(rng, r, map.bounds.max.x() - r, r, map.bounds.max.y() - r);
    const Vec2 p(x, y);
    if (body_clear(map, index, p, r) && apart(placed, end, p, r)) return p;
  }
  return std::nullopt;
}

[[noreturn]] void placement_failed(const Agent& a, int attempts, const std::string& why) {
  throw std::runtime_error("generate: agent " + a.name + " (radius " + format_number(a.radius()) +
                           "): no start and goal found in " + std::to_string(attempts) + " attempts (" + why +
                           "); use fewer or smaller obstacles or agents, or a larger map");
}

Agent place_agent(const GeneratorSettings& s, const Map& map, const disk_path::RectGrid& index,
                  const std::vector<Agent>& placed, Rng& rng, const ReachabilityCheck& reachable,
                  ReachabilityRefusal refusal) {
  Agent a;
  a.name = default_agent_name(placed.size());
  a.speed = s.speed;
  const double r = s.radius_min == s.radius_max ? s.radius_min : uniform(rng, s.radius_min, s.radius_max);
  a.body = Body::disk(r);
  for (int k = 0; k < s.max_attempts; ++k) {
    const std::optional<Vec2> start = draw_point(map, index, placed, &Agent::start, r, s.max_attempts, rng);
    if (!start) placement_failed(a, s.max_attempts, "no clear start position");
    const std::optional<Vec2> goal = draw_point(map, index, placed, &Agent::goal, r, s.max_attempts, rng);
    if (!goal) placement_failed(a, s.max_attempts, "no clear goal position");
    a.start = *start;
    a.goal = *goal;
    if (reachable(map, a)) return a;
  }
  placement_failed(a, s.max_attempts,
                   refusal == ReachabilityRefusal::Unreachable
                       ? "every goal drawn was unreachable from its start"
                       : "no goal drawn could be confirmed reachable from its start");
}

}  // namespace

const char* obstacle_shape_name(ObstacleShape shape) {
  switch (shape) {
    case ObstacleShape::Box:
      return "box";
    case ObstacleShape::Circle:
      return "circle";
    case ObstacleShape::Polygon:
      return "polygon";
    case ObstacleShape::Mixed:
      return "mixed";
  }
  return "?";
}

const std::vector<std::string>& obstacle_shape_names() {
  static const std::vector<std::string> names{
      obstacle_shape_name(ObstacleShape::Box), obstacle_shape_name(ObstacleShape::Circle),
      obstacle_shape_name(ObstacleShape::Polygon), obstacle_shape_name(ObstacleShape::Mixed)};
  return names;
}

std::optional<ObstacleShape> parse_obstacle_shape(std::string_view name) {
  const std::vector<std::string>& names = obstacle_shape_names();
  const auto at = std::find(names.begin(), names.end(), name);
  if (at == names.end()) return std::nullopt;
  return static_cast<ObstacleShape>(at - names.begin());
}

void GeneratorSettings::validate() const {
  const std::string in_range =
      "in [" + format_number(limits::kMinPositive) + ", " + format_number(limits::kMaxMagnitude) + "]";
  if (!finite_positive(width)) bad("width", in_range, width);
  if (!finite_positive(height)) bad("height", in_range, height);
  if (obstacles < 0 || static_cast<std::size_t>(obstacles) > limits::kMaxObstacles)
    bad("obstacles", "in [0, " + std::to_string(limits::kMaxObstacles) + "] (the scenario reader's limit)",
        obstacles);
  if (!finite_positive(obstacle_min)) bad("obstacle_min", in_range, obstacle_min);
  if (!std::isfinite(obstacle_max) || obstacle_max < obstacle_min)
    bad("obstacle_max", "finite and >= obstacle_min = " + format_number(obstacle_min), obstacle_max);
  if (obstacle_max > std::min(width, height))
    bad("obstacle_max", "at most the map's shorter side " + format_number(std::min(width, height)),
        obstacle_max);
  if (agents < 1 || static_cast<std::size_t>(agents) > limits::kMaxAgents)
    bad("agents", "in [1, " + std::to_string(limits::kMaxAgents) + "] (the scenario reader's limit)", agents);
  if (!finite_positive(radius_min)) bad("radius_min", in_range, radius_min);
  if (!std::isfinite(radius_max) || radius_max < radius_min)
    bad("radius_max", "finite and >= radius_min = " + format_number(radius_min), radius_max);
  if (2.0 * radius_max >= std::min(width, height))
    bad("radius_max", "below half the map's shorter side " + format_number(std::min(width, height) / 2.0),
        radius_max);
  if (!finite_positive(speed)) bad("speed", in_range, speed);
  if (max_attempts < 1) bad("max_attempts", ">= 1", max_attempts);
}

std::pair<double, double> default_obstacle_size(double width, double height) {
  const GeneratorSettings d;
  const double side = std::min(width, height);
  if (!(side > 0.0)) return {d.obstacle_min, d.obstacle_max};  // validate() names the bad size
  return {std::min(d.obstacle_min, side), std::min(d.obstacle_max, side)};
}

Scenario generate_scenario(const GeneratorSettings& settings, Rng& rng, const ReachabilityCheck& reachable,
                           ReachabilityRefusal refusal) {
  settings.validate();
  if (!reachable) throw std::invalid_argument("generate: no reachability check given");
  Scenario out;
  out.map.bounds = {Vec2(0.0, 0.0), Vec2(settings.width, settings.height)};
  for (int k = 0; k < settings.obstacles; ++k) out.map.obstacles.push_back(random_obstacle(settings, rng));
  const disk_path::RectGrid index(bounding_boxes(out.map.obstacles), out.map.bounds, 0.0);
  for (int i = 0; i < settings.agents; ++i)
    out.agents.push_back(place_agent(settings, out.map, index, out.agents, rng, reachable, refusal));
  return out;
}

}  // namespace cecbs
