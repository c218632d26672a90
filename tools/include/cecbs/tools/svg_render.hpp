#pragma once
// Pictures of scenarios and plans as SVG.
//
// The picture shows, in this order from bottom to top: the bounds (with axes
// and ticks when asked), the obstacles (one <rect class="obstacle"> each), the
// sampled RRT* trees (optional; each in its agent's colour, faint), the raw
// RRT* paths (dashed, optional), each agent's body outlined at its start
// (solid) and goal (dashed), its smoothed path (its schedule as a polyline, one
// colour per agent), dots along the path at a round time step with every few
// numbered by its time (class "tick", "tick-label"), a pause mark with its
// duration where it waits (class "wait", "wait-label"), its body at
// RenderOptions::instants evenly spaced instants when asked (outlined and
// numbered, class "instant"), its start marker (a filled square, class
// "start-marker") and goal marker (a cross, class "goal-marker"), its name at
// the start (class "label") and at the goal (class "goal-label"), and -- when
// the plan is invalid -- every violation the independent validator
// (validate_plan) reports with a position, ringed in red (class "violation",
// obstacle contacts also outline the obstacle), with the first agent-agent
// conflict drawn as the two red bodies at t_enter. Every label is placed clear
// of the others, of the markers and of the picture's edge, inside the map or
// wholly outside it (label_placer.hpp), with a leader line when it had to move
// away from what it names. A title and a status line (status, sum of costs,
// makespan, validity) sit above the map, each optional; a legend and a scale
// bar below it. A body that is not a disk is drawn as its outline, turned to
// its heading at every instant, at the plan's first and last headings for its
// start and goal, and outlined at kDrawnPoses instants along its path.
//
// Coordinates: world units are mapped to pixels with one scale on both axes and
// the y axis flipped (world y up, SVG y down). All text (agent names, file names)
// is escaped for XML, so the output is always well-formed XML.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"

namespace cecbs::tools {

struct RenderOptions {
  bool show_raw = false;   // draw each plan's raw RRT* path (AgentPlan::raw_path), dashed
  bool show_tree = false;  // draw the sampled trees, when tree edges are passed
  double scale_px = 800;   // pixels along the map's longer side; finite, in [16, 20000]
  // How agents behave after arrival (validation and animation). Unset: the
  // solution's `at_goal` setting ("park" | "vanish"), else park.
  std::optional<AtGoal> at_goal;
  // The title line. Unset: the scenario's file name (or "scenario"); "": no title
  // at all (no title line and no <title> element), for figures captioned elsewhere.
  std::optional<std::string> title;
  bool show_status = true;  // the status line under the title (status, costs, validity)
  // Bodies are drawn at this many instants t_k = k T / (n + 1), k = 1..n, where T
  // is the latest schedule time, outlined and numbered; 0 draws none. In [0, 50];
  // default 0: the time dots along the paths carry time without bodies that
  // look like collisions where paths cross.
  int instants = 0;
  // What the pictures mark, each on by default and each to be dropped for a
  // figure that needs less: agents' names (SVG: at starts and goals; page and
  // video: beside the moving bodies), start and goal markers, the legend, the
  // scale bar, waits (SVG: a pause mark with the duration; page and video: a
  // ring round a body that stands still), and (SVG) the time dots along paths.
  bool show_names = true;
  bool show_markers = true;
  bool show_legend = true;
  bool show_scale_bar = true;
  bool show_waits = true;
  bool show_time_ticks = true;
  // SVG: x and y axes along the map's lower and left sides, with ticks and
  // numbers at round coordinates. Off by default (the scale bar gives the size).
  bool show_axes = false;

  // Throws std::invalid_argument naming the bad value.
  void validate() const;
};

// tree_edges[k] holds the edges of the RRT* tree of scenario.agents[k] (world
// units); fewer entries than agents is fine, extra entries are ignored.
using TreeEdges = std::vector<std::vector<std::pair<Vec2, Vec2>>>;

// A standalone SVG document (with the SVG namespace). `solution` may be null (the
// scenario alone). When it is given and has plans, it is checked with
// validate_plan under the at_goal mode above, and the first agent-agent conflict,
// if any, is marked. Throws std::invalid_argument if the options do not validate,
// the bounds are empty (zero width and height), a plan has a non-finite point
// or the solution is not a plan for the scenario (plan_mismatch).
std::string render_svg(const Scenario& scenario, const Solution* solution, const RenderOptions& options,
                       const TreeEdges* tree_edges = nullptr);

// render_svg written to `path` with write_file_atomically
// (cecbs/formats/atomic_write.hpp), so a crash never leaves half a picture. Throws
// std::runtime_error naming the path if it cannot be written, and what
// render_svg throws.
void write_svg(const std::string& path, const Scenario& scenario, const Solution* solution,
               const RenderOptions& options, const TreeEdges* tree_edges = nullptr);

// ---- Building blocks shared with html_render ---------------------------------

// The world -> pixel mapping of a picture: x_px = origin.x + (x - bounds.min.x) * scale,
// y_px = origin.y + (bounds.max.y - y) * scale. width/height: the whole picture [px].
// Below the map: the axes' numbers when drawn, then the legend band from legend_top.
struct PixelFrame {
  Rect bounds;
  double scale = 1.0;  // pixels per world unit
  Vec2 origin{0.0, 0.0};
  double width = 0.0;
  double height = 0.0;
  double legend_top = 0.0;  // the pixel row where the legend band starts

  Vec2 to_px(const Vec2& p) const {
    return {origin.x() + (p.x() - bounds.min.x()) * scale, origin.y() + (bounds.max.y() - p.y()) * scale};
  }
};
// With `legend_rows` rows of legend under the map (render_svg uses as many as
// its legend needs). Throws as render_svg does for bad options or empty bounds.
PixelFrame pixel_frame(const Scenario& scenario, const RenderOptions& options, int legend_rows = 2);

// The colour of scenario agent k as "#rrggbb", the same in the picture, the
// page and the video: a fixed palette of kPaletteSize
// colours, any two of them at least 16 apart in CIEDE2000, at least 20 from
// the obstacles' grey and 25 from the red of conflict marks, then golden-angle
// hues.
inline constexpr std::size_t kPaletteSize = 24;
std::string agent_colour(std::size_t k);

// The stroke-dasharray of agent k's path: "" (solid) for the first kPaletteSize
// agents, then one of three dash patterns, so agents past the palette differ in
// pattern as well as in hue.
std::string agent_dash(std::size_t k);

// Text with & < > " ' replaced by entities and control characters other than tab,
// newline and carriage return (not allowed in XML 1.0) replaced by '?'.
std::string xml_escape(std::string_view text);

// `value` with `decimals` digits after the point, independent of the C locale.
std::string format_fixed(double value, int decimals);

// <circle class="cls" cx cy r style/> (pixel coordinates, 2 decimals).
std::string svg_circle(const char* cls, const Vec2& c_px, double r_px, const std::string& style);

// The body at pose (p, theta) [world units, rad]: a disk as svg_circle, any
// other body as <polygon class="cls" points="..." style/> of its outline
// (Body::outline) in pixels.
std::string svg_body(const char* cls, const Body& body, const Vec2& p, double theta, const PixelFrame& f,
                     const std::string& style);

// A body with a heading is drawn along its path too, outlined (class "pose",
// no fill, `colour`), at kDrawnPoses instants evenly spaced strictly inside its
// motion, so the picture shows how it turns. `extra` is appended to each
// element's attributes. Empty for a trajectory of zero duration.
inline constexpr int kDrawnPoses = 8;
std::string svg_poses(const Body& body, const Trajectory& trajectory, const PixelFrame& f,
                      const std::string& colour, const std::string& extra);

// The pose an agent is drawn in at the start (first) or the goal (last) of its
// plan: the plan's first or last point's heading when a plan is given, else
// Agent::theta for HeadingMode::Fixed and 0 for Tangent (the heading there is
// only known from a plan).
double drawn_heading(const Agent& agent, const AgentPlan* plan, bool at_goal);

// options.at_goal if set, else the solution's `at_goal` setting, else Park; an
// unknown setting throws InputError (solution_at_goal, plan_validator.hpp).
AtGoal resolve_at_goal(const Solution& solution, const RenderOptions& options);

// Why `solution` cannot be a plan for `scenario`, in the validator's words: a
// scenario agent without a schedule, a schedule of an agent the scenario does
// not have, or an agent whose schedule neither starts at its start nor ends at
// its goal (a plan for another scenario whose agents have the same names).
// Empty when none of these holds; the plan may still be invalid, which the
// pictures show. render_svg, render_html and write_video throw
// std::invalid_argument with it ("render: the solution is not a plan for this
// scenario: ...") rather than draw outside the map.
std::optional<std::string> plan_mismatch(const Scenario& scenario, const Solution& solution);

// The <svg> element of render_svg. `standalone` adds the XML declaration and the
// namespace (an SVG inlined in an HTML page needs neither); `overlay` is markup
// appended last, on top of everything (html_render puts the moving bodies there);
// `animated` adds the moving bodies' marks to the legend.
std::string render_svg_element(const Scenario& scenario, const Solution* solution,
                               const RenderOptions& options, const TreeEdges* tree_edges, bool standalone,
                               std::string_view overlay, bool animated = false);

}  // namespace cecbs::tools
