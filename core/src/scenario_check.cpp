// find_scenario_problems / check_scenario: the geometric and semantic checks
// every scenario passes, built in code or loaded.

#include "cecbs/core/scenario_check.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "box_sweep_internal.hpp"
#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/number_text.hpp"

namespace cecbs {

namespace {

std::string agent_field(std::size_t i, const char* leaf = nullptr) {
  std::string out = "agents[" + std::to_string(i) + "]";
  return leaf ? out + "." + leaf : out;
}

std::string body_text(const Agent& a) {
  if (a.body.is_disk()) return "body (r=" + format_number(a.radius()) + ")";
  return "body (" + a.body.describe() + ")";
}

// The region an agent's body may occupy at its start or goal: the outline at
// the fixed heading or at a car's given heading there, or, when the planner
// picks the heading (disks, tangent headings, a car's goal without a heading),
// the bounding disk, so that every heading is free there.
struct Footprint {
  Vec2 centre;
  double r = 0.0;             // the disk's radius, when `outline` is empty
  std::vector<Vec2> outline;  // the body at its fixed heading
};

// A car's heading at its start or goal (`end`), when it is given.
std::optional<double> car_heading(const Agent& a, Vec2 Agent::*end) {
  if (!a.is_car()) return std::nullopt;
  if (end == &Agent::start) return a.start_theta;
  return a.goal_theta;
}

Footprint footprint(const Agent& a, Vec2 Agent::*end) {
  const Vec2& p = a.*end;
  if (a.body.is_disk()) return {p, a.radius(), {}};
  if (a.is_car()) {
    const std::optional<double> theta = car_heading(a, end);
    if (theta && std::isfinite(*theta)) return {p, 0.0, a.body.outline(p, *theta)};
    return {p, a.radius(), {}};
  }
  if (a.heading == HeadingMode::Fixed) return {p, 0.0, a.body.outline(p, a.theta)};
  return {p, a.radius(), {}};
}

// Whether the footprint leaves the bounds (touching a side from inside is in).
bool leaves(const Footprint& f, const Rect& b) {
  if (f.outline.empty())
    return f.centre.x() - b.min.x() < f.r || b.max.x() - f.centre.x() < f.r ||
           f.centre.y() - b.min.y() < f.r || b.max.y() - f.centre.y() < f.r;
  for (const Vec2& v : f.outline)
    if (v.x() < b.min.x() || v.x() > b.max.x() || v.y() < b.min.y() || v.y() > b.max.y()) return true;
  return false;
}

// Obstacles are closed and touching counts.
bool touches(const Footprint& f, const Obstacle& o) {
  if (f.outline.empty()) return o.distance(f.centre) <= f.r;
  switch (o.kind()) {
    case Obstacle::Kind::Box:
      return convex_distance(f.outline, rect_polygon(o.box())) == 0.0;
    case Obstacle::Kind::Circle:
      return convex_point_distance(f.outline, o.center()) <= o.radius();
    case Obstacle::Kind::Polygon:
      return convex_distance(f.outline, o.vertices()) == 0.0;
  }
  return true;
}

// The least distance between two footprints (0 when they touch or overlap);
// negative when both are disks and overlap (centre distance - r_i - r_j).
double gap(const Footprint& f, const Footprint& g) {
  if (f.outline.empty() && g.outline.empty()) return (f.centre - g.centre).norm() - f.r - g.r;
  if (f.outline.empty()) return std::max(0.0, convex_point_distance(g.outline, f.centre) - f.r);
  if (g.outline.empty()) return std::max(0.0, convex_point_distance(f.outline, g.centre) - g.r);
  return convex_distance(f.outline, g.outline);
}

bool bounds_usable(const Rect& b) {
  return b.min.allFinite() && b.max.allFinite() && b.min.x() < b.max.x() && b.min.y() < b.max.y();
}

void check_map(const Map& map, std::vector<ScenarioProblem>& out) {
  const Rect& b = map.bounds;
  if (!b.min.allFinite() || !b.max.allFinite())
    out.push_back({"map.bounds", "bounds must be finite (got " + format_rect(b) + ")"});
  else if (!(b.min.x() < b.max.x() && b.min.y() < b.max.y()))
    out.push_back({"map.bounds", "bounds need min < max in x and y (got " + format_rect(b) + ")"});
  for (std::size_t k = 0; k < map.obstacles.size(); ++k) {
    const std::string field = "map.obstacles[" + std::to_string(k) + "]";
    const int index = static_cast<int>(k);
    // Circles and polygons are checked when they are made (Obstacle).
    const Rect o = map.obstacles[k].bounding_box();
    if (!map.obstacles[k].is_box()) {
      if (bounds_usable(b) &&
          (o.max.x() < b.min.x() || o.min.x() > b.max.x() || o.max.y() < b.min.y() || o.min.y() > b.max.y()))
        out.push_back({field,
                       "obstacle " + map.obstacles[k].describe() + " lies wholly outside the bounds " +
                           format_rect(b) + " (it could never block an agent)",
                       -1, index});
      continue;
    }
    if (!o.min.allFinite() || !o.max.allFinite())
      out.push_back({field, "obstacle must be finite (got " + format_rect(o) + ")", -1, index});
    else if (o.min.x() > o.max.x() || o.min.y() > o.max.y())
      out.push_back({field,
                     "min " + format_point(o.min) + " exceeds max " + format_point(o.max) +
                         " (an obstacle needs min <= max in x and y)",
                     -1, index});
    else if (bounds_usable(b) && (o.max.x() < b.min.x() || o.min.x() > b.max.x() || o.max.y() < b.min.y() ||
                                  o.min.y() > b.max.y()))
      // Such an obstacle can never block anything: most likely a typo or a map in other units.
      out.push_back({field,
                     "obstacle " + format_rect(o) + " lies wholly outside the bounds " + format_rect(b) +
                         " (it could never block an agent)",
                     -1, index});
  }
}

// The box around a footprint, for the sweep that finds what it may touch. It
// is grown by a few parts in 1e9 of its size and place, so that rounding in
// its corners never drops a contact the exact tests below would find.
Rect footprint_box(const Footprint& f) {
  Rect box{f.centre - Vec2(f.r, f.r), f.centre + Vec2(f.r, f.r)};
  if (!f.outline.empty()) box = {f.outline.front(), f.outline.front()};
  for (const Vec2& v : f.outline) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  const double pad = 1e-9 * (1.0 + box.min.cwiseAbs().maxCoeff() + box.max.cwiseAbs().maxCoeff());
  return {box.min - Vec2(pad, pad), box.max + Vec2(pad, pad)};
}

std::vector<Rect> end_boxes(const Scenario& s, Vec2 Agent::*end) {
  std::vector<Rect> out;
  out.reserve(s.agents.size());
  for (const Agent& a : s.agents) out.push_back(footprint_box(footprint(a, end)));
  return out;
}

// For each agent, the obstacles (ascending) whose boxes meet the box of its `end` footprint.
std::vector<std::vector<std::size_t>> obstacles_near(const Scenario& s, Vec2 Agent::*end) {
  std::vector<std::vector<std::size_t>> out(s.agents.size());
  for (const auto& [agent, obstacle] :
       detail::meeting_boxes(end_boxes(s, end), bounding_boxes(s.map.obstacles), false))
    out[agent].push_back(obstacle);
  return out;
}

// One end (start or goal) of agent i against the bounds and the obstacles
// `near` it (the only ones it can touch).
void check_endpoint(const Scenario& s, std::size_t i, Vec2 Agent::*end, const char* leaf,
                    const std::vector<std::size_t>& near, std::vector<ScenarioProblem>& out) {
  const Agent& a = s.agents[i];
  const Vec2& p = a.*end;
  const int agent = static_cast<int>(i);
  const std::string field = agent_field(i, leaf);
  if (!p.allFinite()) {
    out.push_back({field, std::string(leaf) + " must be finite (got " + format_point(p) + ")", agent});
    return;
  }
  const Rect& b = s.map.bounds;
  if (const std::optional<double> theta = car_heading(a, end); theta && !std::isfinite(*theta)) {
    out.push_back({field, std::string(leaf) + " heading must be finite", agent});
    return;
  }
  const Footprint f = footprint(a, end);
  // The body must stay inside: a disk centre closer than r to a side is out
  // (exactly r, touching the boundary from inside, is allowed).
  if (bounds_usable(b) && leaves(f, b))
    out.push_back(
        {field, body_text(a) + " at " + format_point(p) + " leaves the bounds " + format_rect(b), agent});
  for (const std::size_t k : near) {
    const Obstacle& o = s.map.obstacles[k];
    // Obstacles are closed: a body at distance exactly r touches it, which counts.
    if (touches(f, o))
      out.push_back({field,
                     body_text(a) + " at " + format_point(p) + " touches or overlaps map.obstacles[" +
                         std::to_string(k) + "] " + o.describe(),
                     agent, static_cast<int>(k)});
  }
}

void check_agent(const Scenario& s, std::size_t i, const std::vector<std::size_t>& near_start,
                 const std::vector<std::size_t>& near_goal, std::vector<ScenarioProblem>& out) {
  const Agent& a = s.agents[i];
  const int agent = static_cast<int>(i);
  if (const auto problem = agent_name_problem(a.name))
    out.push_back({agent_field(i, "name"), *problem, agent});
  if (!(a.speed > 0.0) || !std::isfinite(a.speed))
    out.push_back({agent_field(i, "speed"),
                   "speed must be finite and > 0 (got " + format_number(a.speed) + ")", agent});
  if (a.is_car() && (!(a.kinematics.turning_radius > 0.0) || !std::isfinite(a.kinematics.turning_radius)))
    out.push_back(
        {agent_field(i, "kinematics.turning_radius"),
         "turning_radius must be finite and > 0 (got " + format_number(a.kinematics.turning_radius) + ")",
         agent});
  check_endpoint(s, i, &Agent::start, "start", near_start, out);
  check_endpoint(s, i, &Agent::goal, "goal", near_goal, out);
}

// Two disk starts (or goals) overlap when their centres are closer than
// r_i + r_j (touching is allowed); a footprint with an outline may not touch.
// Only pairs whose boxes meet can, and the sweep lists them by j, then i.
void check_pairs(const Scenario& s, Vec2 Agent::*end, const char* leaf, std::vector<ScenarioProblem>& out) {
  for (const auto& [i, j] : detail::meeting_boxes(end_boxes(s, end), {}, true)) {
    const Agent& ai = s.agents[i];
    const Agent& aj = s.agents[j];
    const Footprint fi = footprint(ai, end);
    const Footprint fj = footprint(aj, end);
    const bool disks = fi.outline.empty() && fj.outline.empty();
    const double g = gap(fi, fj);
    if (disks ? g >= 0.0 : g > 0.0) continue;
    const std::string what = disks ? ": distance " + format_number((ai.*end - aj.*end).norm()) +
                                         " < r_i + r_j = " + format_number(ai.radius() + aj.radius())
                                   : ": the bodies touch or overlap";
    out.push_back({agent_field(j, leaf),
                   body_text(aj) + " at " + format_point(aj.*end) + " overlaps the " + leaf + " of " +
                       agent_field(i) + " '" + ai.name + "' at " + format_point(ai.*end) + what,
                   static_cast<int>(j)});
  }
}

void check_names(const Scenario& s, std::vector<ScenarioProblem>& out) {
  std::unordered_map<std::string, std::size_t> first_use;
  for (std::size_t j = 0; j < s.agents.size(); ++j) {
    const std::string& name = s.agents[j].name;
    if (name.empty()) continue;  // reported by check_agent
    const auto [it, fresh] = first_use.emplace(name, j);
    if (!fresh)
      out.push_back({agent_field(j, "name"),
                     "duplicate agent name '" + name + "' (also " + agent_field(it->second) + ")",
                     static_cast<int>(j)});
  }
}

}  // namespace

std::vector<ScenarioProblem> find_scenario_problems(const Scenario& scenario) {
  std::vector<ScenarioProblem> out;
  check_map(scenario.map, out);
  if (scenario.agents.empty()) out.push_back({"agents", "no agents (the list is empty)"});
  const std::vector<std::vector<std::size_t>> near_start = obstacles_near(scenario, &Agent::start);
  const std::vector<std::vector<std::size_t>> near_goal = obstacles_near(scenario, &Agent::goal);
  for (std::size_t i = 0; i < scenario.agents.size(); ++i)
    check_agent(scenario, i, near_start[i], near_goal[i], out);
  check_pairs(scenario, &Agent::start, "start", out);
  check_pairs(scenario, &Agent::goal, "goal", out);
  check_names(scenario, out);
  return out;
}

void check_scenario(const Scenario& scenario) {
  const std::vector<ScenarioProblem> problems = find_scenario_problems(scenario);
  if (problems.empty()) return;
  std::ostringstream msg;
  msg << "check_scenario: " << problems.size() << (problems.size() == 1 ? " problem" : " problems");
  for (const ScenarioProblem& p : problems) msg << "; " << p.field << ": " << p.message;
  throw std::invalid_argument(msg.str());
}

}  // namespace cecbs
