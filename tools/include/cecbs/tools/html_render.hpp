#pragma once
// An animated picture of a plan: one self-contained HTML page (`--html FILE`).
// It needs no network: the picture is an inline SVG
// (render_svg_element of svg_render.hpp, same marks and colours), the plan is an
// inline JSON block, the player is inline JavaScript, and there are no external
// scripts, style sheets, fonts or links.
//
// The page animates every planned agent's body along its schedule with
// play/pause, a time slider, a speed control (time units per second of wall
// clock) and a time readout with the number of agents that have arrived. Positions
// are interpolated exactly as Trajectory::position_at does (core/trajectory.hpp):
// an agent waits at its first point before its first time and, after its last
// time, parks at its last point -- or, with AtGoal::Vanish (RenderOptions::at_goal,
// else the solution's `at_goal` setting), disappears. Bodies that overlap at the
// shown time are outlined in red. A body that is not a disk is drawn as its
// polygon and turned with its heading, interpolated as Trajectory::heading_at
// does; its overlaps are tested with separating axes. A URL fragment "#t=12.5" opens the page paused
// at that time (and changing it later seeks there); otherwise it starts playing from t = 0.
// Keys: space plays or pauses; left and right arrows pause and step a hundredth of
// the plan (a tenth with Shift); Home and End go to its start and end. The
// picture fills the window below the controls, keeping its proportions.
//
// The page is written as XHTML-compatible markup (every element closed, the
// script in a CDATA section, the JSON free of '<' and '&'), so XML parsers such as
// tinyxml2 read it as well as browsers do.
//
// Plan data, inside <script type="application/json" id="plan-data">:
//   {"frame": {"scale", "ox", "oy", "minx", "maxy"},   world -> pixel (PixelFrame)
//    "vanish": bool, "end": latest schedule time,
//    "agents": [{"name", "colour", "r", "pts": [[x, y, t], ...]}, ...]}
// where a polygon agent also has "shape": [[x, y], ...] (its body-frame
// vertices) and its points are [x, y, t, theta].
// with every number written in the shortest form that reads back to the same double.

#include <string>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/tools/svg_render.hpp"

namespace cecbs::tools {

// Throws std::invalid_argument if the options do not validate, the bounds are
// empty, or a plan's schedule is malformed (Trajectory::check fails; the message
// names the agent).
std::string render_html(const Scenario& scenario, const Solution& solution, const RenderOptions& options);

// render_html written with write_file_atomically (cecbs/formats/atomic_write.hpp).
void write_html(const std::string& path, const Scenario& scenario, const Solution& solution,
                const RenderOptions& options);

}  // namespace cecbs::tools
