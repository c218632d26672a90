#pragma once
// Reading scenarios from YAML (format in README.md, "Scenario format"):
//
//   map:
//     bounds: [[0, 0], [540, 540]]     # or dimensions: [540, 540] == [[0, 0], [540, 540]]
//     obstacles:                       # closed axis-aligned rectangles; may be empty or absent
//       - {min: [100, 120], max: [140, 300]}
//   defaults: {radius: 5, speed: 1}    # optional; used where an agent omits them
//   agents:
//     - {name: a0, start: [20, 20], goal: [500, 500], radius: 5, speed: 1}
//   planner: {seed: 1}                 # optional; kept raw, never validated here
//
// Every agent needs a `name` (a scalar, unique, agent_name_problem's rule), a `start` and a
// `goal`; the body and `speed` may come from `defaults`. The body is `radius: R`
// (Body::disk(R)) or `shape: {type: disk, radius: R}` | `{type: box, size: [l, w]}`
// | `{type: polygon, vertices: [[x, y], ...]}` (Body::disk / box / polygon);
// `heading: tangent | fixed` and `theta: DEG` (degrees in YAML, radians in
// Agent::theta; theta requires heading: fixed; fixed without theta is 0). An
// agent's own keys beat the defaults' (its radius beats a default shape).
// Units: any consistent length unit; time = length / speed.

#include <string>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/scenario_check.hpp"

namespace cecbs {

// Reads and checks a scenario file. Throws InputError naming file, line, column
// (1-based) and field (e.g. "agents[2].radius") on: unreadable file or YAML
// syntax error; missing `map` or `agents`; no agents; non-numeric, NaN or
// infinite numbers; points that are not two numbers; radius <= 0; speed <= 0; a
// missing body or speed without a default; radius and shape in one map; a bad
// shape (unknown type, a key of another type, size <= 0, a polygon that
// Body::polygon rejects, with its message); an unknown heading; theta without
// heading: fixed; `bounds` and `dimensions` both
// given (or neither); bounds with min >= max; obstacle min > max; a start or
// goal whose body leaves the bounds or touches/overlaps an obstacle; two starts
// (or two goals) whose bodies overlap; duplicate names; repeated keys; wrong node
// types (a map where a list is expected, ...); unknown keys at any level, with a
// suggestion of the nearest known key ("unknown key 'raduis' (did you mean
// 'radius'?)"). A null `obstacles`, `defaults` or `planner` reads as empty.
// `planner:` entries are kept raw (Scenario::planner): each value re-emitted as
// one line of flow YAML, its mark where the key was written; the modules that
// own those settings validate them. Scenario::source is `path` (`source_name`).
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name);

// Writes a scenario as YAML in the documented format (used by generators and
// converters): bounds (never dimensions), one obstacle and one agent per line
// (flow style), the body (radius for disks, shape: {type: polygon, ...} for
// every other body), heading: fixed and theta (degrees) where the heading is
// fixed, speed on every agent, numbers in their shortest exact form (theta as
// the degrees that read back to the same radians where such exist), the
// planner entries in key order with their raw text (text that is not one line
// of YAML is written as a quoted string). Does not check the scenario.
// Round-trips through parse_scenario: the same numbers bit for bit.
std::string scenario_to_yaml(const Scenario& scenario);

}  // namespace cecbs
