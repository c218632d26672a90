#pragma once
// Private to the SVG picture (svg_render.hpp describes it): its layers, each
// drawn by one function, and the labels, placed last by one LabelPlacer so
// that none covers another or a marker.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/tools/svg_render.hpp"
#include "label_placer.hpp"
#include "picture_marks.hpp"

namespace cecbs::tools {

// A number of pixels as SVG text (2 decimals).
std::string svg_px(double v);

// <text class=cls x y style>text</text>, escaped; `at` is the start of the baseline.
std::string svg_text(const char* cls, const Vec2& at, std::string_view text, const std::string& style);

// The marks every picture and its legend share (svg_shapes.cpp), centred at c
// [px], `cls` their class and `attrs` more attributes: the start marker, a
// filled square of side `side` outlined in ink; the goal marker, a cross of
// half-size `half` in `colour` over a white one, so it reads on paths and
// obstacles; the pause mark of a wait, a white disk ringed in `colour` with
// two bars.
std::string svg_start_marker(const char* cls, const Vec2& c, double side, const std::string& colour,
                             const std::string& attrs);
std::string svg_goal_marker(const char* cls, const Vec2& c, double half, const std::string& colour,
                            const std::string& attrs);
inline constexpr double kPauseRadius = 6.5;  // [px]
std::string svg_pause_mark(const char* cls, const Vec2& c, const std::string& colour,
                           const std::string& attrs);

// An obstacle's outline as an SVG element of class `cls`: <rect> for a box,
// <circle> for a circle, <polygon> for a polygon; `attrs` are more attributes
// (fill, stroke, data-...), each with a leading space.
std::string svg_obstacle(const char* cls, const Obstacle& obstacle, const PixelFrame& f,
                         const std::string& attrs);

// A label to be placed near `anchor` (pixels), at least `clearance` from it.
struct LabelRequest {
  Vec2 anchor{0.0, 0.0};
  double clearance = 0.0;
  std::string text;
  double font_px = 12.0;
  bool bold = false;
  std::string colour;
  const char* cls = "label";
  bool required = true;  // a name or a duration; tick numbers are dropped where there is no room
  std::string attrs;     // more attributes of the <text> (data-agent="...")
};

// Places the requests in their order and draws each placed one (white halo),
// with a thin leader line from its anchor when it had to move away.
std::string svg_labels(LabelPlacer& placer, const std::vector<LabelRequest>& requests);

// The map's rectangle in pixels.
PxBox map_box(const PixelFrame& f);

// ---- Time along the paths (svg_time_marks.cpp) ----

// A dot (class "tick", data-agent, data-t) on every planned agent's path at each
// multiple of ticks.step before its arrival; every label_every-th one asks for
// its time as a label (class "tick-label"). Dots are avoided by labels.
std::string svg_time_ticks(const Scenario& scenario, const Solution& solution, const PixelFrame& f,
                           const TimeTicks& ticks, LabelPlacer& placer, std::vector<LabelRequest>& labels);

// A pause mark (class "wait", data-agent, data-t-begin, data-t-end,
// data-duration) where each planned agent stands still, and a label "wait D"
// (class "wait-label") with its duration. Waits of one agent whose marks would
// overlap are one mark (data-waits, "3 waits, D" with the sum). A wait at the
// agent's start or goal is drawn beside the marker, tied to it by a short
// line. Returns the number of marks drawn.
int svg_waits(std::string& out, const Scenario& scenario, const Solution& solution, const PixelFrame& f,
              LabelPlacer& placer, std::vector<LabelRequest>& labels);

// Every planned scenario agent's body outlined at each of `times` (class
// "instant", data-agent, data-t), with the instant's number 1, 2, ... at its
// centre (class "instant-label"). An agent that has arrived is drawn parked at
// its goal, or not at all with AtGoal::Vanish.
std::string svg_instants(const Scenario& scenario, const Solution& solution, const PixelFrame& f,
                         const std::vector<double>& times, AtGoal at_goal, LabelPlacer& placer);

// A red ring (class "violation", data-kind, a <title> with the validator's
// message) around every violation of a scenario agent that has a place;
// obstacle contacts also outline the obstacle (class "violation-obstacle").
// Plan-wide problems (cost mismatch, missing or unknown agents, malformed
// schedules) have no place and are only counted in the status line.
// Returns the number of rings drawn.
int svg_violations(std::string& out, const Scenario& scenario, const ValidationReport& report,
                   const PixelFrame& f);

// ---- Axes, scale bar and legend (svg_legend.cpp) ----

// Pixels the axes' numbers take left of and below the map, when drawn.
inline constexpr double kAxisLeft = 44.0;
inline constexpr double kAxisBottom = 22.0;
inline constexpr double kLegendRow = 24.0;

// Ticks and numbers (class "axis-tick", "axis-label") along the map's lower
// and left edges at round coordinates; the numbers block labels.
std::string svg_axes(const PixelFrame& f, LabelPlacer& placer);

// A scale bar (class "scale-bar", label class "scale-label") of
// scale_bar_length, its right end at `right_px` (pixels).
std::string svg_scale_bar(const PixelFrame& f, const Vec2& right_px);

// What the legend explains: only the marks the picture has.
struct LegendItems {
  bool markers = false;
  bool path = false;
  bool raw = false;
  bool tree = false;
  bool conflict = false;
  bool waits = false;
  int violations = 0;
  TimeTicks ticks;  // step 0: no time dots
  std::vector<double> instants;
  bool moving = false;        // the animated page's bodies at the time shown
  bool waiting_ring = false;  // and the ring round one that stands still
};

// The rows the legend (and the scale bar beside its first row) needs in a
// picture `width` pixels wide; 0 when neither is shown.
int legend_rows(const LegendItems& items, const RenderOptions& options, double width, double scale_bar_px);

// The legend rows from f.legend_top, the scale bar at the right of the first.
std::string svg_legend(const PixelFrame& f, const LegendItems& items, const RenderOptions& options);

}  // namespace cecbs::tools
