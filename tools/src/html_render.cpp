#include "cecbs/tools/html_render.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "cecbs/core/number_text.hpp"
#include "cecbs/formats/atomic_write.hpp"

namespace cecbs::tools {

namespace {

// The player. It mirrors Trajectory::position_at and segment_at line by line so
// the page shows the positions the validator checks. Kept free of "]]>" so the
// CDATA section around it stays one piece.
constexpr const char* kPlayerScript = R"JS(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('plan-data').textContent);
  var f = data.frame;
  var slider = document.getElementById('slider');
  var play = document.getElementById('play');
  var speed = document.getElementById('speed');
  var readout = document.getElementById('time');
  var bodies = data.agents.map(function (a, k) { return document.getElementById('body-' + k); });
  var shapes = data.agents.map(function (a, k) { return document.getElementById('shape-' + k); });
  var t = 0, playing = false, last = null;

  // Entry i of the points (0: x, 1: y, 3: theta) at time t, by the rules of
  // Trajectory::position_at: the first point up to the first time, the last point
  // from the last time on, else linear on the segment found as segment_at does
  // (upper_bound: the first point whose time is greater than t ends the segment).
  function valueAt(pts, t, i) {
    var n = pts.length;
    if (t <= pts[0][2]) return pts[0][i];
    if (t >= pts[n - 1][2]) return pts[n - 1][i];
    var lo = 0, hi = n;
    while (lo < hi) {
      var mid = (lo + hi) >> 1;
      if (t < pts[mid][2]) hi = mid; else lo = mid + 1;
    }
    var k = lo === 0 ? 0 : (lo >= n ? n - 2 : lo - 1);
    var a = pts[k], b = pts[k + 1];
    var dt = b[2] - a[2];
    if (dt <= 0) return b[i];
    var u = Math.min(Math.max((t - a[2]) / dt, 0), 1);
    return a[i] + u * (b[i] - a[i]);
  }
  function positionAt(pts, t) { return [valueAt(pts, t, 0), valueAt(pts, t, 1)]; }
  // Standing still at t: inside a segment whose two points are at one place
  // (a wait, as the picture's pause marks and Solution::total_wait count it),
  // before the arrival.
  function waitingAt(pts, t) {
    var n = pts.length;
    if (t < pts[0][2] || t >= pts[n - 1][2]) return false;
    var lo = 0, hi = n;
    while (lo < hi) {
      var mid = (lo + hi) >> 1;
      if (t < pts[mid][2]) hi = mid; else lo = mid + 1;
    }
    var a = pts[lo - 1], b = pts[lo];
    return a[0] === b[0] && a[1] === b[1] && b[2] > a[2];
  }
  // Trajectory::heading_at: theta, which only agents with a heading have.
  function headingAt(pts, t) { return pts[0].length < 4 ? 0 : valueAt(pts, t, 3); }

  // The world outline of a polygon body at pose (p, th): p + R(th) v.
  function outline(shape, p, th) {
    var c = Math.cos(th), s = Math.sin(th);
    return shape.map(function (v) { return [p[0] + c * v[0] - s * v[1], p[1] + s * v[0] + c * v[1]]; });
  }
  // Some edge normal of P separates P from Q (touching counts as separated).
  function separates(P, Q) {
    for (var i = 0; i !== P.length; ++i) {
      var a = P[i], b = P[(i + 1) % P.length];
      var nx = b[1] - a[1], ny = a[0] - b[0];  // outward for counter-clockwise P
      var min = Infinity;
      Q.forEach(function (q) { min = Math.min(min, (q[0] - a[0]) * nx + (q[1] - a[1]) * ny); });
      if (min >= 0) return true;
    }
    return false;
  }
  // Distance from point c to the convex polygon P (0 inside).
  function pointPolygonDistance(c, P) {
    var inside = true, best = Infinity;
    for (var i = 0; i !== P.length; ++i) {
      var a = P[i], b = P[(i + 1) % P.length];
      var ex = b[0] - a[0], ey = b[1] - a[1];
      if (ex * (c[1] - a[1]) - ey * (c[0] - a[0]) < 0) inside = false;
      var u = Math.min(Math.max(((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / (ex * ex + ey * ey), 0), 1);
      best = Math.min(best, Math.hypot(c[0] - a[0] - u * ex, c[1] - a[1] - u * ey));
    }
    return inside ? 0 : best;
  }
  // Strict overlap of two bodies at the shown time: disks by their centres'
  // distance, polygons by separating axes (the validator's rule, touching allowed).
  function overlap(a, pa, ha, b, pb, hb) {
    if (!a.shape && !b.shape) return Math.hypot(pa[0] - pb[0], pa[1] - pb[1]) < a.r + b.r;
    if (!a.shape) return pointPolygonDistance(pa, outline(b.shape, pb, hb)) < a.r;
    if (!b.shape) return pointPolygonDistance(pb, outline(a.shape, pa, ha)) < b.r;
    var P = outline(a.shape, pa, ha), Q = outline(b.shape, pb, hb);
    return !separates(P, Q) && !separates(Q, P);
  }

  function draw() {
    var n = data.agents.length, arrived = 0, waiting = 0, pos = [], head = [], still = [];
    data.agents.forEach(function (a, k) {
      var end = a.pts[a.pts.length - 1][2];
      var p = positionAt(a.pts, t);
      var th = headingAt(a.pts, t);
      var gone = data.vanish && t > end;
      if (t >= end) arrived += 1;
      var w = waitingAt(a.pts, t);
      if (w) waiting += 1;
      still.push(w);
      pos.push(gone ? null : p);
      head.push(th);
      var x = f.ox + (p[0] - f.minx) * f.scale, y = f.oy + (f.maxy - p[1]) * f.scale;
      bodies[k].setAttribute('transform', 'translate(' + x.toFixed(2) + ' ' + y.toFixed(2) + ')');
      bodies[k].setAttribute('visibility', gone ? 'hidden' : 'visible');
      // World y points up, SVG y down: a counter-clockwise heading is a negative SVG rotation.
      if (shapes[k]) shapes[k].setAttribute('transform', 'rotate(' + (-th * 180 / Math.PI).toFixed(3) + ')');
    });
    data.agents.forEach(function (a, i) {
      var hit = false;
      for (var j = 0; j !== n; ++j) {
        if (j === i || pos[i] === null || pos[j] === null) continue;
        if (overlap(a, pos[i], head[i], data.agents[j], pos[j], head[j])) hit = true;
      }
      bodies[i].setAttribute('class', 'body' + (hit ? ' overlap' : '') + (still[i] ? ' waiting' : ''));
    });
    readout.textContent = 't = ' + t.toFixed(2) + ' / ' + data.end.toFixed(2) +
        ' \u00b7 arrived ' + arrived + '/' + n + ' \u00b7 waiting ' + waiting;
    slider.value = String(t);
  }

  function frame(now) {
    if (!playing) return;
    if (last !== null) t = Math.min(t + (now - last) / 1000 * Number(speed.value), data.end);
    last = now;
    draw();
    if (t >= data.end) { setPlaying(false); return; }
    window.requestAnimationFrame(frame);
  }

  function setPlaying(on) {
    if (on) {
      if (t >= data.end) t = 0;
      last = null;
    }
    playing = on;
    play.textContent = on ? 'Pause' : 'Play';
    if (on) window.requestAnimationFrame(frame);
  }

  function seek(to) {
    t = Math.min(Math.max(to, 0), data.end);
    last = null;
    draw();
  }

  play.addEventListener('click', function () { setPlaying(!playing); });
  slider.addEventListener('input', function () { seek(Number(slider.value)); });
  // Space plays or pauses; the arrows pause and step a hundredth of the plan
  // (a tenth with Shift); Home and End go to its start and end. A focused
  // button handles its own space, and the speed list its own arrows.
  document.addEventListener('keydown', function (e) {
    if (e.ctrlKey || e.metaKey || e.altKey || e.target === speed) return;
    var step = data.end / (e.shiftKey ? 10 : 100);
    if (e.key === ' ' || e.key === 'Spacebar') {
      if (e.target === play) return;
      setPlaying(!playing);
    } else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      setPlaying(false);
      seek(t + (e.key === 'ArrowLeft' ? -step : step));
    } else if (e.key === 'Home' || e.key === 'End') {
      setPlaying(false);
      seek(e.key === 'Home' ? 0 : data.end);
    } else {
      return;
    }
    e.preventDefault();
  });
  // "#t=3.5" in the address shows that time, paused; read again when it changes.
  function fromHash() {
    var m = /(?:^#|&)t=([0-9.eE+-]+)/.exec(window.location.hash);
    if (!m) return false;
    setPlaying(false);
    seek(parseFloat(m[1]) || 0);
    return true;
  }
  window.addEventListener('hashchange', fromHash);
  if (!fromHash()) {
    draw();
    setPlaying(true);
  }
})();
)JS";

constexpr const char* kStyle = R"CSS(
body { font-family: sans-serif; margin: 8px 16px; color: #222222; background: #f2f2ef; }
.controls { display: flex; flex-wrap: wrap; align-items: center; gap: 10px; margin-bottom: 8px; }
#slider { flex: 1; min-width: 8em; }
#time { font-variant-numeric: tabular-nums; min-width: 17em; }
.keys { color: #666666; font-size: 12px; }
/* The picture fills the window below the controls; its viewBox keeps the
   proportions (the whole map stays visible, centred). */
svg { display: block; width: 100%; height: calc(100vh - 64px); min-height: 240px; }
.body.overlap circle.shape-disk, .body.overlap polygon { stroke: #d62728; stroke-width: 3; }
.body .wait-ring { visibility: hidden; }
.body.waiting .wait-ring { visibility: visible; }
)CSS";

// JSON has no inf or NaN: callers check finiteness first.
std::string json_number(double v) {
  return shortest_number(v);
}

// A JSON string literal; '<', '>' and '&' are written as \u escapes so the JSON
// can sit in XHTML as plain text and never closes its <script> element.
std::string json_string(std::string_view s) {
  static const char* hex = "0123456789abcdef";
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || ch == '<' || ch == '>' || ch == '&' || u == 0x7f) {
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 0xf];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

struct Animated {
  std::size_t plan;    // index into solution.agents
  std::size_t colour;  // colour slot (scenario index, or past the scenario's agents)
  double radius;
  const Body* body;  // the scenario agent's body; null for a plan of no scenario agent
};

std::vector<Animated> animated_agents(const Scenario& sc, const Solution& sol) {
  std::vector<Animated> out;
  for (std::size_t k = 0; k < sol.agents.size(); ++k) {
    const AgentPlan& plan = sol.agents[k];
    if (plan.trajectory.empty()) continue;
    if (const auto problem = plan.trajectory.check())
      throw std::invalid_argument("render_html: agent '" + plan.name +
                                  "': cannot animate its schedule: " + *problem);
    const int idx = sc.find_agent(plan.name);
    const std::size_t slot = idx >= 0 ? static_cast<std::size_t>(idx) : sc.agents.size() + k;
    const Agent* agent = idx >= 0 ? &sc.agents[static_cast<std::size_t>(idx)] : nullptr;
    out.push_back({k, slot, agent ? agent->radius() : 0.0, agent ? &agent->body : nullptr});
  }
  return out;
}

std::string plan_json(const Solution& sol, const std::vector<Animated>& agents, const PixelFrame& f,
                      AtGoal at_goal, double end) {
  std::string out = "{\"frame\":{\"scale\":" + json_number(f.scale) + ",\"ox\":" + json_number(f.origin.x()) +
                    ",\"oy\":" + json_number(f.origin.y()) + ",\"minx\":" + json_number(f.bounds.min.x()) +
                    ",\"maxy\":" + json_number(f.bounds.max.y()) + "},";
  out += std::string("\"vanish\":") + (at_goal == AtGoal::Vanish ? "true" : "false");
  out += ",\"end\":" + json_number(end) + ",\"agents\":[";
  for (std::size_t a = 0; a < agents.size(); ++a) {
    const AgentPlan& plan = sol.agents[agents[a].plan];
    out += a > 0 ? ",\n" : "\n";
    out += "{\"name\":" + json_string(plan.name) + ",\"colour\":\"" + agent_colour(agents[a].colour) +
           "\",\"r\":" + json_number(agents[a].radius);
    const Body* body = agents[a].body;
    const bool polygon = body && body->is_polygon();
    if (polygon) {
      out += ",\"shape\":[";
      for (std::size_t k = 0; k < body->vertices().size(); ++k) {
        const Vec2& v = body->vertices()[k];
        out += (k > 0 ? ",[" : "[") + json_number(v.x()) + ',' + json_number(v.y()) + ']';
      }
      out += ']';
    }
    out += ",\"pts\":[";
    // A car's arcs as fine chords: the player interpolates linearly.
    const Trajectory drawn = drawn_path(plan.trajectory);
    const auto& pts = drawn.points();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (k > 0) out += ',';
      out += '[';
      out += json_number(pts[k].p.x()) + ',' + json_number(pts[k].p.y()) + ',' + json_number(pts[k].t);
      if (polygon) out += ',' + json_number(pts[k].theta);
      out += ']';
    }
    out += "]}";
  }
  return out + "\n]}";
}

// A polygon body in its own frame [px], in a group the script rotates by the
// heading (SVG y points down: a counter-clockwise heading is a negative angle).
std::string shape_group(std::size_t a, const Body& body, double theta, double scale,
                        const std::string& paint) {
  std::string out = "<g class=\"shape\" id=\"shape-" + std::to_string(a) + "\" transform=\"rotate(" +
                    format_fixed(-theta * 180.0 / 3.14159265358979323846, 3) + ")\"><polygon points=\"";
  for (std::size_t k = 0; k < body.vertices().size(); ++k) {
    const Vec2& v = body.vertices()[k];
    if (k > 0) out += ' ';
    out += format_fixed(v.x() * scale, 2) + "," + format_fixed(-v.y() * scale, 2);
  }
  return out + "\" " + paint + "/></g>";
}

// The moving bodies, drawn at their first points (what the page shows before
// the script runs); the script moves each group with a translation. The name
// sits below-right of the body, clear of the static start label above-right.
std::string bodies_overlay(const Solution& sol, const std::vector<Animated>& agents, const PixelFrame& f,
                           const RenderOptions& options) {
  std::string out = "<g id=\"bodies\">\n";
  for (std::size_t a = 0; a < agents.size(); ++a) {
    const AgentPlan& plan = sol.agents[agents[a].plan];
    const Vec2 p = f.to_px(plan.trajectory.front().p);
    const double r_px = std::max(agents[a].radius * f.scale, 2.0);
    out += "<g class=\"body\" id=\"body-" + std::to_string(a) + "\" data-agent=\"" + xml_escape(plan.name) +
           "\" transform=\"translate(" + format_fixed(p.x(), 2) + ' ' + format_fixed(p.y(), 2) + ")\">";
    const std::string paint = "fill=\"" + agent_colour(agents[a].colour) +
                              "\" fill-opacity=\"0.85\" stroke=\"#111111\" stroke-width=\"1\"";
    const Body* body = agents[a].body;
    // A ring round the body that the script shows while it stands still.
    const double ring_px = r_px + 4.0;  // the covering radius: round a turning polygon too
    if (options.show_waits)
      out += "<circle class=\"wait-ring\" cx=\"0\" cy=\"0\" r=\"" + format_fixed(ring_px, 2) +
             "\" fill=\"none\" stroke=\"#111111\" stroke-width=\"2\" stroke-dasharray=\"3 2\"/>";
    if (body && body->is_polygon()) {
      out += shape_group(a, *body, plan.trajectory.front().theta, f.scale, paint);
    } else {
      out += "<circle class=\"shape-disk\" cx=\"0\" cy=\"0\" r=\"" + format_fixed(r_px, 2) + "\" " + paint +
             "/>";
    }
    if (options.show_names)
      out += "<text class=\"body-label\" x=\"" + format_fixed(r_px + 2.0, 2) + "\" y=\"" +
             format_fixed(r_px + 12.0, 2) + "\" font-size=\"12\" font-weight=\"bold\" fill=\"" +
             agent_colour(agents[a].colour) +
             "\" paint-order=\"stroke\" stroke=\"#ffffff\" stroke-width=\"3\">" + xml_escape(plan.name) +
             "</text>";
    out += "</g>\n";
  }
  return out + "</g>\n";
}

// Speeds in time units per wall-clock second, 1-2-5 steps from end/100 up to
// end; the default plays the whole plan in about ten seconds.
std::string speed_options(double end) {
  std::vector<double> speeds;
  if (end > 0.0) {
    double decade = std::pow(10.0, std::floor(std::log10(end / 100.0)));
    for (; speeds.empty() || speeds.back() < end; decade *= 10.0)
      for (const double m : {1.0, 2.0, 5.0})
        if (m * decade >= end / 100.0) speeds.push_back(m * decade);
  } else {
    speeds.push_back(1.0);
  }
  std::size_t chosen = 0;
  if (end > 0.0) {
    const double target = end / 10.0;
    for (std::size_t k = 0; k < speeds.size(); ++k)
      if (std::abs(std::log(speeds[k] / target)) < std::abs(std::log(speeds[chosen] / target))) chosen = k;
  }
  std::string out;
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const std::string v = json_number(speeds[k]);
    out += "<option value=\"" + v + "\"" + (k == chosen ? " selected=\"selected\"" : "") + ">" + v +
           " t/s</option>";
  }
  return out;
}

}  // namespace

std::string render_html(const Scenario& scenario, const Solution& solution, const RenderOptions& options) {
  const PixelFrame f = pixel_frame(scenario, options);
  const std::vector<Animated> agents = animated_agents(scenario, solution);
  double end = 0.0;
  for (const Animated& a : agents) end = std::max(end, solution.agents[a.plan].trajectory.end_time());
  const std::string svg = render_svg_element(scenario, &solution, options, nullptr, false,
                                             bodies_overlay(solution, agents, f, options), true);
  std::string title = options.title.value_or("");
  if (title.empty()) title = scenario.source.empty() ? "scenario" : scenario.source;

  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  out += "<title>cecbs: " + xml_escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  out += "<div class=\"controls\">\n";
  out += "<button id=\"play\" type=\"button\">Play</button>\n";
  out += "<input id=\"slider\" type=\"range\" min=\"0\" max=\"" + json_number(end) +
         "\" step=\"any\" value=\"0\" aria-label=\"time\"/>\n";
  out += "<label for=\"speed\">speed</label>\n<select id=\"speed\">" + speed_options(end) + "</select>\n";
  out += "<span id=\"time\">t = 0.00 / " + format_fixed(end, 2) + "</span>\n";
  out +=
      "<span class=\"keys\">space: play/pause \xc2\xb7 \xe2\x86\x90 \xe2\x86\x92: step (shift: \xc3\x97"
      "10)</span>\n</div>\n";
  out += svg;
  out += "<script type=\"application/json\" id=\"plan-data\">" +
         plan_json(solution, agents, f, resolve_at_goal(solution, options), end) + "</script>\n";
  out += "<script>//<![CDATA[";
  out += kPlayerScript;
  out += "//]]></script>\n</body>\n</html>\n";
  return out;
}

void write_html(const std::string& path, const Scenario& scenario, const Solution& solution,
                const RenderOptions& options) {
  write_file_atomically(path, render_html(scenario, solution, options));
}

}  // namespace cecbs::tools
