#pragma once
// Curve parameters for data points and clamped knot vectors on the domain [0, 1]
// (The NURBS Book, 2nd ed., sec. 9.2.1 and 9.4.1).
//
// A clamped ("non-periodic") knot vector of degree p for n_ctrl control points has
// n_ctrl + p + 1 knots: p + 1 zeros, n_ctrl - p - 1 interior knots in (0, 1), and
// p + 1 ones, so the curve starts at its first control point and ends at its last.
// All functions throw std::invalid_argument naming the bad value.

#include <cstddef>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

// Chord-length parameters (eq. 9.4-9.5): ubar_0 = 0, ubar_k = ubar_{k-1} +
// |Q_k - Q_{k-1}| / d with d the total chord length, so ubar_last = 1 exactly.
// Requires >= 2 points and d > 0. Repeated consecutive points get equal parameters.
std::vector<double> chord_length_parameters(const std::vector<Vec2>& points);

// Uniform clamped knots: interior knots j / (n_ctrl - p), j = 1 .. n_ctrl - p - 1.
// Requires 1 <= degree and n_ctrl >= degree + 1.
std::vector<double> uniform_knots(std::size_t n_ctrl, int degree);

// Knots by averaging (eq. 9.8) of n_ctrl parameters (one per control point):
// u_{j+p} = (1/p) sum_{i=j}^{j+p-1} ubar_i, j = 1 .. n_ctrl - p - 1. Used when the
// control points are themselves path points, so that the knot spacing follows
// their chord lengths. Requires params non-decreasing from 0 to 1, size >= p + 1.
std::vector<double> averaged_knots(const std::vector<double>& params, int degree);

// Knots for a least-squares fit of m + 1 = params.size() data points with n_ctrl
// control points (eq. 9.68-9.69): with d = (m + 1) / (n_ctrl - p), j = 1 ..
// n_ctrl - p - 1, i = int(j d), alpha = j d - i: u_{p+j} = (1 - alpha) ubar_{i-1}
// + alpha ubar_i, so every knot span holds data. Requires params non-decreasing
// from 0 to 1 and params.size() > n_ctrl >= degree + 1.
std::vector<double> approximation_knots(const std::vector<double>& params, std::size_t n_ctrl, int degree);

}  // namespace cecbs
