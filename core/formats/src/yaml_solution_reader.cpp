// parse_solution / read_solution: the solution format of README.md
// ("Solution format"). Read through libyaml's events into an EventDocument
// (yaml_events_internal.hpp), not yaml-cpp's nodes, which took seconds for a
// plan of a few hundred thousand points. The writer is solution_io.cpp.

#include <limits>
#include <optional>
#include <unordered_map>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/kinematics.hpp"
#include "cecbs/core/number_text.hpp"
#include "cecbs/core/suggest.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "solution_format_internal.hpp"
#include "yaml_events_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace {

using Node = yaml_io::EventNode;
using MapView = yaml_io::BasicMapView<Node>;
using yaml_io::YamlContext;

const std::vector<std::string> kTopKeys{"status",   "message", "statistics", "settings",
                                        "schedule", "splines", "raw_paths"};
const std::vector<std::string> kPointKeys{"x", "y", "t", "theta", "curvature", "gear"};
const std::vector<std::string> kSplineKeys{"degree", "knots", "control_points"};

Status read_status(const YamlContext& ctx, const MapView& top) {
  const Node& node = top.require("status");
  const std::string text = yaml_io::read_text(ctx, node, "status");
  if (const auto status = status_from_string(text)) return *status;
  std::vector<std::string> names;
  for (const Status s :
       {Status::Solved, Status::Timeout, Status::NodeLimit, Status::Infeasible, Status::Cancelled,
        Status::InvalidInput, Status::Error, Status::SolvedOnGrid, Status::Failed})
    names.emplace_back(to_string(s));
  std::string message = "unknown status '" + text + "'";
  if (const auto near = suggest_nearest(text, names)) {
    message += " (did you mean '" + *near + "'?)";
  } else {
    message += " (expected one of: ";
    for (std::size_t k = 0; k < names.size(); ++k) message += (k ? ", " : "") + names[k];
    message += ")";
  }
  ctx.fail(node, "status", message);
}

// A statistic or setting needs a name: the writer refuses an empty one, so a
// plan read with it could not be written back.
void require_name(const YamlContext& ctx, const MapView::Entry& e, const std::string& section) {
  if (e.key.empty())
    ctx.fail(e.key_node, section, "a key is empty: every entry of " + section + " needs a name");
}

void read_statistics(const YamlContext& ctx, const MapView& top, Solution& out) {
  const Node* node = top.find("statistics");
  if (!node) return;
  const MapView stats(ctx, *node, "statistics", nullptr, true);
  for (const MapView::Entry& e : stats.entries()) {
    require_name(ctx, e, "statistics");
    const std::string field = stats.field(e.key);
    if (e.key == "seed")
      out.seed = yaml_io::read_unsigned(ctx, e.value, field);
    else if (e.key == "sum_of_costs")
      out.sum_of_costs = yaml_io::read_any_number(ctx, e.value, field);
    else if (e.key == "makespan")
      out.makespan = yaml_io::read_any_number(ctx, e.value, field);
    else if (e.key == "flowtime")
      out.flowtime = yaml_io::read_any_number(ctx, e.value, field);
    else if (e.key == "sum_of_lengths")
      out.sum_of_lengths = yaml_io::read_any_number(ctx, e.value, field);
    else if (e.key == "total_wait")
      out.total_wait = yaml_io::read_any_number(ctx, e.value, field);
    else if (e.key == "total_slowdown")
      out.total_slowdown = yaml_io::read_any_number(ctx, e.value, field);
    else if (e.key == "runtime_s")
      out.runtime_s = yaml_io::read_any_number(ctx, e.value, field);
    else if (e.key == "cost_curve")
      for (const Vec2& p :
           yaml_io::read_point_list(ctx, e.value, field, limits::kMaxPathPoints, "curve points"))
        out.cost_curve.push_back({p.x(), p.y()});
    else
      out.counters.emplace_back(e.key, yaml_io::read_any_number(ctx, e.value, field));
  }
}

void read_settings(const YamlContext& ctx, const MapView& top, Solution& out) {
  const Node* node = top.find("settings");
  if (!node) return;
  const MapView settings(ctx, *node, "settings", nullptr, true);
  for (const MapView::Entry& e : settings.entries()) {
    require_name(ctx, e, "settings");
    out.settings.emplace_back(e.key, yaml_io::flow_text(e.value));
  }
}

// A car's piece as its point states it (curvature and gear).
struct StatedPiece {
  ArcPiece piece;
  Node curvature;
  Node gear;
};

StatedPiece read_piece(const YamlContext& ctx, const MapView& point) {
  const Node& curvature = point.require("curvature");
  const Node& gear = point.require("gear");
  StatedPiece out{{}, curvature, gear};
  out.piece.curvature = yaml_io::read_number(ctx, curvature, point.field("curvature"));
  const std::string name = yaml_io::read_text(ctx, gear, point.field("gear"));
  for (const Gear g : {Gear::Forward, Gear::Reverse, Gear::Stop})
    if (name == to_string(g)) {
      out.piece.gear = g;
      return out;
    }
  ctx.fail(gear, point.field("gear"), "unknown gear '" + name + "' (expected forward, reverse or stop)");
}

// The piece a car's point states must be the one its points make: a replayed
// curve and the checked schedule are the same path.
void check_piece(const YamlContext& ctx, const StatedPiece& stated, const TimedPoint& a, const TimedPoint& b,
                 const std::string& field) {
  const ArcPiece made = arc_piece({a.p, a.theta}, {b.p, b.theta});
  if (stated.piece.gear != made.gear)
    ctx.fail(stated.gear, field + ".gear",
             std::string("gear ") + to_string(stated.piece.gear) +
                 " does not match the points: from here to the next "
                 "point the car is " +
                 (made.gear == Gear::Stop ? "standing" : "driving ") +
                 (made.gear == Gear::Stop ? "" : to_string(made.gear)));
  const double length = arc_length(a.p, b.p, b.theta - a.theta);
  const double slack = 1e-6 * std::abs(made.curvature) + (length > 0.0 ? 1e-12 / length : 0.0);
  if (!(std::abs(stated.piece.curvature - made.curvature) <= slack))
    ctx.fail(stated.curvature, field + ".curvature",
             "curvature " + format_number(stated.piece.curvature) +
                 " does not match the points: the arc from here to the next point has curvature " +
                 format_number(made.curvature));
}

// One agent's points; theta on all of them or on none (the first point decides).
// A car's schedule (curvature and gear on point 0) states both on every point
// but the last, for the piece that starts there.
void read_schedule_entry(const YamlContext& ctx, const Node& list, const std::string& field,
                         AgentPlan& plan) {
  yaml_io::expect_list_of_at_most(ctx, list, field, limits::kMaxPathPoints, "points");
  std::vector<TimedPoint> points;
  points.reserve(list.size());
  bool arcs = false;
  std::optional<StatedPiece> pending;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const MapView point(ctx, list[k], yaml_io::field_index(field, k), &kPointKeys);
    TimedPoint q;
    q.p.x() = yaml_io::read_number(ctx, point.require("x"), point.field("x"));
    q.p.y() = yaml_io::read_number(ctx, point.require("y"), point.field("y"));
    q.t = yaml_io::read_number(ctx, point.require("t"), point.field("t"));
    const Node* theta = point.find("theta");
    if (k == 0) plan.has_heading = theta != nullptr;
    if (theta) {
      if (!plan.has_heading)
        ctx.fail(*theta, point.field("theta"), "theta given here but not on point 0 (all points or none)");
      q.theta = yaml_io::read_number(ctx, *theta, point.field("theta"));
    } else if (plan.has_heading) {
      ctx.fail(list[k], point.field(), "missing key 'theta' (point 0 has one: all points or none)");
    }
    const Node* stated = point.find("curvature") ? point.find("curvature") : point.find("gear");
    if (k == 0) arcs = stated != nullptr;
    if (arcs && !plan.has_heading)
      ctx.fail(*stated, point.field(), "a car's schedule (curvature and gear) needs theta on every point");
    if (stated && !arcs)
      ctx.fail(*stated, point.field(),
               "curvature or gear given here but not on point 0 (a car's schedule states "
               "them on every point but the last)");
    if (pending) check_piece(ctx, *pending, points.back(), q, yaml_io::field_index(field, k - 1));
    pending.reset();
    const bool last = k + 1 == list.size();
    if (arcs && last && stated)
      ctx.fail(*stated, point.field(), "the last point starts no piece: it takes no curvature or gear");
    if (arcs && !last) pending = read_piece(ctx, point);
    points.push_back(q);
  }
  plan.trajectory =
      Trajectory(std::move(points), arcs ? Trajectory::Segments::Arcs : Trajectory::Segments::Straight);
}

void read_schedule(const YamlContext& ctx, const MapView& top, Solution& out) {
  const Node* node = top.find("schedule");
  if (!node) return;
  if (node->size() > limits::kMaxAgents)
    ctx.fail(*node, "schedule",
             "plans of " + std::to_string(node->size()) + " agents, more than the limit of " +
                 std::to_string(limits::kMaxAgents));
  const MapView schedule(ctx, *node, "schedule", nullptr, true, "agent name");
  for (const MapView::Entry& e : schedule.entries()) {
    if (const auto problem = agent_name_problem(e.key)) ctx.fail(e.key_node, "schedule", *problem);
    AgentPlan plan;
    plan.name = e.key;
    read_schedule_entry(ctx, e.value, schedule.field(e.key), plan);
    out.agents.push_back(std::move(plan));
  }
}

// The plan named by a key of `splines` or `raw_paths`, which must be in `schedule`.
AgentPlan& plan_of(const YamlContext& ctx, const MapView& section, const MapView::Entry& e,
                   const std::unordered_map<std::string, std::size_t>& index, Solution& out) {
  const auto it = index.find(e.key);
  if (it == index.end())
    ctx.fail(e.key_node, section.field(e.key), "agent '" + e.key + "' is not in schedule");
  return out.agents[it->second];
}

SplineData read_spline(const YamlContext& ctx, const Node& node, const std::string& field) {
  const MapView view(ctx, node, field, &kSplineKeys);
  SplineData spline;
  const Node& degree = view.require("degree");
  const std::uint64_t p = yaml_io::read_unsigned(ctx, degree, view.field("degree"));
  if (p < 1 || p > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    ctx.fail(degree, view.field("degree"), "degree must be >= 1 (got " + yaml_io::describe(degree) + ")");
  spline.degree = static_cast<int>(p);
  spline.knots = yaml_io::read_number_list(ctx, view.require("knots"), view.field("knots"),
                                           limits::kMaxPathPoints, "knots");
  spline.control_points =
      yaml_io::read_point_list(ctx, view.require("control_points"), view.field("control_points"),
                               limits::kMaxPathPoints, "control points");
  if (const auto problem = solution_format::spline_problem(spline)) ctx.fail(node, field, *problem);
  return spline;
}

void read_splines_and_paths(const YamlContext& ctx, const MapView& top, Solution& out) {
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < out.agents.size(); ++k) index.emplace(out.agents[k].name, k);
  if (const Node* node = top.find("splines")) {
    const MapView splines(ctx, *node, "splines", nullptr, true, "agent name");
    for (const MapView::Entry& e : splines.entries())
      plan_of(ctx, splines, e, index, out).spline = read_spline(ctx, e.value, splines.field(e.key));
  }
  if (const Node* node = top.find("raw_paths")) {
    const MapView paths(ctx, *node, "raw_paths", nullptr, true, "agent name");
    for (const MapView::Entry& e : paths.entries())
      plan_of(ctx, paths, e, index, out).raw_path =
          yaml_io::read_point_list(ctx, e.value, paths.field(e.key), limits::kMaxPathPoints, "points");
  }
}

// A scenario given where a solution belongs (`validate SCENARIO SCENARIO`) is
// named as one at its first scenario key, rather than as a solution with an
// unknown key 'map'.
void refuse_scenario_file(const YamlContext& ctx, const Node& root) {
  if (!root.IsMap()) return;
  const MapView any(ctx, root, "", nullptr);
  if (any.find("status") || any.find("schedule")) return;
  for (const MapView::Entry& e : any.entries())
    if (e.key == "map" || e.key == "agents")
      ctx.fail(
          e.key_node, e.key,
          "this is a scenario file, not a solution (a solution has 'status' or 'schedule'); validate and "
          "render take the scenario first, then the solution");
}

}  // namespace

Solution parse_solution(const std::string& yaml_text, const std::string& source_name) {
  const YamlContext ctx(source_name);
  const yaml_io::EventDocument document(yaml_text, ctx);
  const Node root = document.root();
  if (root.IsNull()) ctx.fail(root, "", "the document is empty (expected a map with 'status' or 'schedule')");
  refuse_scenario_file(ctx, root);
  const MapView top(ctx, root, "", &kTopKeys);
  Solution out;
  // A file with a schedule and no status (a plan from another planner) claims a solution.
  out.status = top.find("status") || !top.find("schedule") ? read_status(ctx, top) : Status::Solved;
  if (const Node* message = top.find("message")) {
    if (!message->IsScalar())
      ctx.fail(*message, "message", "expected text, got " + yaml_io::describe(*message));
    out.message = message->Scalar();
  }
  read_statistics(ctx, top, out);
  read_settings(ctx, top, out);
  read_schedule(ctx, top, out);
  read_splines_and_paths(ctx, top, out);
  return out;
}

Solution read_solution(const std::string& path) {
  return parse_solution(yaml_io::read_text_file(path), path);
}

}  // namespace cecbs
