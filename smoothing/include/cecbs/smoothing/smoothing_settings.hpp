#pragma once
// Settings of path smoothing (see path_smoother.hpp for how they are used).
// validate() throws std::invalid_argument naming the bad field and value.

#include <optional>
#include <vector>

namespace cecbs {

enum class SplineFit {
  ControlPoints,  // the raw path points are the control points (the CE-CBS paper)
  Smoothing       // least-squares smoothing fit with total squared residual <= s
};

// Where the interior knots go (NURBS Book sec. 9.2.1): equally spaced, or
// following the chord lengths of the points (averaging, eq. 9.8, for the
// control-point fit; eq. 9.68-9.69 over the fit data for the smoothing fit).
enum class KnotPlacement { Uniform, ChordLength };

// The `auto` values below, in multiples of the covering radius R.
inline constexpr double kAutoScheduleRadii2[] = {4.0, 0.4, 0.04, 0.004};  // s_schedule / R^2
inline constexpr double kAutoSampleSpacingRadii = 0.2;                    // 1 / (samples_per_unit R)

struct SmoothingSettings {
  // Spline degree p, in [1, 7]; lowered to (raw points - 1) on short paths.
  int degree = 3;
  SplineFit fit = SplineFit::ControlPoints;
  KnotPlacement knots = KnotPlacement::ChordLength;
  // Squared distance budgets s [length units squared], finite and >= 0, one per
  // retry after a smoothed path fails validation. They are tried from the
  // largest to the smallest whatever order they are listed in (the paper lists
  // them increasing), so every retry stays at least as close to the (valid) raw
  // path as the one before; see path_smoother.hpp.
  //   fit = Smoothing: each try is the fit with total squared residual <= s.
  //   fit = ControlPoints: the first try is the paper's curve, then one try per
  //   s refines the control polygon so that the curve stays within sqrt(s) of
  //   the raw path.
  // nullopt (YAML `auto`, the default): {4, 0.4, 0.04, 0.004} R^2, R the
  // agent's covering radius (at R = 5: 100, 10, 1, 0.1, distances of 10, 3.2,
  // 1 and 0.32 units).
  std::optional<std::vector<double>> s_schedule;
  // Resampling density [points per length unit], finite and > 0: consecutive
  // points of the smoothed polyline are at most 1 / samples_per_unit apart (the
  // low level then keeps only the points the curve needs, within
  // 1 / (20 samples_per_unit) of these, low_level_planner.hpp).
  // nullopt (`auto`, the default): 1 / (0.2 R), one point per fifth of the radius.
  std::optional<double> samples_per_unit;

  void validate() const;
  // A copy with the `auto` values resolved for covering radius `radius` (> 0, finite).
  SmoothingSettings resolved(double radius) const;
  // True when s_schedule and samples_per_unit are set (what PathSmoother needs).
  bool is_resolved() const { return s_schedule && samples_per_unit; }
};

}  // namespace cecbs
