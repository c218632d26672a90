#pragma once
// Private to the pictures: the marks that make a still picture carry time and
// show what is wrong with a plan -- bodies at evenly spaced instants, rings
// around violations -- and the scale bar (svg_render.hpp describes the picture).

#include <string>
#include <vector>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/tools/svg_render.hpp"

namespace cecbs::tools {

constexpr const char* kRedColour = "#d62728";  // trees, conflicts and violations

// The latest schedule time of the solution's plans (0 without plans).
double plan_end_time(const Solution& solution);

// The n instants k T / (n + 1), k = 1..n, of T = plan_end_time (none if T is 0).
std::vector<double> drawn_instants(const Solution& solution, int n);

// Every planned scenario agent's body at each of `times`, as class "instant"
// with data-agent and data-t, its fill more opaque the later the instant. An
// agent that has arrived is drawn parked at its goal, or not at all with
// AtGoal::Vanish.
std::string svg_instants(const Scenario& scenario, const Solution& solution, const PixelFrame& f,
                         const std::vector<double>& times, AtGoal at_goal);

// A red ring (class "violation", data-kind, a <title> with the validator's
// message) around every violation of a scenario agent that has a place;
// obstacle contacts also outline the obstacle (class "violation-obstacle").
// Plan-wide problems (cost mismatch, missing or unknown agents, malformed
// schedules) have no place and are only counted in the status line.
// Returns the number of rings drawn.
int svg_violations(std::string& out, const Scenario& scenario, const ValidationReport& report,
                   const PixelFrame& f);

// The longest 1, 2 or 5 times a power of ten that is at most `limit` (> 0).
double nice_length(double limit);

// A scale bar (class "scale-bar", label class "scale-label") of nice_length of a
// quarter of the map's width, its right end at `right_px` (pixels).
std::string svg_scale_bar(const PixelFrame& f, const Vec2& right_px);

}  // namespace cecbs::tools
