// The marks that make a still picture carry time -- dots at a round time step
// along each path, pause marks where agents wait, bodies at chosen instants --
// and the rings around what is wrong with a plan (svg_parts.hpp).

#include <algorithm>
#include <cmath>
#include <set>

#include "svg_parts.hpp"

namespace cecbs::tools {

namespace {

// A planned scenario agent: its index (colour slot) and trajectory.
struct Planned {
  std::size_t k;
  const Trajectory* trajectory;
};

std::vector<Planned> planned_agents(const Scenario& scenario, const Solution& solution) {
  std::vector<Planned> out;
  for (std::size_t k = 0; k < scenario.agents.size(); ++k) {
    const int idx = solution.find_agent(scenario.agents[k].name);
    if (idx < 0 || solution.agents[static_cast<std::size_t>(idx)].trajectory.empty()) continue;
    out.push_back({k, &solution.agents[static_cast<std::size_t>(idx)].trajectory});
  }
  return out;
}

std::string who(const Agent& agent) {
  return "data-agent=\"" + xml_escape(agent.name) + "\"";
}

constexpr double kTickRadius = 2.3;  // [px]

// Waits of one agent one after another whose pause marks would overlap (closer
// than `apart` pixels to the group's first), shown as one mark with their sum.
struct WaitGroup {
  Vec2 p;
  double t_begin, t_end, duration;
  int count;
};

std::vector<WaitGroup> wait_groups(const std::vector<Wait>& waits, const PixelFrame& f, double apart) {
  std::vector<WaitGroup> out;
  for (const Wait& w : waits) {
    if (!out.empty() && (f.to_px(w.p) - f.to_px(out.back().p)).norm() < apart) {
      out.back().t_end = w.t_end;
      out.back().duration += w.duration();
      ++out.back().count;
    } else {
      out.push_back({w.p, w.t_begin, w.t_end, w.duration(), 1});
    }
  }
  return out;
}

}  // namespace

std::string svg_time_ticks(const Scenario& scenario, const Solution& solution, const PixelFrame& f,
                           const TimeTicks& ticks, LabelPlacer& placer, std::vector<LabelRequest>& labels) {
  if (!(ticks.step > 0.0)) return {};
  std::string out = "<g class=\"ticks\">\n";
  for (const Planned& a : planned_agents(scenario, solution)) {
    const Agent& agent = scenario.agents[a.k];
    const std::string colour = agent_colour(a.k);
    const std::vector<Wait> waits = waits_of(*a.trajectory);
    const double end = a.trajectory->end_time();
    for (int i = 1; i * ticks.step < end; ++i) {
      const double t = i * ticks.step;
      const Vec2 c = f.to_px(a.trajectory->position_at(t));
      out += svg_circle("tick", c, kTickRadius,
                        who(agent) + " data-t=\"" + format_fixed(t, 6) + "\" fill=\"#ffffff\" stroke=\"" +
                            colour + "\" stroke-width=\"1.3\"");
      placer.avoid(c);
      // A number inside a wait would sit on the pause mark, which tells the time there anyway.
      if (i % ticks.label_every == 0 && !waiting_at(waits, t))
        labels.push_back({c, kTickRadius + 1.0, ticks.label(t), 9.0, false, colour, "tick-label", false,
                          who(agent) + " data-t=\"" + format_fixed(t, 6) + "\""});
    }
  }
  return out + "</g>\n";
}

int svg_waits(std::string& out, const Scenario& scenario, const Solution& solution, const PixelFrame& f,
              LabelPlacer& placer, std::vector<LabelRequest>& labels) {
  int drawn = 0;
  std::string marks;
  for (const Planned& a : planned_agents(scenario, solution)) {
    const Agent& agent = scenario.agents[a.k];
    const std::string colour = agent_colour(a.k);
    const double r_px = agent.radius() * f.scale;
    for (const WaitGroup& g : wait_groups(waits_of(*a.trajectory), f, 2.0 * kPauseRadius + 2.0)) {
      const Vec2 p = f.to_px(g.p);
      // At the start or the goal the marker is there already: the pause mark goes beside it.
      const bool at_end = (p - f.to_px(agent.start)).norm() < 1.0 || (p - f.to_px(agent.goal)).norm() < 1.0;
      const double off = std::max(start_marker_side(r_px), 2.0 * goal_marker_half(r_px)) / 2.0 + kPauseRadius;
      const Vec2 c = at_end ? p + Vec2(off, off) : p;
      if (at_end)
        marks += "<line class=\"wait-tie\" x1=\"" + svg_px(p.x()) + "\" y1=\"" + svg_px(p.y()) + "\" x2=\"" +
                 svg_px(c.x()) + "\" y2=\"" + svg_px(c.y()) + "\" stroke=\"" + colour +
                 "\" stroke-width=\"1\"/>\n";
      marks +=
          svg_pause_mark("wait", c, colour,
                         who(agent) + " data-t-begin=\"" + format_fixed(g.t_begin, 6) + "\" data-t-end=\"" +
                             format_fixed(g.t_end, 6) + "\" data-waits=\"" + std::to_string(g.count) +
                             "\" data-duration=\"" + format_fixed(g.duration, 6) + "\"");
      placer.block({c.x() - kPauseRadius, c.y() - kPauseRadius, c.x() + kPauseRadius, c.y() + kPauseRadius});
      const std::string text = g.count == 1 ? "wait " + format_time(g.duration)
                                            : std::to_string(g.count) + " waits, " + format_time(g.duration);
      labels.push_back({c, kPauseRadius, text, 10.0, true, colour, "wait-label", true, who(agent)});
      ++drawn;
    }
  }
  if (drawn > 0) out += "<g class=\"waits\">\n" + marks + "</g>\n";
  return drawn;
}

std::string svg_instants(const Scenario& scenario, const Solution& solution, const PixelFrame& f,
                         const std::vector<double>& times, AtGoal at_goal, LabelPlacer& placer) {
  if (times.empty()) return {};
  std::string bodies, numbers;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    const std::string number = std::to_string(i + 1);
    for (const Planned& a : planned_agents(scenario, solution)) {
      const Agent& agent = scenario.agents[a.k];
      const Trajectory& tr = *a.trajectory;
      if (at_goal == AtGoal::Vanish && t > tr.end_time()) continue;
      const std::string colour = agent_colour(a.k);
      const std::string data = who(agent) + " data-t=\"" + format_fixed(t, 3) + "\"";
      bodies += svg_body("instant", agent.body, tr.position_at(t), tr.heading_at(t), f,
                         data + " fill=\"" + colour + "\" fill-opacity=\"0.10\" stroke=\"" + colour +
                             "\" stroke-width=\"1.4\" stroke-dasharray=\"3 2\"");
      const Vec2 c = f.to_px(tr.position_at(t));
      const double w = text_width_px(number, 10.0, true), h = text_height_px(10.0);
      placer.block({c.x() - w / 2.0, c.y() - h / 2.0, c.x() + w / 2.0, c.y() + h / 2.0});
      numbers +=
          svg_text("instant-label", c + Vec2(0.0, 3.5), number,
                   data + " text-anchor=\"middle\" fill=\"" + colour +
                       "\" font-size=\"10\" font-weight=\"bold\" paint-order=\"stroke\" stroke=\"#ffffff\" "
                       "stroke-width=\"3\"");
    }
  }
  return "<g class=\"instants\">\n" + bodies + numbers + "</g>\n";
}

int svg_violations(std::string& out, const Scenario& scenario, const ValidationReport& report,
                   const PixelFrame& f) {
  std::string rings, obstacles;
  std::set<int> outlined;
  int drawn = 0;
  for (const Violation& v : report.violations) {
    const char* kind = to_string(v.kind);
    const int idx = scenario.find_agent(v.agent);
    if (!has_place(v.kind) || idx < 0 || !std::isfinite(v.position.x()) || !std::isfinite(v.position.y()))
      continue;
    const double r_px = scenario.agents[static_cast<std::size_t>(idx)].radius() * f.scale + 4.0;
    const Vec2 c = f.to_px(v.position);
    rings += "<circle class=\"violation\" data-kind=\"" + std::string(kind) + "\" data-agent=\"" +
             xml_escape(v.agent) + "\" cx=\"" + svg_px(c.x()) + "\" cy=\"" + svg_px(c.y()) + "\" r=\"" +
             svg_px(r_px) + "\" fill=\"none\" stroke=\"" + kRedColour +
             "\" stroke-width=\"2\" stroke-dasharray=\"4 2\"><title>" + xml_escape(v.message) +
             "</title></circle>\n";
    ++drawn;
    const bool known_obstacle =
        v.obstacle >= 0 && static_cast<std::size_t>(v.obstacle) < scenario.map.obstacles.size();
    if (v.kind == Violation::Kind::ObstacleContact && known_obstacle && outlined.insert(v.obstacle).second) {
      obstacles +=
          svg_obstacle("violation-obstacle", scenario.map.obstacles[static_cast<std::size_t>(v.obstacle)], f,
                       " data-obstacle=\"" + std::to_string(v.obstacle) + "\" fill=\"none\" stroke=\"" +
                           kRedColour + "\" stroke-width=\"2.5\"");
    }
  }
  if (drawn > 0) out += "<g class=\"violations\">\n" + obstacles + rings + "</g>\n";
  return drawn;
}

}  // namespace cecbs::tools
