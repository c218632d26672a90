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

// Geometric and semantic checks of a scenario built in code (the loader runs the
// same checks and reports the first problem at the place it was written).
// Checked: bounds finite with min < max; obstacles finite with min <= max and
// meeting the bounds (one wholly outside is an error); at
// least one agent; names unique and valid (agent_name_problem, agent.hpp); speed finite and > 0; start and
// goal finite; each start and goal body inside the bounds (a centre closer than
// r to a side is out; exactly r is in); clear of every obstacle (a disk touches
// a closed rectangle when distance(centre, rect) <= r, and touching counts); no
// two starts and no two goals closer than r_i + r_j. A body with a fixed
// heading is checked with its outline at Agent::theta (touching an obstacle
// or another body counts, touching the bounds from inside does not); any
// other body (disks; tangent headings, whose start heading the planner picks)
// as the disk of its bounding radius, so that it may turn freely at its start
// and goal. Problems come in that order.
struct ScenarioProblem {
  std::string field;    // e.g. "agents[2].start", "map.obstacles[0]"
  std::string message;  // e.g. "body (r=5) at [3, 20] leaves the bounds [[0, 0], [540, 540]]"
  int agent = -1;       // index into Scenario::agents, or -1
  int obstacle = -1;    // index into Map::obstacles, or -1
};
std::vector<ScenarioProblem> find_scenario_problems(const Scenario& scenario);
// Throws std::invalid_argument listing the problems, if any:
// "check_scenario: 2 problems; <field>: <message>; <field>: <message>".
void check_scenario(const Scenario& scenario);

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
