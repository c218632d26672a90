// parse_sirrt_instance: SI-RRT*'s benchmark YAML as a scenario, checked field
// by field with yaml-cpp marks.

#include "cecbs/formats/sirrt_reader.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/core/number_text.hpp"
#include "cecbs/core/scenario_check.hpp"
#include "yaml_events_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

using yaml_io::MapView;
using yaml_io::YamlContext;

const std::vector<std::string> kTopKeys{"agentNum",  "startPoints", "goalPoints",
                                        "obstacles", "width",       "height"};
const std::vector<std::string> kObstacleKeys{"center", "radius", "width", "height"};

// The side of the workspace: a whole number > 0, 40 when absent.
double read_side(const YamlContext& ctx, const MapView& top, const char* key) {
  const YAML::Node* node = top.find(key);
  if (!node) return 40.0;
  const double v = yaml_io::read_number(ctx, *node, top.field(key));
  if (!(v > 0.0) || v != std::floor(v))
    ctx.fail(*node, top.field(key),
             std::string("expected a positive whole number (SI-RRT* reads the ") + key +
                 " as an integer), got " + format_number(v));
  return v;
}

std::vector<Vec2> read_points(const YamlContext& ctx, const MapView& top, const char* key) {
  return yaml_io::read_point_list(ctx, top.require(key), top.field(key), limits::kMaxAgents, key);
}

Obstacle read_obstacle(const YamlContext& ctx, const YAML::Node& item, const std::string& field) {
  const MapView o(ctx, item, field, &kObstacleKeys);
  const Vec2 c = yaml_io::read_point(ctx, o.require("center"), o.field("center"));
  const bool circle = o.find("radius") != nullptr;
  const bool box = o.find("width") != nullptr || o.find("height") != nullptr;
  if (circle == box)
    ctx.fail(item, field,
             circle ? "give either 'radius' (a circle) or 'width' and 'height' (a box), not both"
                    : "missing key 'radius' (a circle) or 'width' and 'height' (a box)");
  if (circle)
    return Obstacle::circle(c, yaml_io::read_positive(ctx, o.require("radius"), o.field("radius"), "radius"));
  const double w = yaml_io::read_positive(ctx, o.require("width"), o.field("width"), "width");
  const double h = yaml_io::read_positive(ctx, o.require("height"), o.field("height"), "height");
  return Rect{Vec2(c.x() - w / 2, c.y() - h / 2), Vec2(c.x() + w / 2, c.y() + h / 2)};
}

}  // namespace

bool looks_like_sirrt_instance(const std::string& yaml_text) {
  try {
    const yaml_io::EventDocument document(yaml_text, YamlContext(""));
    const yaml_io::EventNode root = document.root();
    if (!root.IsMap()) return false;
    for (const auto& [key, value] : root)
      if (key.IsScalar() && (key.Scalar() == "startPoints" || key.Scalar() == "agentNum")) return true;
  } catch (const InputError&) {
    // Not YAML that the readers take: no instance of this format.
  }
  return false;
}

Scenario parse_sirrt_instance(const std::string& yaml_text, const std::string& source_name) {
  const YamlContext ctx(source_name);
  const YAML::Node root = yaml_io::load_document(yaml_text, ctx);
  const MapView top(ctx, root, "", &kTopKeys);
  const YAML::Node& count_node = top.require("agentNum");
  const double count = yaml_io::read_number(ctx, count_node, "agentNum");
  if (!(count >= 1.0) || count != std::floor(count) || count > static_cast<double>(limits::kMaxAgents))
    ctx.fail(count_node, "agentNum",
             "expected a whole number in [1, " + std::to_string(limits::kMaxAgents) + "], got " +
                 format_number(count));
  const std::vector<Vec2> starts = read_points(ctx, top, "startPoints");
  const std::vector<Vec2> goals = read_points(ctx, top, "goalPoints");
  const std::size_t n = static_cast<std::size_t>(count);
  for (const auto& [key, points] : {std::pair{"startPoints", &starts}, std::pair{"goalPoints", &goals}})
    if (points->size() != n)
      ctx.fail(top.require(key), key,
               std::to_string(points->size()) + " points for agentNum " + std::to_string(n) +
                   " robots (SI-RRT* needs one per robot)");

  Scenario out;
  out.source = source_name;
  out.map.bounds = Rect{Vec2(0, 0), Vec2(read_side(ctx, top, "width"), read_side(ctx, top, "height"))};
  if (const YAML::Node* list = top.find("obstacles"); list && !list->IsNull()) {
    yaml_io::expect_list_of_at_most(ctx, *list, "obstacles", limits::kMaxObstacles, "obstacles");
    for (std::size_t k = 0; k < list->size(); ++k)
      out.map.obstacles.push_back(read_obstacle(ctx, (*list)[k], yaml_io::field_index("obstacles", k)));
  }
  for (std::size_t i = 0; i < n; ++i) {
    Agent a;
    a.name = default_agent_name(i);
    a.start = starts[i];
    a.goal = goals[i];
    a.body = Body::disk(kSiRrtRadius);
    a.speed = kSiRrtSpeed;
    out.agents.push_back(a);
  }
  // The first problem, named in the instance's own terms: agents[i].start is startPoints[i].
  const std::vector<ScenarioProblem> problems = find_scenario_problems(out);
  if (!problems.empty()) {
    const ScenarioProblem& p = problems.front();
    if (p.agent < 0) throw InputError(ctx.mark(root), p.field, p.message);
    const char* key = p.field.find(".goal") != std::string::npos ? "goalPoints" : "startPoints";
    const std::size_t i = static_cast<std::size_t>(p.agent);
    throw InputError(ctx.mark(top.require(key)[i]), yaml_io::field_index(key, i), p.message);
  }
  return out;
}

}  // namespace cecbs
