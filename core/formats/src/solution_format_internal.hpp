#pragma once
// What the solution writer (solution_io.cpp) and reader
// (yaml_solution_reader.cpp) agree on beyond the YAML helpers.

#include <optional>
#include <string>
#include <vector>

#include "cecbs/core/solution.hpp"

namespace cecbs::solution_format {

// The statistics that are fields of Solution; any other key is a counter.
inline const std::vector<std::string> kFixedStatistics{"sum_of_costs",   "makespan",   "flowtime",
                                                       "sum_of_lengths", "total_wait", "total_slowdown",
                                                       "runtime_s",      "seed",       "cost_curve"};

// Empty when `spline` is a valid B-spline of its degree: degree >= 1, at least
// degree + 1 control points, exactly control points + degree + 1 knots (the
// rule m = n + p + 1 of The NURBS Book for n + 1 control points and m + 1
// knots), knots non-decreasing, all finite.
// Otherwise what is wrong.
std::optional<std::string> spline_problem(const SplineData& spline);

}  // namespace cecbs::solution_format
