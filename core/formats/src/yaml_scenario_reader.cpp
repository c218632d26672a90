// parse_scenario / load_scenario: the scenario format of README.md
// ("Scenario format"), checked field by field with yaml-cpp marks, then
// geometrically by find_scenario_problems, whose fields are mapped back to the
// place in the file where they were written.

#include <algorithm>
#include <map>
#include <numbers>
#include <optional>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "yaml_body_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

using yaml_io::MapView;
using yaml_io::YamlContext;

const std::vector<std::string> kTopKeys{"map", "defaults", "agents", "planner"};
const std::vector<std::string> kMapKeys{"bounds", "dimensions", "obstacles"};
const std::vector<std::string> kObstacleKeys{"type", "min", "max", "center", "radius", "vertices"};
const std::vector<std::string> kDefaultsKeys{"radius", "speed", "shape", "heading", "theta", "kinematics"};
const std::vector<std::string> kAgentKeys{"name",  "start",   "goal",  "radius",    "speed",
                                          "shape", "heading", "theta", "kinematics"};
const std::vector<std::string> kKinematicsKeys{"type", "turning_radius", "reverse"};

// Where each field was written, so that a problem found on the built Scenario
// ("agents[2].start") points at its text. A field without an entry falls back
// to its nearest recorded parent ("agents[2]", then "agents").
class MarkTable {
 public:
  void add(const std::string& field, const SourceMark& mark) { marks_[field] = mark; }
  SourceMark lookup(std::string field) const {
    while (!field.empty()) {
      const auto it = marks_.find(field);
      if (it != marks_.end()) return it->second;
      const std::size_t cut = field.find_last_of(".[");
      field = cut == std::string::npos ? std::string() : field.substr(0, cut);
    }
    return root_;
  }
  void set_root(const SourceMark& mark) { root_ = mark; }

 private:
  std::map<std::string, SourceMark> marks_;
  SourceMark root_;
};

struct Defaults {
  yaml_io::BodySpec body;
  std::optional<double> speed;
  std::optional<Kinematics> kinematics;
};

// `true` or `false`, written plainly.
bool read_flag(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  if (node.IsScalar() && node.Tag() != "!" && (node.Scalar() == "true" || node.Scalar() == "false"))
    return node.Scalar() == "true";
  ctx.fail(node, field, "expected true or false, got " + yaml_io::describe(node));
}

// {type: holonomic} or {type: car, turning_radius: R, reverse: true|false}
// (reverse false when absent); only the keys of the type may appear.
Kinematics read_kinematics(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  const MapView view(ctx, node, field, &kKinematicsKeys);
  const YAML::Node& type_node = view.require("type");
  const std::string type = yaml_io::read_text(ctx, type_node, view.field("type"));
  if (type == "holonomic") {
    for (const char* key : {"turning_radius", "reverse"})
      if (const YAML::Node* extra = view.find(key))
        ctx.fail(*extra, view.field(key),
                 std::string("'") + key + "' applies only to kinematics of type car");
    return {};
  }
  if (type != "car")
    ctx.fail(type_node, view.field("type"),
             "unknown kinematics type '" + type + "' (expected holonomic or car)");
  Kinematics out = Kinematics::car(yaml_io::read_positive(ctx, view.require("turning_radius"),
                                                          view.field("turning_radius"), "turning_radius"),
                                   false);
  if (const YAML::Node* reverse = view.find("reverse"))
    out.reverse = read_flag(ctx, *reverse, view.field("reverse"));
  return out;
}

// A start or goal: [x, y], or [x, y, heading in degrees] (only a car's).
struct EndSpec {
  Vec2 p;
  std::optional<double> theta;  // [rad]
};

EndSpec read_end(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) return {yaml_io::read_point(ctx, node, field), std::nullopt};
  const double x = yaml_io::read_number(ctx, node[0], yaml_io::field_index(field, 0));
  const double y = yaml_io::read_number(ctx, node[1], yaml_io::field_index(field, 1));
  const double deg = yaml_io::read_number(ctx, node[2], yaml_io::field_index(field, 2));
  return {Vec2(x, y), deg * std::numbers::pi / 180.0};
}

Rect read_bounds(const YamlContext& ctx, const MapView& map, MarkTable& marks) {
  const YAML::Node* bounds = map.find("bounds");
  const YAML::Node* dimensions = map.find("dimensions");
  if (bounds && dimensions)
    ctx.fail(*dimensions, map.field("dimensions"), "give either 'bounds' or 'dimensions', not both");
  if (!bounds && !dimensions) ctx.fail(map.node(), map.field(), "missing key 'bounds' (or 'dimensions')");
  Rect rect;
  if (bounds) {
    const std::string field = map.field("bounds");
    if (!bounds->IsSequence() || bounds->size() != 2)
      ctx.fail(*bounds, field, "expected [[x0, y0], [x1, y1]], got " + yaml_io::describe(*bounds));
    rect.min = yaml_io::read_point(ctx, (*bounds)[0], yaml_io::field_index(field, 0));
    rect.max = yaml_io::read_point(ctx, (*bounds)[1], yaml_io::field_index(field, 1));
    marks.add(field, ctx.mark(*bounds));
  } else {
    const std::string field = map.field("dimensions");
    const Vec2 size = yaml_io::read_point(ctx, *dimensions, field);
    if (!(size.x() > 0.0 && size.y() > 0.0))
      ctx.fail(*dimensions, field, "width and height must be > 0 (got " + format_point(size) + ")");
    rect.max = size;
    // Problems with the bounds are reported where the dimensions were given.
    marks.add(map.field("bounds"), ctx.mark(*dimensions));
  }
  return rect;
}

// An obstacle written as a list: a grid cell [x, y] (libMultiRobotPlanning's
// maps, which `cecbs import` converts) or corners [x0, y0, x1, y1].
[[noreturn]] void fail_listed_obstacle(const YamlContext& ctx, const YAML::Node& item,
                                       const std::string& field) {
  std::string message =
      "expected an obstacle {min: [x0, y0], max: [x1, y1]}, {type: circle, center: [x, y], radius: r} or "
      "{type: polygon, vertices: [[x, y], ...]}, got " +
      yaml_io::describe(item);
  if (item.size() == 2)
    message +=
        " (a grid cell [x, y]? a grid map such as libMultiRobotPlanning's is converted by "
        "`cecbs import FILE -o scenario.yaml`)";
  ctx.fail(item, field, message);
}

// Only the keys of the obstacle's own type may appear.
void expect_obstacle_keys(const YamlContext& ctx, const MapView& obstacle, const std::string& type,
                          const std::vector<std::string>& keys) {
  for (const MapView::Entry& e : obstacle.entries()) {
    if (e.key == "type" || std::find(keys.begin(), keys.end(), e.key) != keys.end()) continue;
    std::string takes;
    for (std::size_t i = 0; i < keys.size(); ++i) takes += (i ? " and '" : "'") + keys[i] + "'";
    ctx.fail(
        e.key_node, obstacle.field(e.key),
        "key '" + e.key + "' does not belong to an obstacle of type " + type + " (it takes " + takes + ")");
  }
}

Obstacle read_obstacle(const YamlContext& ctx, const MapView& obstacle) {
  std::string type = "box";
  if (const YAML::Node* type_node = obstacle.find("type")) {
    type = yaml_io::read_text(ctx, *type_node, obstacle.field("type"));
    if (type != "box" && type != "circle" && type != "polygon")
      ctx.fail(*type_node, obstacle.field("type"),
               "unknown obstacle type '" + type + "' (expected box, circle or polygon)");
  }
  if (type == "box") {
    expect_obstacle_keys(ctx, obstacle, type, {"min", "max"});
    return Rect{yaml_io::read_point(ctx, obstacle.require("min"), obstacle.field("min")),
                yaml_io::read_point(ctx, obstacle.require("max"), obstacle.field("max"))};
  }
  if (type == "circle") {
    expect_obstacle_keys(ctx, obstacle, type, {"center", "radius"});
    const Vec2 center = yaml_io::read_point(ctx, obstacle.require("center"), obstacle.field("center"));
    const double radius =
        yaml_io::read_positive(ctx, obstacle.require("radius"), obstacle.field("radius"), "radius");
    return Obstacle::circle(center, radius);
  }
  expect_obstacle_keys(ctx, obstacle, type, {"vertices"});
  const YAML::Node& list = obstacle.require("vertices");
  std::vector<Vec2> vertices = yaml_io::read_point_list(ctx, list, obstacle.field("vertices"),
                                                        limits::kMaxPolygonVertices, "vertices");
  try {
    return Obstacle::polygon(std::move(vertices));
  } catch (const std::invalid_argument& e) {
    ctx.fail(list, obstacle.field("vertices"), e.what());
  }
}

std::vector<Obstacle> read_obstacles(const YamlContext& ctx, const MapView& map, MarkTable& marks) {
  std::vector<Obstacle> out;
  const YAML::Node* list = map.find("obstacles");
  if (!list || list->IsNull()) return out;  // "may be empty or absent"
  const std::string field = map.field("obstacles");
  yaml_io::expect_list_of_at_most(ctx, *list, field, limits::kMaxObstacles, "obstacles");
  out.reserve(list->size());
  for (std::size_t k = 0; k < list->size(); ++k) {
    const YAML::Node item = (*list)[k];
    if (item.IsSequence()) fail_listed_obstacle(ctx, item, yaml_io::field_index(field, k));
    const MapView obstacle(ctx, item, yaml_io::field_index(field, k), &kObstacleKeys);
    out.push_back(read_obstacle(ctx, obstacle));
    marks.add(obstacle.field(), ctx.mark(item));
  }
  return out;
}

Defaults read_defaults(const YamlContext& ctx, const MapView& top) {
  Defaults out;
  const YAML::Node* node = top.find("defaults");
  if (!node) return out;
  const MapView defaults(ctx, *node, "defaults", &kDefaultsKeys, true);
  out.body = yaml_io::read_body_spec(ctx, defaults, nullptr);
  if (const YAML::Node* v = defaults.find("speed"))
    out.speed = yaml_io::read_positive(ctx, *v, defaults.field("speed"), "speed");
  if (const YAML::Node* v = defaults.find("kinematics"))
    out.kinematics = read_kinematics(ctx, *v, defaults.field("kinematics"));
  return out;
}

// speed of one agent: its own value, else the default, else an error.
double agent_speed(const YamlContext& ctx, const MapView& agent, const std::optional<double>& fallback,
                   MarkTable& marks) {
  if (const YAML::Node* node = agent.find("speed")) {
    marks.add(agent.field("speed"), ctx.mark(*node));
    return yaml_io::read_positive(ctx, *node, agent.field("speed"), "speed");
  }
  if (fallback) return *fallback;
  ctx.fail(agent.node(), agent.field(), "missing key 'speed' (and no defaults.speed is given)");
}

// A disk looks the same at every angle, so a heading given to one would be
// ignored: refuse it where it was written, or at the agent when it comes from defaults.
void refuse_disk_heading(const YamlContext& ctx, const MapView& view, const yaml_io::BodySpec& inherited) {
  static const std::string kWhy = " (a disk looks the same at every angle; only box and polygon bodies turn)";
  for (const char* key : {"heading", "theta"})
    if (const YAML::Node* node = view.find(key))
      ctx.fail(*node, view.field(key), "a disk agent takes no " + std::string(key) + kWhy);
  if (inherited.heading || inherited.theta)
    ctx.fail(view.node(), view.field(),
             std::string("a disk agent takes no heading, but defaults.") +
                 (inherited.heading ? "heading" : "theta") + " applies to it" + kWhy +
                 "; give the heading to the shaped agents instead");
}

// A car's heading is its direction of travel: a heading rule given to one
// would be ignored.
void refuse_car_heading(const YamlContext& ctx, const MapView& view, const yaml_io::BodySpec& inherited) {
  static const std::string kWhy =
      " (a car's heading is the tangent of its path; give its start heading as start: [x, y, degrees])";
  for (const char* key : {"heading", "theta"})
    if (const YAML::Node* node = view.find(key))
      ctx.fail(*node, view.field(key), "a car takes no " + std::string(key) + kWhy);
  if (inherited.heading || inherited.theta)
    ctx.fail(view.node(), view.field(),
             std::string("a car takes no heading, but defaults.") +
                 (inherited.heading ? "heading" : "theta") + " applies to it" + kWhy);
}

// A car starts at a given heading and may end at one; other agents take
// plain points.
void agent_ends(const YamlContext& ctx, const MapView& view, const EndSpec& start, const EndSpec& goal,
                Agent& agent) {
  if (!agent.is_car()) {
    for (const auto& [key, end] : {std::pair{"start", &start}, std::pair{"goal", &goal}})
      if (end->theta)
        ctx.fail(*view.find(key), view.field(key),
                 std::string("a heading in ") + key +
                     " ([x, y, degrees]) applies only to a car (kinematics: {type: car, turning_radius: R})");
    return;
  }
  if (!start.theta)
    ctx.fail(view.require("start"), view.field("start"),
             "a car starts at a heading: give start as [x, y, heading in degrees]");
  agent.start_theta = *start.theta;
  agent.goal_theta = goal.theta;
}

// Body, heading and theta of one agent: its own keys, else the defaults'. A
// fixed heading without theta anywhere is theta = 0 (body x along world x).
void agent_body(const YamlContext& ctx, const MapView& view, const Defaults& defaults, Agent& agent,
                MarkTable& marks) {
  const yaml_io::BodySpec own = yaml_io::read_body_spec(ctx, view, &defaults.body);
  for (const char* key : yaml_io::kBodyKeys)
    if (const YAML::Node* node = view.find(key)) marks.add(view.field(key), ctx.mark(*node));
  if (!own.body && !defaults.body.body)
    ctx.fail(view.node(), view.field(),
             "missing key 'radius' or 'shape' (and no defaults.radius or defaults.shape is given)");
  agent.body = own.body ? *own.body : *defaults.body.body;
  if (agent.is_car()) refuse_car_heading(ctx, view, defaults.body);
  if (agent.body.is_disk() && !agent.is_car()) refuse_disk_heading(ctx, view, defaults.body);
  agent.heading = own.heading.value_or(defaults.body.heading.value_or(HeadingMode::Tangent));
  if (agent.heading == HeadingMode::Fixed)
    agent.theta = own.theta.value_or(defaults.body.theta.value_or(0.0));
}

Agent read_agent(const YamlContext& ctx, const YAML::Node& node, const std::string& field,
                 const Defaults& defaults, MarkTable& marks) {
  const MapView view(ctx, node, field, &kAgentKeys);
  Agent agent;
  const YAML::Node& name = view.require("name");
  agent.name = yaml_io::read_text(ctx, name, view.field("name"));
  const YAML::Node& start = view.require("start");
  const YAML::Node& goal = view.require("goal");
  const EndSpec start_spec = read_end(ctx, start, view.field("start"));
  const EndSpec goal_spec = read_end(ctx, goal, view.field("goal"));
  agent.start = start_spec.p;
  agent.goal = goal_spec.p;
  if (const YAML::Node* kinematics = view.find("kinematics")) {
    agent.kinematics = read_kinematics(ctx, *kinematics, view.field("kinematics"));
    marks.add(view.field("kinematics"), ctx.mark(*kinematics));
  } else if (defaults.kinematics) {
    agent.kinematics = *defaults.kinematics;
  }
  agent_ends(ctx, view, start_spec, goal_spec, agent);
  agent_body(ctx, view, defaults, agent, marks);
  agent.speed = agent_speed(ctx, view, defaults.speed, marks);
  marks.add(field, ctx.mark(node));
  marks.add(view.field("name"), ctx.mark(name));
  marks.add(view.field("start"), ctx.mark(start));
  marks.add(view.field("goal"), ctx.mark(goal));
  return agent;
}

std::vector<Agent> read_agents(const YamlContext& ctx, const MapView& top, const Defaults& defaults,
                               MarkTable& marks) {
  const YAML::Node& list = top.require("agents");
  yaml_io::expect_list_of_at_most(ctx, list, "agents", limits::kMaxAgents, "agents");
  if (list.size() == 0) ctx.fail(list, "agents", "no agents (the list is empty)");
  marks.add("agents", ctx.mark(list));
  // Repeated names are found by find_scenario_problems, reported at the name.
  std::vector<Agent> agents;
  agents.reserve(list.size());
  for (std::size_t k = 0; k < list.size(); ++k)
    agents.push_back(read_agent(ctx, list[k], yaml_io::field_index("agents", k), defaults, marks));
  return agents;
}

// Kept raw for the modules that own the settings; each RawSetting's mark is
// where its key was written.
std::map<std::string, RawSetting> read_planner(const YamlContext& ctx, const MapView& top) {
  std::map<std::string, RawSetting> out;
  const YAML::Node* node = top.find("planner");
  if (!node) return out;
  const MapView planner(ctx, *node, "planner", nullptr, true);
  for (const MapView::Entry& e : planner.entries())
    out[e.key] = RawSetting{yaml_io::flow_text(e.value), ctx.mark(e.key_node)};
  return out;
}

// A solution file given where a scenario belongs (`validate SOLUTION SCENARIO`,
// `solve SOLUTION`) is named as one at its first solution key, rather than
// as a scenario with an unknown key 'status'.
void refuse_solution_file(const YamlContext& ctx, const YAML::Node& root) {
  if (!root.IsMap()) return;
  const MapView any(ctx, root, "", nullptr);
  if (any.find("map") || any.find("agents")) return;
  for (const MapView::Entry& e : any.entries())
    if (e.key == "status" || e.key == "schedule")
      ctx.fail(e.key_node, e.key,
               "this is a solution file, not a scenario (a scenario has 'map' and 'agents'); validate and "
               "render take the scenario first, then the solution");
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name) {
  const YamlContext ctx(source_name);
  const YAML::Node root = yaml_io::load_document(yaml_text, ctx);
  if (root.IsNull()) ctx.fail(root, "", "the document is empty (expected a map with 'map' and 'agents')");
  refuse_solution_file(ctx, root);
  const MapView top(ctx, root, "", &kTopKeys);
  MarkTable marks;
  marks.set_root(ctx.mark(root));

  Scenario scenario;
  scenario.source = source_name;
  const YAML::Node& map_node = top.require("map");
  const MapView map(ctx, map_node, "map", &kMapKeys);
  marks.add("map", ctx.mark(map_node));
  scenario.map.bounds = read_bounds(ctx, map, marks);
  scenario.map.obstacles = read_obstacles(ctx, map, marks);
  const Defaults defaults = read_defaults(ctx, top);
  scenario.agents = read_agents(ctx, top, defaults, marks);
  scenario.planner = read_planner(ctx, top);

  const std::vector<ScenarioProblem> problems = find_scenario_problems(scenario);
  if (!problems.empty()) {
    const ScenarioProblem& first = problems.front();
    throw InputError(marks.lookup(first.field), first.field, first.message);
  }
  return scenario;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(yaml_io::read_text_file(path), path);
}

}  // namespace cecbs
