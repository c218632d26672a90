#include "cecbs/tools/svg_render.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/atomic_write.hpp"
#include "svg_parts.hpp"

namespace cecbs::tools {

namespace {

// Picture layout [px]: a title band above the map (a line for the title and
// one for the status, each optional), the legend band below it, and side
// margins; the picture is at least kMinWidth wide so the legend fits.
constexpr double kMargin = 20.0;
constexpr double kTitleLine = 22.0;
constexpr double kMinWidth = 600.0;
constexpr double kPathSample = 6.0;  // path points labels avoid, this far apart [px]

bool has_title(const RenderOptions& opt) {
  return !opt.title || !opt.title->empty();
}

double title_band(const RenderOptions& opt) {
  const int lines = (has_title(opt) ? 1 : 0) + (opt.show_status ? 1 : 0);
  return lines == 0 ? 10.0 : 10.0 + kTitleLine * lines;
}

std::string attr_xy(const char* xname, const char* yname, const Vec2& p) {
  return std::string(" ") + xname + "=\"" + svg_px(p.x()) + "\" " + yname + "=\"" + svg_px(p.y()) + "\"";
}

// Text with a white halo so it stays legible over paths and obstacles.
const std::string kHalo = "paint-order=\"stroke\" stroke=\"#ffffff\" stroke-width=\"3\"";

std::string polyline(const char* cls, const std::vector<Vec2>& pts_px, const std::string& style) {
  std::string out = "<polyline class=\"" + std::string(cls) + "\" points=\"";
  for (std::size_t k = 0; k < pts_px.size(); ++k) {
    if (k > 0) out += ' ';
    out += svg_px(pts_px[k].x()) + "," + svg_px(pts_px[k].y());
  }
  return out + "\" fill=\"none\" " + style + "/>\n";
}

// Colour slot of a plan: its scenario agent's index, or past the scenario's agents.
std::size_t colour_slot(const Scenario& sc, const Solution& sol, std::size_t plan) {
  const int k = sc.find_agent(sol.agents[plan].name);
  return k >= 0 ? static_cast<std::size_t>(k) : sc.agents.size() + plan;
}

// The plan of scenario agent `agent`, if the solution has one.
const AgentPlan* plan_of(const Solution* sol, const Agent& agent) {
  if (!sol) return nullptr;
  const int k = sol->find_agent(agent.name);
  return k >= 0 ? &sol->agents[static_cast<std::size_t>(k)] : nullptr;
}

void require_finite_plans(const Solution& sol) {
  for (const AgentPlan& plan : sol.agents) {
    for (const TimedPoint& q : plan.trajectory.points())
      if (!std::isfinite(q.p.x()) || !std::isfinite(q.p.y()) || !std::isfinite(q.t))
        throw std::invalid_argument("render: agent '" + plan.name + "': schedule has a non-finite point");
    for (const Vec2& p : plan.raw_path)
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw std::invalid_argument("render: agent '" + plan.name + "': raw path has a non-finite point");
  }
}

std::string who(const std::string& name) {
  return "data-agent=\"" + xml_escape(name) + "\"";
}

// Labels rather go beside obstacles than on them (up to this many; past it
// obstacles are specks that a label's halo reads over anyway).
constexpr std::size_t kAvoidedObstacles = 20000;

void draw_map(std::string& out, const Scenario& sc, const PixelFrame& f, LabelPlacer& placer) {
  const Rect& b = sc.map.bounds;
  const Vec2 top_left = f.to_px({b.min.x(), b.max.y()});
  out += "<rect class=\"bounds\"" + attr_xy("x", "y", top_left) + " width=\"" + svg_px(b.width() * f.scale) +
         "\" height=\"" + svg_px(b.height() * f.scale) +
         "\" fill=\"#fbfbf8\" stroke=\"#222222\" stroke-width=\"1.5\"/>\n";
  out += "<g class=\"obstacles\">\n";
  for (const Obstacle& obstacle : sc.map.obstacles) {
    out += svg_obstacle("obstacle", obstacle, f, " fill=\"#6e6e6e\" stroke=\"#3a3a3a\"");
    const Rect r = obstacle.bounding_box();
    const Vec2 tl = f.to_px({r.min.x(), r.max.y()});
    if (sc.map.obstacles.size() <= kAvoidedObstacles)
      placer.avoid(PxBox{tl.x(), tl.y(), tl.x() + r.width() * f.scale, tl.y() + r.height() * f.scale});
  }
  out += "</g>\n";
}

// Each tree in its agent's colour, faint, under everything else the plan has;
// one <path> of move/line pairs per tree keeps thousands of edges small.
bool draw_trees(std::string& out, const Scenario& sc, const PixelFrame& f, const TreeEdges& trees) {
  bool any = false;
  const std::size_t n = std::min(trees.size(), sc.agents.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (trees[k].empty()) continue;
    std::string d;
    for (const auto& [a, b] : trees[k]) {
      const Vec2 pa = f.to_px(a), pb = f.to_px(b);
      // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "M" + std::string.
      d += 'M';
      d += svg_px(pa.x()) + ' ' + svg_px(pa.y());
      d += 'L';
      d += svg_px(pb.x()) + ' ' + svg_px(pb.y());
    }
    out += "<path class=\"tree\" " + who(sc.agents[k].name) + " d=\"" + d + "\" fill=\"none\" stroke=\"" +
           agent_colour(k) + "\" stroke-width=\"0.6\" stroke-opacity=\"0.3\"/>\n";
    any = true;
  }
  return any;
}

// Points every kPathSample pixels along a polyline, for the labels to avoid.
void avoid_polyline(LabelPlacer& placer, const std::vector<Vec2>& pts) {
  for (std::size_t k = 0; k < pts.size(); ++k) {
    placer.avoid(pts[k]);
    if (k + 1 == pts.size()) break;
    const double len = (pts[k + 1] - pts[k]).norm();
    for (double s = kPathSample; s < len; s += kPathSample)
      placer.avoid(pts[k] + (s / len) * (pts[k + 1] - pts[k]));
  }
}

bool draw_paths(std::string& out, const Scenario& sc, const Solution& sol, const PixelFrame& f, bool show_raw,
                LabelPlacer& placer) {
  bool any_raw = false;
  for (std::size_t k = 0; k < sol.agents.size(); ++k) {
    const AgentPlan& plan = sol.agents[k];
    const std::size_t slot = colour_slot(sc, sol, k);
    const std::string colour = agent_colour(slot);
    const std::string dash = agent_dash(slot);
    const std::string data = " " + who(plan.name);
    if (show_raw && plan.raw_path.size() >= 2) {
      std::vector<Vec2> pts;
      for (const Vec2& p : plan.raw_path) pts.push_back(f.to_px(p));
      out += polyline("raw-path", pts,
                      "stroke=\"" + colour + "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"" + data);
      any_raw = true;
    }
    if (plan.trajectory.empty()) continue;
    std::vector<Vec2> pts;
    const Trajectory drawn = drawn_path(plan.trajectory);
    for (const TimedPoint& q : drawn.points()) pts.push_back(f.to_px(q.p));
    if (pts.size() == 1) pts.push_back(pts.front());
    avoid_polyline(placer, pts);
    out += polyline("path", pts,
                    "stroke=\"" + colour + "\" stroke-width=\"2\" stroke-linejoin=\"round\"" +
                        (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + data);
    const int idx = sc.find_agent(plan.name);
    if (idx >= 0 && sc.agents[static_cast<std::size_t>(idx)].has_heading())
      out += svg_poses(sc.agents[static_cast<std::size_t>(idx)].body, plan.trajectory, f, colour, data);
  }
  return any_raw;
}

// Each body's outline at its start (solid, faintly filled) and goal (dashed):
// where it stands, apart from the markers that say which end is which.
void draw_end_bodies(std::string& out, const Scenario& sc, const Solution* sol, const PixelFrame& f) {
  out += "<g class=\"ends\">\n";
  for (std::size_t k = 0; k < sc.agents.size(); ++k) {
    const Agent& ag = sc.agents[k];
    const AgentPlan* plan = plan_of(sol, ag);
    const std::string colour = agent_colour(k);
    out += svg_body("start-body", ag.body, ag.start, drawn_heading(ag, plan, false), f,
                    who(ag.name) + " fill=\"" + colour + "\" fill-opacity=\"0.08\" stroke=\"" + colour +
                        "\" stroke-width=\"1\"");
    out += svg_body("goal-body", ag.body, ag.goal, drawn_heading(ag, plan, true), f,
                    who(ag.name) + " fill=\"none\" stroke=\"" + colour +
                        "\" stroke-width=\"1\" stroke-dasharray=\"4 3\"");
  }
  out += "</g>\n";
}

// The start marker (a square) and the goal marker (a cross), which block labels.
void draw_markers(std::string& out, const Scenario& sc, const PixelFrame& f, LabelPlacer& placer) {
  std::string starts, goals;
  for (std::size_t k = 0; k < sc.agents.size(); ++k) {
    const Agent& ag = sc.agents[k];
    const std::string colour = agent_colour(k);
    const double r_px = ag.radius() * f.scale;
    const Vec2 s = f.to_px(ag.start), g = f.to_px(ag.goal);
    const double side = start_marker_side(r_px), half = goal_marker_half(r_px);
    starts += svg_start_marker("start-marker", s, side, colour, who(ag.name));
    goals += svg_goal_marker("goal-marker", g, half, colour, who(ag.name));
    placer.block({s.x() - side / 2.0, s.y() - side / 2.0, s.x() + side / 2.0, s.y() + side / 2.0});
    placer.block({g.x() - half, g.y() - half, g.x() + half, g.y() + half});
  }
  // Goals over starts: on a swap the cross stays visible on the other agent's square.
  out += "<g class=\"markers\">\n" + starts + goals + "</g>\n";
}

// Each agent's name at its start (bold) and its goal.
void name_labels(const Scenario& sc, const PixelFrame& f, std::vector<LabelRequest>& labels) {
  for (const bool goal : {false, true})
    for (std::size_t k = 0; k < sc.agents.size(); ++k) {
      const Agent& ag = sc.agents[k];
      const double r_px = ag.radius() * f.scale;
      const double clearance = std::max(r_px, start_marker_side(r_px) / 2.0);
      labels.push_back({f.to_px(goal ? ag.goal : ag.start), clearance, ag.name, goal ? 11.0 : 12.0, !goal,
                        agent_colour(k), goal ? "goal-label" : "label", true, who(ag.name)});
    }
}

// The heading of scenario agent `agent` at time t in its plan (0 without one).
double heading_at(const Solution& sol, const Agent& agent, double t) {
  const AgentPlan* plan = plan_of(&sol, agent);
  return plan && !plan->trajectory.empty() ? plan->trajectory.heading_at(t) : 0.0;
}

void draw_conflict(std::string& out, const Scenario& sc, const Solution& sol, const PixelFrame& f,
                   const Conflict& c, std::vector<LabelRequest>& labels) {
  const Agent& ai = sc.agents.at(static_cast<std::size_t>(c.agent_i));
  const Agent& aj = sc.agents.at(static_cast<std::size_t>(c.agent_j));
  const std::string style = std::string("fill=\"") + kRedColour + "\" fill-opacity=\"0.45\" stroke=\"" +
                            kRedColour + "\" stroke-width=\"2\"";
  out += "<g class=\"conflict\">\n";
  out += svg_body("conflict-body", ai.body, c.pos_i, heading_at(sol, ai, c.t_enter), f, style);
  out += svg_body("conflict-body", aj.body, c.pos_j, heading_at(sol, aj, c.t_enter), f, style);
  out += "</g>\n";
  const double r_px = std::max(ai.radius(), aj.radius()) * f.scale;
  labels.insert(labels.begin(),
                {f.to_px(0.5 * (c.pos_i + c.pos_j)), r_px + 2.0,
                 "conflict " + ai.name + " \xc3\x97 " + aj.name + " at t=" + format_fixed(c.t_enter, 2), 12.0,
                 true, kRedColour, "conflict-label", true, ""});
}

std::string title_line(const Scenario& sc, const RenderOptions& opt) {
  std::string name = opt.title.value_or("");
  if (!opt.title)
    name = sc.source.empty() ? "scenario" : std::filesystem::path(sc.source).filename().string();
  auto count = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  return name + " \xe2\x80\x94 " + count(sc.agents.size(), "agent") + ", " +
         count(sc.map.obstacles.size(), "obstacle");
}

std::string status_line(const Solution* sol, const std::optional<ValidationReport>& report) {
  if (!sol) return "scenario only (no solution)";
  std::string line = "status: " + std::string(to_string(sol->status));
  // A solution without a plan, or a plan that reports no costs, shows none (never 0).
  const bool plan = has_plan(sol->status);
  if (plan && sol->sum_of_costs) line += " \xc2\xb7 sum of costs " + format_fixed(*sol->sum_of_costs, 2);
  if (plan && sol->makespan) line += " \xc2\xb7 makespan " + format_fixed(*sol->makespan, 2);
  if (!report) return line + " \xc2\xb7 no plans";
  if (report->valid()) return line + " \xc2\xb7 plan valid";
  return line + " \xc2\xb7 plan INVALID (" + std::to_string(report->violations.size()) + " violations)";
}

std::string point_text(const Vec2& p) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

}  // namespace

std::string svg_px(double v) {
  return format_fixed(v, 2);
}

std::string svg_obstacle(const char* cls, const Obstacle& obstacle, const PixelFrame& f,
                         const std::string& attrs) {
  const std::string head = "<" +
                           std::string(obstacle.is_box()      ? "rect"
                                       : obstacle.is_circle() ? "circle"
                                                              : "polygon") +
                           " class=\"" + cls + "\"";
  switch (obstacle.kind()) {
    case Obstacle::Kind::Box: {
      const Rect& r = obstacle.box();
      return head + attr_xy("x", "y", f.to_px({r.min.x(), r.max.y()})) + " width=\"" +
             svg_px(r.width() * f.scale) + "\" height=\"" + svg_px(r.height() * f.scale) + "\"" + attrs +
             "/>\n";
    }
    case Obstacle::Kind::Circle:
      return head + attr_xy("cx", "cy", f.to_px(obstacle.center())) + " r=\"" +
             svg_px(obstacle.radius() * f.scale) + "\"" + attrs + "/>\n";
    case Obstacle::Kind::Polygon: {
      std::string points;
      for (const Vec2& v : obstacle.vertices()) {
        const Vec2 q = f.to_px(v);
        points += (points.empty() ? "" : " ") + svg_px(q.x()) + "," + svg_px(q.y());
      }
      return head + " points=\"" + points + "\"" + attrs + "/>\n";
    }
  }
  return "";
}

std::string svg_text(const char* cls, const Vec2& at, std::string_view body, const std::string& style) {
  return "<text class=\"" + std::string(cls) + "\"" + attr_xy("x", "y", at) + " " + style + ">" +
         xml_escape(body) + "</text>\n";
}

PxBox map_box(const PixelFrame& f) {
  const Vec2 tl = f.to_px({f.bounds.min.x(), f.bounds.max.y()});
  const Vec2 br = f.to_px({f.bounds.max.x(), f.bounds.min.y()});
  return {tl.x(), tl.y(), br.x(), br.y()};
}

std::string svg_labels(LabelPlacer& placer, const std::vector<LabelRequest>& requests) {
  std::string lines, texts;
  for (const LabelRequest& r : requests) {
    const double w = text_width_px(r.text, r.font_px, r.bold), h = text_height_px(r.font_px);
    const auto placed = placer.place(r.anchor, r.clearance, w, h, r.required);
    if (!placed) continue;
    const PxBox& b = placed->box;
    if (placed->far) {
      const Vec2 to = b.nearest(r.anchor);
      const Vec2 dir = to - r.anchor;
      const Vec2 from = dir.norm() > r.clearance ? r.anchor + (r.clearance / dir.norm()) * dir : r.anchor;
      lines += "<line class=\"leader\" x1=\"" + svg_px(from.x()) + "\" y1=\"" + svg_px(from.y()) +
               "\" x2=\"" + svg_px(to.x()) + "\" y2=\"" + svg_px(to.y()) + "\" stroke=\"" + r.colour +
               "\" stroke-width=\"0.8\" stroke-opacity=\"0.7\"/>\n";
    }
    texts += svg_text(r.cls, {b.x0 + 1.0, b.y1 - 0.25 * r.font_px}, r.text,
                      (r.attrs.empty() ? std::string() : r.attrs + " ") + "fill=\"" + r.colour +
                          "\" font-size=\"" + svg_px(r.font_px) + "\"" +
                          (r.bold ? " font-weight=\"bold\" " : " ") + kHalo);
  }
  return "<g class=\"labels\">\n" + lines + texts + "</g>\n";
}

std::optional<std::string> plan_mismatch(const Scenario& scenario, const Solution& solution) {
  if (solution.agents.empty()) return std::nullopt;
  const double tol = ValidationTolerances{}.position;
  for (const Agent& ag : scenario.agents) {
    const AgentPlan* plan = plan_of(&solution, ag);
    if (!plan) return "agent '" + ag.name + "' has no schedule";
    if (plan->trajectory.empty()) continue;
    const Vec2 first = plan->trajectory.front().p, last = plan->trajectory.back().p;
    if ((first - ag.start).norm() > tol && (last - ag.goal).norm() > tol)
      return "agent '" + ag.name + "' starts at " + point_text(first) + ", not at its start " +
             point_text(ag.start) + ", and ends at " + point_text(last) + ", not at its goal " +
             point_text(ag.goal);
  }
  for (const AgentPlan& plan : solution.agents)
    if (scenario.find_agent(plan.name) < 0) return "schedule for unknown agent '" + plan.name + "'";
  return std::nullopt;
}

void RenderOptions::validate() const {
  if (!std::isfinite(scale_px) || scale_px < 16.0 || scale_px > 20000.0)
    throw std::invalid_argument("RenderOptions: scale_px must be in [16, 20000] pixels (got " +
                                format_fixed(scale_px, 3) + ")");
  if (instants < 0 || instants > 50)
    throw std::invalid_argument("RenderOptions: instants must be in [0, 50] (got " +
                                std::to_string(instants) + ")");
}

std::string format_fixed(double value, int decimals) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  if (res.ec != std::errc()) return std::isfinite(value) ? "0" : "nan";
  std::string s(buf, res.ptr);
  return s == "-0.00" || s == "-0" ? s.substr(1) : s;
}

std::string xml_escape(std::string_view in) {
  std::string out;
  out.reserve(in.size());
  for (const char ch : in) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        const auto u = static_cast<unsigned char>(ch);
        out += (u < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || u == 0x7f ? '?' : ch;
    }
  }
  return out;
}

AtGoal resolve_at_goal(const Solution& solution, const RenderOptions& options) {
  if (options.at_goal) return *options.at_goal;
  return solution_at_goal(solution, "solution");
}

PixelFrame pixel_frame(const Scenario& scenario, const RenderOptions& options, int legend_rows) {
  options.validate();
  const Rect& b = scenario.map.bounds;
  const double span = std::max(b.width(), b.height());
  if (!(span > 0.0) || !std::isfinite(span) || b.width() < 0.0 || b.height() < 0.0)
    throw std::invalid_argument("render: map bounds are empty or not finite (width " +
                                format_fixed(b.width(), 3) + ", height " + format_fixed(b.height(), 3) + ")");
  PixelFrame f;
  f.bounds = b;
  f.scale = options.scale_px / span;
  const double map_w = b.width() * f.scale, map_h = b.height() * f.scale;
  const double axis_left = options.show_axes ? kAxisLeft : 0.0;
  f.width = std::max(map_w + axis_left + 2.0 * kMargin, kMinWidth);
  f.origin = Vec2((f.width - map_w - axis_left) / 2.0 + axis_left, title_band(options));
  f.legend_top = title_band(options) + map_h + (options.show_axes ? kAxisBottom : 0.0) + 4.0;
  f.height = f.legend_top + std::max(legend_rows, 0) * kLegendRow + 6.0;
  return f;
}

std::string render_svg_element(const Scenario& scenario, const Solution* solution,
                               const RenderOptions& options, const TreeEdges* tree_edges, bool standalone,
                               std::string_view overlay, bool animated) {
  PixelFrame f = pixel_frame(scenario, options, 0);
  std::optional<ValidationReport> report;
  if (solution) {
    require_finite_plans(*solution);
    if (const auto why = plan_mismatch(scenario, *solution))
      throw std::invalid_argument("render: the solution is not a plan for this scenario: " + *why);
    if (!solution->agents.empty())
      report = validate_plan(scenario, *solution, resolve_at_goal(*solution, options));
  }
  // Labels may go anywhere between the title band and the legend, inside the
  // map or wholly outside it; the map's layers are drawn first so that they
  // can block or be avoided by them.
  LabelPlacer placer({1.0, title_band(options), f.width - 1.0, f.legend_top - 2.0}, map_box(f));
  std::vector<LabelRequest> labels;
  std::string body;
  draw_map(body, scenario, f, placer);
  if (options.show_axes) body += svg_axes(f, placer);
  LegendItems legend;
  legend.markers = options.show_markers;
  legend.moving = animated && solution && !solution->agents.empty();
  legend.waiting_ring = legend.moving && options.show_waits;
  if (options.show_tree && tree_edges) legend.tree = draw_trees(body, scenario, f, *tree_edges);
  draw_end_bodies(body, scenario, solution, f);
  if (solution) {
    legend.raw = draw_paths(body, scenario, *solution, f, options.show_raw, placer);
    legend.path = !solution->agents.empty();
    if (options.show_time_ticks) {
      legend.ticks = time_ticks(plan_end_time(*solution));
      body += svg_time_ticks(scenario, *solution, f, legend.ticks, placer, labels);
    }
    if (options.show_waits) legend.waits = svg_waits(body, scenario, *solution, f, placer, labels) > 0;
    legend.instants = drawn_instants(*solution, options.instants);
    body +=
        svg_instants(scenario, *solution, f, legend.instants, resolve_at_goal(*solution, options), placer);
  }
  if (options.show_markers) draw_markers(body, scenario, f, placer);
  if (report) legend.violations = svg_violations(body, scenario, *report, f);
  std::vector<LabelRequest> names;
  if (options.show_names) name_labels(scenario, f, names);
  labels.insert(labels.begin(), names.begin(), names.end());  // names first, then durations and times
  if (report && report->first_conflict) {
    draw_conflict(body, scenario, *solution, f, *report->first_conflict, labels);
    legend.conflict = true;
  }
  body += svg_labels(placer, labels);

  const int rows = legend_rows(legend, options, f.width, scale_bar_length(f) * f.scale);
  f = pixel_frame(scenario, options, rows);
  std::string out;
  if (standalone) out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg";
  if (standalone) out += " xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"";
  out += " width=\"" + svg_px(f.width) + "\" height=\"" + svg_px(f.height) + "\" viewBox=\"0 0 " +
         svg_px(f.width) + " " + svg_px(f.height) + "\" font-family=\"sans-serif\">\n";
  const std::string title = title_line(scenario, options);
  if (has_title(options)) out += "<title>" + xml_escape(title) + "</title>\n";
  out += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  double line_y = 22.0;
  if (has_title(options)) {
    out +=
        svg_text("title", {kMargin, line_y}, title, "fill=\"#111111\" font-size=\"15\" font-weight=\"bold\"");
    line_y += kTitleLine - 2.0;
  }
  if (options.show_status)
    out += svg_text("status", {kMargin, line_y}, status_line(solution, report),
                    "fill=\"#333333\" font-size=\"13\"");
  out += body;
  if (rows > 0) out += svg_legend(f, legend, options);
  out += overlay;
  out += "</svg>\n";
  return out;
}

std::string render_svg(const Scenario& scenario, const Solution* solution, const RenderOptions& options,
                       const TreeEdges* tree_edges) {
  return render_svg_element(scenario, solution, options, tree_edges, true, {});
}

void write_svg(const std::string& path, const Scenario& scenario, const Solution* solution,
               const RenderOptions& options, const TreeEdges* tree_edges) {
  write_file_atomically(path, render_svg(scenario, solution, options, tree_edges));
}

}  // namespace cecbs::tools
