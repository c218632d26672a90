// load_libmrp_instance / parse_libmrp_instance: libMultiRobotPlanning's grid
// YAML as a GridInstance (grid_instance.hpp), checked field by field with
// yaml-cpp marks.

#include <cmath>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/grid_instance.hpp"
#include "map_agents_layout_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

using yaml_io::MapView;
using yaml_io::YamlContext;

// A whole number in [lo, hi] (a coordinate or a side of the grid).
int read_int(const YamlContext& ctx, const YAML::Node& node, const std::string& field, int lo, long long hi,
             const std::string& rule) {
  const double v = yaml_io::read_number(ctx, node, field);
  if (v != std::floor(v) || v < lo || v > static_cast<double>(hi))
    ctx.fail(node, field, "expected " + rule + ", got " + format_number(v));
  return static_cast<int>(v);
}

struct Cell {
  int x = 0, y = 0;
};

// [x, y] inside a width x height grid, in libMultiRobotPlanning's frame.
Cell read_cell(const YamlContext& ctx, const YAML::Node& node, const std::string& field, int width,
               int height) {
  if (!node.IsSequence() || node.size() != 2)
    ctx.fail(node, field, "expected a cell [x, y], got " + yaml_io::describe(node));
  const std::string inside = " of the " + std::to_string(width) + " x " + std::to_string(height) + " grid";
  return {read_int(ctx, node[0], field + "[0]", 0, width - 1,
                   "an integer column 0.." + std::to_string(width - 1) + inside),
          read_int(ctx, node[1], field + "[1]", 0, height - 1,
                   "an integer row 0.." + std::to_string(height - 1) + inside)};
}

int line_of(const YamlContext& ctx, const YAML::Node& node) {
  return ctx.mark(node).line;
}

void read_dimensions(const YamlContext& ctx, const MapView& map, GridMap& grid) {
  const YAML::Node& dims = map.require("dimensions");
  const std::string field = map.field("dimensions");
  if (!dims.IsSequence() || dims.size() != 2)
    ctx.fail(dims, field, "expected [width, height] in cells, got " + yaml_io::describe(dims));
  const long long cap = static_cast<long long>(kMaxGridCells);
  grid.width = read_int(ctx, dims[0], field + "[0]", 1, cap, "a positive integer width");
  grid.height = read_int(ctx, dims[1], field + "[1]", 1, cap, "a positive integer height");
  if (static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height) > kMaxGridCells)
    ctx.fail(dims, field,
             "a grid of " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                 " cells is more than the limit of " + std::to_string(kMaxGridCells) + " cells");
}

void read_obstacles(const YamlContext& ctx, const MapView& map, GridMap& grid) {
  grid.rows.assign(static_cast<std::size_t>(grid.height),
                   std::string(static_cast<std::size_t>(grid.width), '.'));
  const YAML::Node* list = map.find("obstacles");
  if (!list || list->IsNull()) return;
  const std::string field = map.field("obstacles");
  yaml_io::expect_list_of_at_most(ctx, *list, field, kMaxGridCells, "obstacle cells");
  for (std::size_t k = 0; k < list->size(); ++k) {
    const Cell c = read_cell(ctx, (*list)[k], yaml_io::field_index(field, k), grid.width, grid.height);
    grid.rows[static_cast<std::size_t>(grid.height - 1 - c.y)][static_cast<std::size_t>(c.x)] = '@';
  }
}

// An agent's start or goal, which must be a free cell (said in the file's own [x, y]).
Cell read_free_cell(const YamlContext& ctx, const MapView& agent, const char* key, const GridMap& grid) {
  const YAML::Node& node = agent.require(key);
  const Cell c = read_cell(ctx, node, agent.field(key), grid.width, grid.height);
  if (grid.rows[static_cast<std::size_t>(grid.height - 1 - c.y)][static_cast<std::size_t>(c.x)] == '@')
    ctx.fail(node, agent.field(key),
             "cell [" + std::to_string(c.x) + ", " + std::to_string(c.y) + "] is an obstacle");
  return c;
}

void read_agents(const YamlContext& ctx, const MapView& top, GridInstance& out) {
  const YAML::Node& list = top.require("agents");
  yaml_io::expect_list_of_at_most(ctx, list, "agents", limits::kMaxAgents, "agents");
  const GridMap& grid = out.grid;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string field = yaml_io::field_index("agents", k);
    if (list[k].IsMap() && list[k]["potentialGoals"])
      ctx.fail(list[k]["potentialGoals"], field + ".potentialGoals",
               "task assignment (potentialGoals) is not supported: give each agent one goal");
    const MapView agent(ctx, list[k], field, &detail::kLayoutAgentKeys);
    const Cell s = read_free_cell(ctx, agent, "start", grid);
    const Cell g = read_free_cell(ctx, agent, "goal", grid);
    ScenEntry e;
    e.map = ctx.source();
    e.map_width = grid.width;
    e.map_height = grid.height;
    e.start_x = s.x;
    e.start_y = grid.height - 1 - s.y;
    e.goal_x = g.x;
    e.goal_y = grid.height - 1 - g.y;
    e.line = line_of(ctx, list[k]);
    out.tasks.entries.push_back(e);
    const YAML::Node* name = agent.find("name");
    out.names.push_back(name ? yaml_io::read_text(ctx, *name, agent.field("name")) : std::string());
  }
}

// The value of `key` in a map node, if it has one (never an invalid node).
std::optional<YAML::Node> child(const YAML::Node& node, std::string_view key) {
  if (!node.IsMap()) return std::nullopt;
  for (const auto& kv : node)
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
  return std::nullopt;
}

// A key only cecbs's own scenario format has (a top-level `defaults` or
// `planner`, `map.bounds`, the first agent's `radius`, `shape` or `speed`; a
// cecbs scenario always has one, since every agent needs a body and a speed),
// as its field and node; none for anything else.
std::optional<std::pair<std::string, YAML::Node>> scenario_key(const YAML::Node& root) {
  for (const char* key : {"defaults", "planner"})
    if (const auto v = child(root, key)) return std::pair{std::string(key), *v};
  if (const auto map = child(root, "map"))
    if (const auto bounds = child(*map, "bounds")) return std::pair{std::string("map.bounds"), *bounds};
  const auto agents = child(root, "agents");
  if (agents && agents->IsSequence() && agents->size() > 0)
    for (const char* key : {"radius", "shape", "speed"})
      if (const auto v = child((*agents)[0], key)) return std::pair{"agents[0]." + std::string(key), *v};
  return std::nullopt;
}

}  // namespace

GridInstance parse_libmrp_instance(const std::string& yaml_text, const std::string& source_name) {
  const YamlContext ctx(source_name);
  const YAML::Node root = yaml_io::load_document(yaml_text, ctx);
  if (const auto own = scenario_key(root))
    ctx.fail(own->second, own->first,
             "this is a cecbs scenario already (libMultiRobotPlanning has no '" + own->first +
                 "'): give it to solve, validate or render as it is; import converts grid instances");
  const MapView top(ctx, root, "", &detail::kLayoutTopKeys);
  const MapView map(ctx, top.require("map"), "map", &detail::kLayoutMapKeys);
  GridInstance out;
  out.grid.source = source_name;
  out.tasks.source = source_name;
  read_dimensions(ctx, map, out.grid);
  read_obstacles(ctx, map, out.grid);
  read_agents(ctx, top, out);
  return out;
}

GridInstance load_libmrp_instance(const std::string& path) {
  return parse_libmrp_instance(yaml_io::read_text_file(path), path);
}

std::string read_input_file(const std::string& path) {
  return yaml_io::read_text_file(path);
}

}  // namespace cecbs
