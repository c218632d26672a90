#pragma once
// The checks every scenario passes, built in code or read from a file
// (load_scenario, formats/scenario_io.hpp, runs them and reports the first problem
// at the place it was written).

#include <string>
#include <vector>

#include "cecbs/core/scenario.hpp"

namespace cecbs {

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

}  // namespace cecbs
