#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/kinematics.hpp"

namespace cecbs {

// How a non-disk body is oriented along its path. Tangent: the body x axis
// follows the direction of motion (the trajectory's theta is that direction);
// Fixed: the body never turns, every theta equals Agent::theta. Disks look the
// same at every heading: the scenario reader refuses a heading given to one.
enum class HeadingMode { Tangent, Fixed };

// One robot: it moves at its `speed` (length units per time unit, > 0) from
// `start` to `goal` along a curve, standing still on the way where the planner's
// `waiting` setting allows it, and parks at the goal afterwards. A car
// (kinematics.hpp) also starts at the heading start_theta and, when goal_theta
// is given, ends at it; its heading is its path's tangent, so `heading` and
// `theta` do not apply to it.
struct Agent {
  std::string name;
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  Body body = Body::disk(1.0);
  double speed = 1.0;
  HeadingMode heading = HeadingMode::Tangent;  // ignored for disks
  double theta = 0.0;                          // [rad] body heading when heading == Fixed
  Kinematics kinematics{};                     // holonomic unless a car
  double start_theta = 0.0;                    // [rad] a car's heading at its start
  std::optional<double> goal_theta{};          // [rad] a car's heading at its goal (none: any)

  // Radius of the body's bounding circle (the disk's radius for disks).
  double radius() const { return body.bounding_radius(); }
  bool is_car() const { return kinematics.is_car(); }
  // Whether the plan carries a heading: for non-disk bodies, and for every car
  // (its heading is its direction of travel, whatever its shape).
  bool has_heading() const { return !body.is_disk() || is_car(); }
};

// The longest agent name, in bytes. Names are keys of a solution file; with at
// most 256 bytes and no control characters a name's quoted form has at most
// 514 characters, within the 1024 that YAML (and yaml-cpp) allow a key.
inline constexpr std::size_t kMaxAgentNameBytes = 256;

// Why `name` cannot name an agent, or nullopt: it is empty, longer than
// kMaxAgentNameBytes or holds a control character (U+0000-U+001F, U+007F: a
// name is one line of text). The scenario and solution readers and the
// solution writer apply this one rule, so every name written reads back.
std::optional<std::string> agent_name_problem(std::string_view name);

// "a<index>": the name of an agent that its source does not name (generated
// scenarios, imported grid instances, Python dicts without a name).
std::string default_agent_name(std::size_t index);

}  // namespace cecbs
