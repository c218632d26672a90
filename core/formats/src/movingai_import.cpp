// MovingAI grids as continuous scenarios (movingai.hpp): the map from the block
// cover, agents from a .scen file or from random free cells.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/formats/grid_instance.hpp"
#include "cecbs/formats/movingai.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

[[noreturn]] void bad(const std::string& what, const std::string& rule, double got) {
  throw std::invalid_argument("import: " + what + " must be " + rule + " (got " + format_number(got) + ")");
}

std::string cell_text(int x, int y) {
  return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

Agent cell_agent(const GridMap& grid, const GridImportSettings& s, std::size_t index, int sx, int sy, int gx,
                 int gy) {
  Agent a;
  a.name = default_agent_name(index);
  a.start = cell_centre(grid, s.cell, sx, sy);
  a.goal = cell_centre(grid, s.cell, gx, gy);
  a.body = Body::disk(s.agent_radius());
  a.speed = s.speed;
  return a;
}

// One end of a .scen entry: inside the grid and on a free cell.
void check_entry_cell(const GridMap& grid, const GridImportSettings& s, const std::string& source,
                      const ScenEntry& e, const char* what, int x, int y) {
  const SourceMark mark{source, e.line, 0};
  if (x >= grid.width || y >= grid.height)
    throw InputError(mark, what,
                     "cell " + cell_text(x, y) + " is outside the " + std::to_string(grid.width) + " x " +
                         std::to_string(grid.height) + " map");
  if (terrain_blocked(grid.terrain(x, y), s.sw_passable))
    throw InputError(
        mark, what, "cell " + cell_text(x, y) + " is blocked ('" + std::string(1, grid.terrain(x, y)) + "')");
}

// The file name of a path, without its folders ("maps/room.map" -> "room.map").
std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

void check_entry(const GridMap& grid, const GridImportSettings& s, const std::string& source,
                 const ScenEntry& e) {
  // A .scen entry names the map it was made for; another map would turn its
  // cells into nonsense (blocked starts at best, a wrong instance at worst).
  if (!e.map.empty() && !grid.source.empty() && file_name(e.map) != file_name(grid.source))
    throw InputError({source, e.line, 0}, "entry",
                     "the entry is for the map '" + e.map + "' (" + std::to_string(e.map_width) + " x " +
                         std::to_string(e.map_height) + "), not '" + file_name(grid.source) +
                         "': give the .scen file of that map");
  if (e.map_width != grid.width || e.map_height != grid.height)
    throw InputError({source, e.line, 0}, "entry",
                     "the entry is for a " + std::to_string(e.map_width) + " x " +
                         std::to_string(e.map_height) + " map, " +
                         (grid.source.empty() ? std::string("the map") : grid.source) + " is " +
                         std::to_string(grid.width) + " x " + std::to_string(grid.height));
  check_entry_cell(grid, s, source, e, "start", e.start_x, e.start_y);
  check_entry_cell(grid, s, source, e, "goal", e.goal_x, e.goal_y);
}

std::vector<std::pair<int, int>> free_cells(const GridMap& grid, bool sw_passable) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x)
      if (!terrain_blocked(grid.terrain(x, y), sw_passable)) out.emplace_back(x, y);
  return out;
}

// Removes entry k of `pool` (order does not matter, the draws index it afresh).
void take(std::vector<std::size_t>& pool, std::size_t k) {
  pool[k] = pool.back();
  pool.pop_back();
}

}  // namespace

void GridImportSettings::validate() const {
  if (!std::isfinite(cell) || cell <= 0.0) bad("cell", "finite and > 0", cell);
  if (!std::isfinite(radius) || radius < 0.0) bad("radius", "finite and >= 0 (0 = the default)", radius);
  if (agent_radius() >= cell / 2.0)
    bad("radius",
        "below half the cell " + format_number(cell / 2.0) +
            " (a body at a cell centre would touch "
            "the next cell)",
        agent_radius());
  if (!std::isfinite(speed) || speed <= 0.0) bad("speed", "finite and > 0", speed);
  if (agents < 0) bad("agents", ">= 0", agents);
  if (max_attempts < 1) bad("max_attempts", ">= 1", max_attempts);
}

double GridImportSettings::agent_radius() const {
  return radius > 0.0 ? radius : std::numbers::sqrt2 / 4.0 * cell;
}

Scenario grid_to_scenario(const GridMap& grid, const GridImportSettings& settings) {
  settings.validate();
  Scenario out;
  out.map.bounds = {Vec2(0.0, 0.0), Vec2(grid.width * settings.cell, grid.height * settings.cell)};
  const double side = std::max(out.map.bounds.max.x(), out.map.bounds.max.y());
  if (side > limits::kMaxMagnitude)
    bad("cell", "at most " + format_number(limits::kMaxMagnitude) + " / the map's longer side",
        settings.cell);
  const std::vector<CellBlock> blocks = cover_blocked_cells(grid, settings.sw_passable);
  if (blocks.size() > limits::kMaxObstacles)
    throw std::invalid_argument("import: the blocked cells of " +
                                (grid.source.empty() ? std::string("the map") : grid.source) + " make " +
                                std::to_string(blocks.size()) + " rectangles, more than the limit of " +
                                std::to_string(limits::kMaxObstacles) + " obstacles");
  out.map.obstacles.reserve(blocks.size());
  for (const CellBlock& b : blocks) out.map.obstacles.push_back(block_rect(grid, settings.cell, b));
  return out;
}

namespace {

// The first settings.agents entries of `scen` (all if 0) on `grid`, named after
// `names` (a0, a1, ... where it has no entry), each problem at its entry's line.
Scenario import_entries(const GridMap& grid, const ScenFile& scen, const std::vector<std::string>& names,
                        const GridImportSettings& settings) {
  Scenario out = grid_to_scenario(grid, settings);
  const std::size_t n =
      settings.agents == 0 ? scen.entries.size() : static_cast<std::size_t>(settings.agents);
  if (n > scen.entries.size() || n == 0)
    throw InputError({scen.source, 0, 0}, "agents",
                     "the scenario file has " + std::to_string(scen.entries.size()) + " entries, " +
                         std::to_string(n) + " agents were asked for");
  for (std::size_t i = 0; i < n; ++i) {
    const ScenEntry& e = scen.entries[i];
    check_entry(grid, settings, scen.source, e);
    out.agents.push_back(cell_agent(grid, settings, i, e.start_x, e.start_y, e.goal_x, e.goal_y));
    if (i < names.size() && !names[i].empty()) out.agents.back().name = names[i];
  }
  // Two entries on one cell, and bad names, are the only ways left to break a scenario check.
  for (const ScenarioProblem& p : find_scenario_problems(out)) {
    const int line = p.agent >= 0 ? scen.entries[static_cast<std::size_t>(p.agent)].line : 0;
    throw InputError({scen.source, line, 0}, p.field, p.message);
  }
  return out;
}

}  // namespace

Scenario import_movingai_scen(const GridMap& grid, const ScenFile& scen, const GridImportSettings& settings) {
  return import_entries(grid, scen, {}, settings);
}

Scenario import_grid_instance(const GridInstance& instance, const GridImportSettings& settings) {
  return import_entries(instance.grid, instance.tasks, instance.names, settings);
}

Scenario import_movingai_random(const GridMap& grid, const GridImportSettings& settings, Rng& rng) {
  Scenario out = grid_to_scenario(grid, settings);
  if (settings.agents < 1 || static_cast<std::size_t>(settings.agents) > limits::kMaxAgents)
    bad("agents", "in [1, " + std::to_string(limits::kMaxAgents) + "] for random agents", settings.agents);
  const std::vector<int> component = free_cell_components(grid, settings.sw_passable);
  const auto component_of = [&](const std::pair<int, int>& cell) {
    return component[static_cast<std::size_t>(cell.second) * static_cast<std::size_t>(grid.width) +
                     static_cast<std::size_t>(cell.first)];
  };
  const std::vector<std::pair<int, int>> cells = free_cells(grid, settings.sw_passable);
  const std::size_t n = static_cast<std::size_t>(settings.agents);
  if (cells.size() < std::max<std::size_t>(n, 2))
    throw std::invalid_argument("import: " + std::to_string(n) + " agents need at least " +
                                std::to_string(std::max<std::size_t>(n, 2)) + " free cells, " +
                                (grid.source.empty() ? std::string("the map") : grid.source) + " has " +
                                std::to_string(cells.size()));
  std::vector<std::size_t> starts(cells.size()), goals(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) starts[k] = goals[k] = k;
  for (std::size_t i = 0; i < n; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < settings.max_attempts && !placed; ++attempt) {
      const std::size_t ks = uniform_index(rng, starts.size());
      const std::size_t kg = uniform_index(rng, goals.size());
      if (starts[ks] == goals[kg]) continue;
      if (component_of(cells[starts[ks]]) != component_of(cells[goals[kg]])) continue;
      const auto [sx, sy] = cells[starts[ks]];
      const auto [gx, gy] = cells[goals[kg]];
      out.agents.push_back(cell_agent(grid, settings, i, sx, sy, gx, gy));
      take(starts, ks);
      take(goals, kg);
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("import: agent a" + std::to_string(i) +
                               ": no reachable pair of free cells in " +
                               std::to_string(settings.max_attempts) +
                               " attempts; the map's free space may be split into small pieces");
  }
  return out;
}

}  // namespace cecbs
