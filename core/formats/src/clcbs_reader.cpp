// parse_clcbs_instance: CL-CBS's benchmark YAML as a car scenario, checked
// field by field with yaml-cpp marks.

#include "cecbs/formats/clcbs_reader.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/core/scenario_check.hpp"
#include "map_agents_layout_internal.hpp"
#include "yaml_events_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

using yaml_io::MapView;
using yaml_io::YamlContext;

// CL-CBS writes its right angles to two decimals (1.57, 3.14, -1.57): a yaw
// within kYawSnap of a multiple of pi / 2 is read as that multiple, so that a
// car parked square to a wall is square to it.
constexpr double kYawSnap = 0.005;

double snapped(double yaw) {
  const double quarter = 0.5 * std::numbers::pi;
  const double k = std::round(yaw / quarter);
  return std::abs(yaw - k * quarter) <= kYawSnap ? k * quarter : yaw;
}

// [x, y, yaw] with CL-CBS's clockwise yaw, as a pose (heading -yaw).
Pose read_pose(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3)
    ctx.fail(node, field, "expected a pose [x, y, yaw] of three numbers, got " + yaml_io::describe(node));
  const double x = yaml_io::read_number(ctx, node[0], yaml_io::field_index(field, 0));
  const double y = yaml_io::read_number(ctx, node[1], yaml_io::field_index(field, 1));
  const double yaw = yaml_io::read_number(ctx, node[2], yaml_io::field_index(field, 2));
  return {Vec2(x, y), 0.0 - snapped(yaw)};  // 0 - 0 is +0: a heading of 0, not -0
}

Body clcbs_car() {
  const double w = 0.5 * kClCbsCarWidth;
  return Body::polygon(
      {Vec2(kClCbsFront, -w), Vec2(kClCbsFront, w), Vec2(-kClCbsBack, w), Vec2(-kClCbsBack, -w)});
}

}  // namespace

bool looks_like_clcbs_instance(const std::string& yaml_text) {
  try {
    const yaml_io::EventDocument document(yaml_text, YamlContext(""));
    const yaml_io::EventNode root = document.root();
    if (!root.IsMap()) return false;
    for (const auto& [key, value] : root) {
      if (!key.IsScalar() || key.Scalar() != "agents" || !value.IsSequence() || value.size() == 0) continue;
      const yaml_io::EventNode first = value[0];
      if (!first.IsMap()) return false;
      for (const auto& [k, v] : first)
        if (k.IsScalar() && k.Scalar() == "start") return v.IsSequence() && v.size() == 3;
    }
  } catch (const InputError&) {
    // Not YAML that the readers take: no instance of this format.
  }
  return false;
}

Scenario parse_clcbs_instance(const std::string& yaml_text, const std::string& source_name) {
  const YamlContext ctx(source_name);
  const YAML::Node root = yaml_io::load_document(yaml_text, ctx);
  const MapView top(ctx, root, "", &detail::kLayoutTopKeys);
  const MapView map(ctx, top.require("map"), "map", &detail::kLayoutMapKeys);
  const YAML::Node& dims = map.require("dimensions");
  const Vec2 size = yaml_io::read_point(ctx, dims, "map.dimensions");
  if (!(size.x() > 0.0) || !(size.y() > 0.0)) ctx.fail(dims, "map.dimensions", "expected two sizes > 0");
  Scenario out;
  out.source = source_name;
  out.map.bounds = Rect{Vec2(0, 0), size};
  if (const YAML::Node* list = map.find("obstacles"); list && !list->IsNull())
    for (const Vec2& c :
         yaml_io::read_point_list(ctx, *list, "map.obstacles", limits::kMaxObstacles, "obstacles"))
      // Its obstacle-free maps list one point off the map, (-1, -1): a circle
      // wholly outside the workspace can block nothing and is left out.
      if (c.x() + kClCbsObstacleRadius > 0.0 && c.y() + kClCbsObstacleRadius > 0.0 &&
          c.x() - kClCbsObstacleRadius < size.x() && c.y() - kClCbsObstacleRadius < size.y())
        out.map.obstacles.push_back(Obstacle::circle(c, kClCbsObstacleRadius));
  const YAML::Node& agents = top.require("agents");
  yaml_io::expect_list_of_at_most(ctx, agents, "agents", limits::kMaxAgents, "agents");
  if (agents.size() == 0) ctx.fail(agents, "agents", "no agents (the list is empty)");
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::string field = yaml_io::field_index("agents", i);
    const MapView view(ctx, agents[i], field, &detail::kLayoutAgentKeys);
    Agent a;
    a.name = view.find("name") ? yaml_io::read_text(ctx, *view.find("name"), view.field("name"))
                               : default_agent_name(i);
    const Pose start = read_pose(ctx, view.require("start"), view.field("start"));
    const Pose goal = read_pose(ctx, view.require("goal"), view.field("goal"));
    a.start = start.p;
    a.goal = goal.p;
    a.start_theta = start.theta;
    a.goal_theta = goal.theta;
    a.body = clcbs_car();
    a.speed = 1.0;
    a.kinematics = Kinematics::car(kClCbsTurningRadius, true);
    out.agents.push_back(a);
  }
  const std::vector<ScenarioProblem> problems = find_scenario_problems(out);
  if (!problems.empty()) {
    const ScenarioProblem& p = problems.front();
    if (p.agent < 0) throw InputError(ctx.mark(root), p.field, p.message);
    const char* key = p.field.find(".goal") != std::string::npos ? "goal" : "start";
    const std::size_t i = static_cast<std::size_t>(p.agent);
    const MapView view(ctx, agents[i], yaml_io::field_index("agents", i), &detail::kLayoutAgentKeys);
    throw InputError(ctx.mark(view.require(key)), view.field(key), p.message);
  }
  return out;
}

}  // namespace cecbs
