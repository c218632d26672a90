#include "cecbs/tools/svg_render.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/atomic_write.hpp"
#include "svg_time_marks.hpp"

namespace cecbs::tools {

namespace {

// Picture layout [px]: a title band above the map (a line for the title and
// one for the status, each optional), a legend band of two rows below it, and
// side margins; the picture is at least kMinWidth wide so the legend fits.
constexpr double kMargin = 20.0;
constexpr double kTitleLine = 22.0;
constexpr double kLegendRow = 24.0;
constexpr double kMinWidth = 600.0;

bool has_title(const RenderOptions& opt) {
  return !opt.title || !opt.title->empty();
}

double title_band(const RenderOptions& opt) {
  const int lines = (has_title(opt) ? 1 : 0) + (opt.show_status ? 1 : 0);
  return lines == 0 ? 10.0 : 10.0 + kTitleLine * lines;
}

std::string px(double v) {
  return format_fixed(v, 2);
}

std::string attr_xy(const char* xname, const char* yname, const Vec2& p) {
  return std::string(" ") + xname + "=\"" + px(p.x()) + "\" " + yname + "=\"" + px(p.y()) + "\"";
}

std::string text(const char* cls, const Vec2& at_px, std::string_view body, const std::string& style) {
  return "<text class=\"" + std::string(cls) + "\"" + attr_xy("x", "y", at_px) + " " + style + ">" +
         xml_escape(body) + "</text>\n";
}

// Text with a white halo so it stays legible over paths and obstacles.
const std::string kHalo = "paint-order=\"stroke\" stroke=\"#ffffff\" stroke-width=\"3\"";

std::string polyline(const char* cls, const std::vector<Vec2>& pts_px, const std::string& style) {
  std::string out = "<polyline class=\"" + std::string(cls) + "\" points=\"";
  for (std::size_t k = 0; k < pts_px.size(); ++k) {
    if (k > 0) out += ' ';
    out += px(pts_px[k].x()) + "," + px(pts_px[k].y());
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

void draw_map(std::string& out, const Scenario& sc, const PixelFrame& f) {
  const Rect& b = sc.map.bounds;
  const Vec2 top_left = f.to_px({b.min.x(), b.max.y()});
  out += "<rect class=\"bounds\"" + attr_xy("x", "y", top_left) + " width=\"" + px(b.width() * f.scale) +
         "\" height=\"" + px(b.height() * f.scale) +
         "\" fill=\"#fbfbf8\" stroke=\"#222222\" stroke-width=\"1.5\"/>\n";
  out += "<g class=\"obstacles\">\n";
  for (const Rect& r : sc.map.obstacles) {
    const Vec2 tl = f.to_px({r.min.x(), r.max.y()});
    out += "<rect class=\"obstacle\"" + attr_xy("x", "y", tl) + " width=\"" + px(r.width() * f.scale) +
           "\" height=\"" + px(r.height() * f.scale) + "\" fill=\"#6e6e6e\" stroke=\"#3a3a3a\"/>\n";
  }
  out += "</g>\n";
}

// One <path> of move/line pairs per tree keeps thousands of edges small.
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
      d += px(pa.x()) + ' ' + px(pa.y());
      d += 'L';
      d += px(pb.x()) + ' ' + px(pb.y());
    }
    out += "<path class=\"tree\" data-agent=\"" + xml_escape(sc.agents[k].name) + "\" d=\"" + d +
           "\" fill=\"none\" stroke=\"" + kRedColour + "\" stroke-width=\"0.6\" stroke-opacity=\"0.45\"/>\n";
    any = true;
  }
  return any;
}

bool draw_paths(std::string& out, const Scenario& sc, const Solution& sol, const PixelFrame& f,
                bool show_raw) {
  bool any_raw = false;
  for (std::size_t k = 0; k < sol.agents.size(); ++k) {
    const AgentPlan& plan = sol.agents[k];
    const std::size_t slot = colour_slot(sc, sol, k);
    const std::string colour = agent_colour(slot);
    const std::string dash = agent_dash(slot);
    const std::string who = " data-agent=\"" + xml_escape(plan.name) + "\"";
    if (show_raw && plan.raw_path.size() >= 2) {
      std::vector<Vec2> pts;
      for (const Vec2& p : plan.raw_path) pts.push_back(f.to_px(p));
      out += polyline("raw-path", pts,
                      "stroke=\"" + colour + "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"" + who);
      any_raw = true;
    }
    if (plan.trajectory.empty()) continue;
    std::vector<Vec2> pts;
    for (const TimedPoint& q : plan.trajectory.points()) pts.push_back(f.to_px(q.p));
    if (pts.size() == 1) pts.push_back(pts.front());
    out += polyline("path", pts,
                    "stroke=\"" + colour + "\" stroke-width=\"2\" stroke-linejoin=\"round\"" +
                        (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + who);
    const int idx = sc.find_agent(plan.name);
    if (idx >= 0 && sc.agents[static_cast<std::size_t>(idx)].has_heading())
      out += svg_poses(sc.agents[static_cast<std::size_t>(idx)].body, plan.trajectory, f, colour, who);
  }
  return any_raw;
}

// A name up and to the right of a body, or to its left where a label of about
// 7.5 px per character (12 px bold) would run off the picture.
std::string agent_label(const char* cls, const PixelFrame& f, const Vec2& c_px, double r_px,
                        const std::string& name, const std::string& style) {
  Vec2 at = c_px + Vec2(r_px + 3.0, -r_px - 2.0);
  std::string anchor;
  if (at.x() + 7.5 * static_cast<double>(name.size()) > f.width) {
    at.x() = c_px.x() - r_px - 3.0;
    anchor = "text-anchor=\"end\" ";
  }
  return text(cls, at, name, anchor + style + kHalo);
}

void draw_agents(std::string& out, const Scenario& sc, const Solution* sol, const PixelFrame& f) {
  // The start filled, the goal a dashed outline, both in the agent's colour.
  auto start_style = [](const std::string& colour) {
    return "fill=\"" + colour + "\" fill-opacity=\"0.3\" stroke=\"" + colour + "\" stroke-width=\"1.5\"";
  };
  auto goal_style = [](const std::string& colour) {
    return "fill=\"" + colour + "\" fill-opacity=\"0.06\" stroke=\"" + colour +
           "\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"";
  };
  for (std::size_t k = 0; k < sc.agents.size(); ++k) {
    const Agent& ag = sc.agents[k];
    const AgentPlan* plan = plan_of(sol, ag);
    const double r_px = ag.radius() * f.scale;
    const std::string who = "data-agent=\"" + xml_escape(ag.name) + "\" ";
    const std::string colour = agent_colour(k);
    out += svg_body("start", ag.body, ag.start, drawn_heading(ag, plan, false), f, who + start_style(colour));
    out += svg_body("goal", ag.body, ag.goal, drawn_heading(ag, plan, true), f, who + goal_style(colour));
    out += agent_label("label", f, f.to_px(ag.start), r_px, ag.name,
                       "fill=\"" + agent_colour(k) + "\" font-size=\"12\" font-weight=\"bold\" ");
    out += agent_label("goal-label", f, f.to_px(ag.goal), r_px, ag.name,
                       "fill=\"" + agent_colour(k) + "\" font-size=\"11\" ");
  }
}

// The heading of scenario agent `agent` at time t in its plan (0 without one).
double heading_at(const Solution& sol, const Agent& agent, double t) {
  const AgentPlan* plan = plan_of(&sol, agent);
  return plan && !plan->trajectory.empty() ? plan->trajectory.heading_at(t) : 0.0;
}

void draw_conflict(std::string& out, const Scenario& sc, const Solution& sol, const PixelFrame& f,
                   const Conflict& c) {
  const Agent& ai = sc.agents.at(static_cast<std::size_t>(c.agent_i));
  const Agent& aj = sc.agents.at(static_cast<std::size_t>(c.agent_j));
  const std::string style = std::string("fill=\"") + kRedColour + "\" fill-opacity=\"0.45\" stroke=\"" +
                            kRedColour + "\" stroke-width=\"2\"";
  out += "<g class=\"conflict\">\n";
  out += svg_body("conflict-body", ai.body, c.pos_i, heading_at(sol, ai, c.t_enter), f, style);
  out += svg_body("conflict-body", aj.body, c.pos_j, heading_at(sol, aj, c.t_enter), f, style);
  const Vec2 mid = f.to_px(0.5 * (c.pos_i + c.pos_j));
  const double r_px = std::max(ai.radius(), aj.radius()) * f.scale;
  const std::string label =
      "conflict " + ai.name + " \xc3\x97 " + aj.name + " at t=" + format_fixed(c.t_enter, 2);
  out += text("conflict-label", mid + Vec2(r_px + 4.0, r_px + 14.0), label,
              std::string("fill=\"") + kRedColour + "\" font-size=\"12\" font-weight=\"bold\" " + kHalo);
  out += "</g>\n";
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

struct LegendItems {
  bool path = false;
  bool raw = false;
  bool tree = false;
  bool conflict = false;
  int violations = 0;
  std::vector<double> instants;
};

// Row one: the marks; row two: the instants' times and, on the right, the scale bar.
void draw_legend(std::string& out, const PixelFrame& f, const LegendItems& items) {
  double x = kMargin;
  const double y = f.height - 1.5 * kLegendRow;
  auto label = [&](std::string_view s) {
    out += text("legend-text", {x + 18.0, y + 4.0}, s, "fill=\"#222222\" font-size=\"12\"");
    x += 18.0 + 7.0 * static_cast<double>(s.size()) + 16.0;
  };
  auto disk = [&](const char* fill, const char* stroke, const char* extra, std::string_view s) {
    out += svg_circle("legend-mark", {x + 7.0, y}, 6.0,
                      std::string("fill=\"") + fill + "\" stroke=\"" + stroke + "\" " + extra);
    label(s);
  };
  auto line = [&](const char* colour, const char* extra, std::string_view s) {
    out += polyline("legend-mark", {{x, y}, {x + 14.0, y}},
                    std::string("stroke=\"") + colour + "\" stroke-width=\"2\" " + extra);
    label(s);
  };
  out += "<g class=\"legend\">\n";
  disk("#444444", "#444444", "fill-opacity=\"0.3\"", "start");
  disk("#444444", "#444444", "fill-opacity=\"0.06\" stroke-dasharray=\"3 2\"", "goal");
  if (items.path) line("#444444", "", "path (colour per agent)");
  if (items.raw) line("#444444", "stroke-dasharray=\"5 3\"", "raw RRT* path");
  if (items.tree) line(kRedColour, "stroke-opacity=\"0.6\"", "RRT* tree");
  if (items.conflict) disk(kRedColour, kRedColour, "fill-opacity=\"0.45\"", "first conflict");
  if (items.violations > 0)
    disk("none", kRedColour, "stroke-width=\"2\" stroke-dasharray=\"4 2\"",
         "violation (" + std::to_string(items.violations) + ")");
  if (!items.instants.empty()) {
    std::string times = "bodies at t =";
    for (std::size_t k = 0; k < items.instants.size(); ++k)
      times += (k == 0 ? " " : ", ") + format_fixed(items.instants[k], 2);
    out += text("legend-text", {kMargin, y + kLegendRow + 4.0}, times + " (fainter = earlier)",
                "fill=\"#222222\" font-size=\"12\"");
  }
  out += svg_scale_bar(f, {f.width - kMargin, y + kLegendRow + 4.0});
  out += "</g>\n";
}

}  // namespace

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

PixelFrame pixel_frame(const Scenario& scenario, const RenderOptions& options) {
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
  f.width = std::max(map_w + 2.0 * kMargin, kMinWidth);
  f.height = title_band(options) + map_h + 2.0 * kLegendRow + 6.0;
  f.origin = Vec2((f.width - map_w) / 2.0, title_band(options));
  return f;
}

std::string render_svg_element(const Scenario& scenario, const Solution* solution,
                               const RenderOptions& options, const TreeEdges* tree_edges, bool standalone,
                               std::string_view overlay) {
  const PixelFrame f = pixel_frame(scenario, options);
  std::optional<ValidationReport> report;
  if (solution) {
    require_finite_plans(*solution);
    if (!solution->agents.empty())
      report = validate_plan(scenario, *solution, resolve_at_goal(*solution, options));
  }
  std::string out;
  if (standalone) out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg";
  if (standalone) out += " xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"";
  out += " width=\"" + px(f.width) + "\" height=\"" + px(f.height) + "\" viewBox=\"0 0 " + px(f.width) + " " +
         px(f.height) + "\" font-family=\"sans-serif\">\n";
  const std::string title = title_line(scenario, options);
  if (has_title(options)) out += "<title>" + xml_escape(title) + "</title>\n";
  out += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  double line_y = 22.0;
  if (has_title(options)) {
    out += text("title", {kMargin, line_y}, title, "fill=\"#111111\" font-size=\"15\" font-weight=\"bold\"");
    line_y += kTitleLine - 2.0;
  }
  if (options.show_status)
    out +=
        text("status", {kMargin, line_y}, status_line(solution, report), "fill=\"#333333\" font-size=\"13\"");
  draw_map(out, scenario, f);
  LegendItems legend;
  if (options.show_tree && tree_edges) legend.tree = draw_trees(out, scenario, f, *tree_edges);
  if (solution) {
    legend.path = !solution->agents.empty();
    legend.raw = draw_paths(out, scenario, *solution, f, options.show_raw);
    legend.instants = drawn_instants(*solution, options.instants);
    out += svg_instants(scenario, *solution, f, legend.instants, resolve_at_goal(*solution, options));
  }
  draw_agents(out, scenario, solution, f);
  if (report) legend.violations = svg_violations(out, scenario, *report, f);
  if (report && report->first_conflict) {
    draw_conflict(out, scenario, *solution, f, *report->first_conflict);
    legend.conflict = true;
  }
  draw_legend(out, f, legend);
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
