#pragma once
// MovingAI grid benchmarks (Sturtevant, "Benchmarks for Grid-Based Pathfinding",
// IEEE TCIAIG 4(2), 2012) as continuous scenarios (`cecbs import`).
//
// Map file (.map):              Scenario file (.scen):
//   type octile                   version 1
//   height H                      <bucket> <map> <W> <H> <sx> <sy> <gx> <gy> <optimal length>
//   width W                       ... one agent a line, fields separated by tabs or spaces
//   map
//   <H rows of W characters>
// Terrain: '.' and 'G' are free; '@', 'O', 'T' are blocked; 'S' (swamp) and 'W'
// (water) are blocked unless `sw_passable`. Column x and row y address cell
// (x, y); row 0 is the first row of the text, the top of the picture.
//
// Continuous frame (cell side C, the map H rows high): y points up, so cell
// (x, y) of the file is the square [x*C, (x+1)*C] x [(H-1-y)*C, (H-y)*C] and its
// centre is ((x + 1/2) C, (H - y - 1/2) C). The bounds are [0, W*C] x [0, H*C].
// The .scen coordinates are cells of the same file frame and convert the same way.

#include <cstdint>
#include <string>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs {

struct GridMap {
  int width = 0;
  int height = 0;
  std::vector<std::string> rows;  // `height` rows of `width` terrain characters; rows[y][x] is cell (x, y)
  std::string source;             // file it was read from

  char terrain(int x, int y) const { return rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]; }
};

// True for blocked terrain ('@', 'O', 'T', and 'S', 'W' unless sw_passable).
// Throws std::invalid_argument for a character that is not terrain.
bool terrain_blocked(char c, bool sw_passable);

// Reads a .map file. Throws InputError naming file, line (and column for a bad
// character) and field on: an unreadable file; a header other than the four
// lines `type octile`, `height H`, `width W`, `map` (H and W positive integers,
// height and width in either order); a row that is not W characters long; fewer
// or more than H rows (blank lines after the last row are allowed); an unknown
// terrain character. Carriage returns at line ends are ignored.
GridMap load_movingai_map(const std::string& path);
GridMap parse_movingai_map(const std::string& text, const std::string& source_name);

struct ScenEntry {
  int bucket = 0;
  std::string map;  // the map file named by the entry (informational)
  int map_width = 0;
  int map_height = 0;
  int start_x = 0, start_y = 0;  // cells in the file frame
  int goal_x = 0, goal_y = 0;
  double optimal_length = 0.0;  // 8-connected optimum given by the suite [cells]
  int line = 0;                 // 1-based line of the entry
};

struct ScenFile {
  std::string source;
  std::vector<ScenEntry> entries;  // in file order
};

// Reads a .scen file. Throws InputError naming file, line and field on: an
// unreadable file; a first line other than `version <number>`; an entry without
// exactly 9 fields; a bucket, size or coordinate that is not a non-negative
// integer; an optimal length that is not a finite number >= 0. Blank lines are skipped.
ScenFile load_movingai_scen(const std::string& path);
ScenFile parse_movingai_scen(const std::string& text, const std::string& source_name);

// Blocked cells x0 <= x < x1, y0 <= y < y1 (file frame).
struct CellBlock {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// A cover of the blocked cells by disjoint blocks, by a greedy sweep: each row's
// maximal runs of blocked cells, and a run identical to one directly above it
// extends that block downwards. Guaranteed: every blocked cell lies in exactly
// one block and no free cell in any; blocks in order of their top row, then x0.
std::vector<CellBlock> cover_blocked_cells(const GridMap& grid, bool sw_passable);

// The 4-connected components of the free cells: label[y * width + x] is the
// component of cell (x, y), numbered 0, 1, ... in row-major order of their first
// cell, or -1 for a blocked cell. O(width * height).
std::vector<int> free_cell_components(const GridMap& grid, bool sw_passable);

// The continuous rectangle of a block and the centre of a cell (frame above).
Rect block_rect(const GridMap& grid, double cell, const CellBlock& block);
Vec2 cell_centre(const GridMap& grid, double cell, int x, int y);

struct GridImportSettings {
  double cell = 1.0;    // side of one grid cell [length units]
  double radius = 0.0;  // agent radius [length units]; 0 = sqrt(2)/4 * cell (the radius CCBS uses)
  double speed = 1.0;   // [length units per time unit]
  int agents = 0;       // agents to import; 0 = every entry of a .scen file (needed > 0 for random agents)
  bool sw_passable = false;  // 'S' and 'W' count as free
  int max_attempts = 1000;   // random (start, goal) cell pairs tried per agent

  // Throws std::invalid_argument naming the bad value on: cell not finite and
  // > 0; radius not finite, < 0, or >= cell / 2 (a body at a cell centre would
  // touch the neighbouring cells); speed not finite and > 0; agents < 0;
  // max_attempts < 1.
  void validate() const;
  double agent_radius() const;  // `radius`, or its default
};

// The map alone: bounds [0, W*C] x [0, H*C], one obstacle per block of
// cover_blocked_cells, no agents. Throws std::invalid_argument as
// settings.validate(), and when there are more blocks than
// limits::kMaxObstacles or the bounds exceed limits::kMaxMagnitude
// (core/input_limits.hpp: the scenario reader would refuse the result).
Scenario grid_to_scenario(const GridMap& grid, const GridImportSettings& settings);

// The map and the first `settings.agents` entries of `scen` (all if 0) as
// agents a0, a1, ... at their cell centres. Throws InputError at the entry's
// line when its map size differs from the grid's, a start or goal lies outside
// the grid or on a blocked cell, or the agent overlaps an earlier one (two equal
// start cells); at the file (no line) when it has fewer entries than asked for.
Scenario import_movingai_scen(const GridMap& grid, const ScenFile& scen, const GridImportSettings& settings);

// The map and `settings.agents` agents on random free cells: starts pairwise
// distinct, goals pairwise distinct, each goal != its start and in the start's
// component of free_cell_components (a pair that is not is drawn again, up to
// max_attempts times per agent). For a disk of radius < cell / 2 at cell
// centres that is exactly continuous reachability: the centre can cross between
// edge-sharing free cells, and a corner point only where all four cells around
// it are free, so the cells a free path visits are 4-connected. Cells are drawn
// with uniform_index over the free cells still unused, through `rng` only, so a
// seed reproduces the scenario. O(width * height + agents * max_attempts).
// Throws std::invalid_argument as grid_to_scenario, when settings.agents < 1 or
// above limits::kMaxAgents, or the grid has fewer than max(agents, 2) free
// cells; std::runtime_error when an agent cannot be placed.
Scenario import_movingai_random(const GridMap& grid, const GridImportSettings& settings, Rng& rng);

}  // namespace cecbs
