#pragma once
// The solution format (README.md, "Solution format"):
//
//   status: solved                 # solved|timeout|node_limit|infeasible|cancelled|invalid_input
//   message: "..."                 # only when Solution::message is not empty
//   statistics:
//     sum_of_costs: 1523.4         # the costs only for a status with a plan (has_plan),
//     makespan: 540.2              # and only those that are known
//     runtime_s: 0.83
//     seed: 1                      # only when Solution::seed is set
//     high_level_expanded: 12      # then Solution::counters, in order
//   settings:                      # only when Solution::settings is not empty; in order
//     eta_max: 5000
//   schedule:                      # every agent, in order; {} when there are none
//     a0:
//       - {x: 20, y: 20, t: 0}     # one point per line; theta: RAD too when the
//                                  # plan has a heading (AgentPlan::has_heading)
//   splines:                       # only for agents that have one
//     a0:
//       degree: 3
//       knots: [0, 0, 0, 0, 1, 1, 1, 1]
//       control_points: [[20, 20], [30, 25], [40, 30], [50, 40]]
//   raw_paths:                     # only for agents whose raw path is not empty
//     a0: [[20, 20], [50, 40]]

#include <string>

#include "cecbs/core/solution.hpp"

namespace cecbs {

// The YAML text of `solution`. Numbers are written in the shortest decimal form
// that reads back to the same double (std::to_chars; at most 17 significant
// digits), so they round-trip exactly; NaN and infinities as .nan, .inf, -.inf.
// Names are written plain when that is safe, else double-quoted. Settings values
// are written as their YAML text (text that is not one line of YAML becomes a
// quoted string). Throws std::invalid_argument for what the reader would reject
// or misread: an empty or repeated agent name, counter or setting key; a counter
// named sum_of_costs, makespan, flowtime, sum_of_lengths, total_wait, total_slowdown, runtime_s or seed; a
// spline that is not a valid B-spline (degree >= 1, at least degree + 1 control points, control points +
// degree + 1 knots, knots non-decreasing, all finite).
std::string solution_to_yaml(const Solution& solution);

// Writes solution_to_yaml(solution) to `path` with write_file_atomically
// (cecbs/formats/atomic_write.hpp: a new temporary file beside it renamed over
// it, or straight into a character device or FIFO), so a crash never leaves
// half a file and a failed write leaves an existing file untouched. Throws
// std::runtime_error naming the path (and the reason) if it cannot be written,
// std::invalid_argument as solution_to_yaml (before anything is written).
void write_solution(const std::string& path, const Solution& solution);

// Reads a solution. Throws InputError (file, 1-based line and column, field such
// as "schedule.a0[3].t") on: unreadable files; YAML syntax errors; a missing or
// unknown `status` (with a suggestion); unknown keys at any level (with a
// suggestion; `statistics` and `settings` take any key); repeated keys or agent
// names; non-numeric numbers; NaN or infinite coordinates, times, knots or
// control points (statistics may be .nan/.inf); a schedule point without x, y or
// t; theta (radians) on some points of an agent's schedule but not on all (an
// agent whose points carry theta reads with has_heading = true; whether the
// agent needs one is the validator's check, which knows the scenario); a seed that is not a non-negative
// integer; an invalid spline (as above); a spline or raw path for an agent that is not in `schedule`. Only
// `status` is required, and not even that when `schedule` is given: a plan written by another planner
// (a schedule alone) reads as Status::Solved, the solution it claims to be. Absent sections read as
// empty, absent statistics as unknown (sum_of_costs, makespan, ... empty; never 0). The agents keep the order
// of `schedule`; settings values are re-emitted as one line of flow YAML. Time order and the plan's validity
// are not checked here (that is the validator's job; Trajectory::check finds malformed points).
Solution read_solution(const std::string& path);
Solution parse_solution(const std::string& yaml_text, const std::string& source_name);

}  // namespace cecbs
