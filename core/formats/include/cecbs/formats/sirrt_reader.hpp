#pragma once
// SI-RRT*'s benchmark instances (Sim et al., joonyeol-sim/SI-RRT-Star,
// benchmark/<Env>/agents<N>/*.yaml) as exact continuous scenarios, with the
// conventions its program (src/main.cpp) fixes rather than the file:
//
//   agentNum: 10
//   startPoints: [[x, y], ...]      # robot i starts at startPoints[i]
//   goalPoints: [[x, y], ...]
//   obstacles:
//     - {center: [x, y], radius: R}               # a circle (CircleEnv)
//     - {center: [x, y], width: W, height: H}     # the box [x -+ W/2] x [y -+ H/2] (RectEnv)
//   width: 40                        # optional, the workspace [0, width] x [0, height]
//   height: 40
//
// Every robot is a disk of radius 0.5 moving at up to 0.5 length units per
// time unit (main.cpp sets both for every robot); robot i is named a<i>, in
// the order SI-CPP plans them. width and height are whole numbers (main.cpp
// reads them as integers), 40 when absent.

#include <string>

#include "cecbs/core/scenario.hpp"

namespace cecbs {

inline constexpr double kSiRrtRadius = 0.5;
inline constexpr double kSiRrtSpeed = 0.5;

// Whether the YAML text is an SI-RRT* instance: its top-level mapping has the
// key `startPoints` or `agentNum` (which no other format cecbs reads has), in
// any YAML style. The text is parsed as the readers parse it, so such a key in
// a comment, a string or a nested mapping does not count; false for a text
// that is not YAML (the reader it goes to instead names the error).
bool looks_like_sirrt_instance(const std::string& yaml_text);

// Reads and checks the instance. Throws InputError naming file, line, column
// and field on: YAML errors; a missing or unknown key (with a suggestion); an
// agentNum that is not a positive integer or differs from the number of start
// or goal points; a point that is not [x, y]; an obstacle with neither
// `radius` nor `width` and `height`, or with both; a radius, width or height
// that is not > 0; a width or height of the map that is not a positive
// integer. The scenario then passes check_scenario (a start on an obstacle is
// an InputError at that agent's point).
Scenario parse_sirrt_instance(const std::string& yaml_text, const std::string& source_name);

}  // namespace cecbs
