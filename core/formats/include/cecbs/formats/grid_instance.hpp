#pragma once
// Grid MAPF instances written for other planners, as continuous scenarios
// (`cecbs import`), through the same conversion as the MovingAI benchmarks
// (movingai.hpp): blocked cells merged into rectangles, agents at cell centres.
//
// Every reader fills a GridInstance in the MovingAI file frame: cell (x, y),
// row y = 0 the top row, terrain '.' free and '@' blocked. It then converts
// with the frame of movingai.hpp: cell (x, y) is the square
// [x*C, (x+1)*C] x [(H-1-y)*C, (H-y)*C], y up.
//
// libMultiRobotPlanning's YAML (Hoenig et al.; its examples and benchmark/):
//   map:
//     dimensions: [W, H]
//     obstacles:                      # blocked cells [x, y], 0 <= x < W, 0 <= y < H
//       - [2, 1]                      # (also written `!!python/tuple [2, 1]`)
//   agents:
//     - {name: agent0, start: [0, 0], goal: [4, 0]}
// Its y axis points up (its pictures put cell (x, y) at (x, y) on the plot),
// so its cell (x, y) is file-frame cell (x, H-1-y): the square
// [x*C, (x+1)*C] x [y*C, (y+1)*C] of the scenario, and its start [x, y] the
// point ((x + 1/2) C, (y + 1/2) C).

#include <string>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/formats/movingai.hpp"

namespace cecbs {

struct GridInstance {
  GridMap grid;                    // '.' free and '@' blocked cells, file frame
  ScenFile tasks;                  // one entry per agent (cells in the file frame, the source line)
  std::vector<std::string> names;  // agent names in entry order; none or "" = a<index>
};

// The grid and the first settings.agents tasks (all if 0) as a scenario:
// import_movingai_scen, then the agents renamed after `names`. Throws as
// import_movingai_scen, and InputError at the task's line when a name breaks
// the scenario's rules (find_scenario_problems: empty, repeated, too long).
Scenario import_grid_instance(const GridInstance& instance, const GridImportSettings& settings);

// The largest grid a reader builds, in cells (width * height): the grid is held
// as one byte per cell, and a MovingAI map of more cells would exceed the
// input size limit (core/input_limits.hpp) anyway.
inline constexpr std::size_t kMaxGridCells = std::size_t{64} << 20;

// Reads libMultiRobotPlanning's YAML (above). Throws InputError naming file,
// line, column and field on: unreadable files and YAML syntax errors; a missing
// `map`, `map.dimensions` or `agents`; unknown keys (with a suggestion;
// `potentialGoals`, libMultiRobotPlanning's task assignment, is refused by
// name); dimensions that are not two positive integers or exceed kMaxGridCells;
// a cell that is not [x, y] of integers inside the grid; an agent without a
// start or goal, or with one on an obstacle cell. Repeated obstacle cells are allowed (they block one cell).
GridInstance load_libmrp_instance(const std::string& path);
GridInstance parse_libmrp_instance(const std::string& yaml_text, const std::string& source_name);

// The whole file as text, as every cecbs reader reads it: InputError (file, no
// line) when it cannot be read or is larger than limits::kMaxInputBytes.
std::string read_input_file(const std::string& path);

}  // namespace cecbs
