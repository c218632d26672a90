// scenario_to_yaml, the writer of the scenario format. The reader is
// yaml_scenario_reader.cpp; the checks are core's (cecbs/core/scenario_check.hpp).

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "cecbs/formats/scenario_io.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

// theta [rad] as degrees that read back (deg * pi / 180) to the same double:
// the nearest decimal first, then its neighbours an ulp at a time.
std::string theta_degrees(double theta) {
  const double deg = theta * 180.0 / std::numbers::pi;
  double up = deg;
  double down = deg;
  for (int k = 0; k < 64; ++k) {
    if (up * std::numbers::pi / 180.0 == theta) return format_number(up);
    if (down * std::numbers::pi / 180.0 == theta) return format_number(down);
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
  }
  return format_number(deg);  // no exact preimage nearby: the nearest degrees
}

// radius: R, or shape: {...}; then heading and theta when they differ from
// the reader's defaults.
std::string body_yaml(const Agent& a) {
  std::string out;
  if (a.body.is_disk()) {
    out = "radius: " + format_number(a.body.radius());
  } else {
    out = "shape: {type: polygon, vertices: [";
    const std::vector<Vec2>& v = a.body.vertices();
    for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + format_point(v[k]);
    out += "]}";
  }
  if (a.is_car()) {
    out += ", kinematics: {type: car, turning_radius: " + format_number(a.kinematics.turning_radius) +
           ", reverse: " + (a.kinematics.reverse ? "true" : "false") + "}";
    return out;
  }
  if (a.heading == HeadingMode::Fixed) out += ", heading: fixed, theta: " + theta_degrees(a.theta);
  return out;
}

// [x, y], or [x, y, degrees] at a car's given heading.
std::string end_yaml(const Vec2& p, const std::optional<double>& theta) {
  if (!theta) return format_point(p);
  return "[" + format_number(p.x()) + ", " + format_number(p.y()) + ", " + theta_degrees(*theta) + "]";
}

}  // namespace

std::string scenario_to_yaml(const Scenario& scenario) {
  std::string out = "map:\n  bounds: " + format_rect(scenario.map.bounds) + "\n";
  if (scenario.map.obstacles.empty()) out += "  obstacles: []\n";
  if (!scenario.map.obstacles.empty()) out += "  obstacles:\n";
  for (const Obstacle& o : scenario.map.obstacles) {
    if (o.is_box())
      out += "    - {min: " + format_point(o.box().min) + ", max: " + format_point(o.box().max) + "}\n";
    else
      out += "    - " + o.describe() + "\n";
  }
  out += scenario.agents.empty() ? "agents: []\n" : "agents:\n";
  for (const Agent& a : scenario.agents)
    out += "  - {name: " + yaml_io::format_string(a.name) +
           ", start: " + end_yaml(a.start, a.is_car() ? std::optional<double>(a.start_theta) : std::nullopt) +
           ", goal: " + end_yaml(a.goal, a.is_car() ? a.goal_theta : std::nullopt) + ", " + body_yaml(a) +
           ", speed: " + format_number(a.speed) + "}\n";
  if (!scenario.planner.empty()) out += "planner:\n";
  for (const auto& [key, setting] : scenario.planner)
    out += "  " + yaml_io::format_string(key) + ": " + yaml_io::format_raw_value(setting.yaml) + "\n";
  return out;
}

}  // namespace cecbs
