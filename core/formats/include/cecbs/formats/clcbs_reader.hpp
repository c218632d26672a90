#pragma once
// CL-CBS's benchmark instances (Wen et al., APRIL-ZJU/CL-CBS,
// benchmark/map<W>by<H>/.../*.yaml) as car scenarios, with the conventions its
// program fixes rather than the file:
//
//   map:
//     dimensions: [100, 100]          # the workspace [0, W] x [0, H]
//     obstacles: [[x, y], ...]        # points, each a circle of radius 0.8 (obsRadius);
//                                     # one wholly off the map (its empty maps' [-1, -1]) is left out
//   agents:
//     - {name: agent0, start: [x, y, yaw], goal: [x, y, yaw]}
//
// Every agent is CL-CBS's car (src/config.yaml): a box 2 wide, reaching 2
// ahead of and 1 behind its reference point (the rear axle), turning radius 3,
// allowed to reverse (its motion primitives drive both ways). Its yaw turns
// clockwise: CL-CBS drives a state along (cos(-yaw), sin(-yaw)) and draws the
// car's front there (src/cl_cbs.cpp, include/environment.hpp), so the
// heading, counter-clockwise from +x, is -yaw. Its files write right angles
// to two decimals (1.57, 3.14): a yaw within 0.005 of a multiple of pi / 2 is
// read as that multiple. CL-CBS plans in time steps of
// no set duration; the cars get speed 1, so a plan's time is its length.

#include <string>

#include "cecbs/core/scenario.hpp"

namespace cecbs {

inline constexpr double kClCbsObstacleRadius = 0.8;
inline constexpr double kClCbsTurningRadius = 3.0;
inline constexpr double kClCbsCarWidth = 2.0;
inline constexpr double kClCbsFront = 2.0;  // LF: rear axle to the front end
inline constexpr double kClCbsBack = 1.0;   // LB: rear axle to the back end

// Whether the YAML text is a CL-CBS instance: a top-level mapping with `map`
// and `agents` whose first agent's start is [x, y, yaw] (libMultiRobotPlanning's
// files, otherwise alike, give grid cells [x, y]). Parsed as the readers
// parse; false for a text that is not YAML.
bool looks_like_clcbs_instance(const std::string& yaml_text);

// Reads and checks the instance. Throws InputError naming file, line, column
// and field on YAML errors, a missing or unknown key, dimensions that are not
// two positive numbers, an obstacle that is not [x, y], a pose that is not
// [x, y, yaw]; and, in the instance's own terms (agents[i].start), on the
// first problem find_scenario_problems finds (a car touching an obstacle or
// another car at its start or goal pose, or leaving the map).
Scenario parse_clcbs_instance(const std::string& yaml_text, const std::string& source_name);

}  // namespace cecbs
