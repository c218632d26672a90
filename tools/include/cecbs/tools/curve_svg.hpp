#pragma once
// The improvement curve of an anytime solve as an SVG line chart (`cecbs render
// SCENARIO SOLUTION --curve FILE.svg`): time [s] on x, sum of costs on y, a
// step line through Solution::cost_curve held until the solve's runtime, the
// statistic `lower_bound` (when the solution has one) as a dashed line, and
// both axes with ticks at round numbers. The y axis spans the curve and the
// bound, so the gap between the last plan and the bound is visible.

#include <string>

#include "cecbs/core/solution.hpp"

namespace cecbs::tools {

// The chart as an SVG document. Throws std::invalid_argument when the solution
// has no cost curve ("... was not solved with --anytime").
std::string render_curve_svg(const Solution& solution);

// Writes render_curve_svg(solution) to `path` atomically; throws as
// render_curve_svg and write_file_atomically do.
void write_curve_svg(const std::string& path, const Solution& solution);

}  // namespace cecbs::tools
